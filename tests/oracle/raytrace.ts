// A small CPU ray tracer for oracle tests, written apart from src/ so it checks the shader
// math instead of repeating it.
import { Vector3 } from 'three';

export interface Ray {
	origin: Vector3;
	direction: Vector3;
}

/** Nearest positive hit of a ray with a sphere, or null. */
export function intersectSphere( ray: Ray, center: Vector3, radius: number ): number | null {

	const oc = ray.origin.clone().sub( center );
	const a = ray.direction.lengthSq();
	const halfB = oc.dot( ray.direction );
	const c = oc.lengthSq() - radius * radius;
	const discriminant = halfB * halfB - a * c;
	if ( discriminant < 0 ) return null;
	const root = Math.sqrt( discriminant );
	const near = ( - halfB - root ) / a;
	if ( near > 1e-6 ) return near;
	const far = ( - halfB + root ) / a;
	return far > 1e-6 ? far : null;

}

/**
 * Where a ray that starts inside an axis-aligned box leaves it: each axis in turn, the plane
 * the ray is heading to, and the nearest of those.
 */
export function exitBox( ray: Ray, min: Vector3, max: Vector3 ): number {

	let best = Infinity;
	const o = [ ray.origin.x, ray.origin.y, ray.origin.z ];
	const d = [ ray.direction.x, ray.direction.y, ray.direction.z ];
	const lo = [ min.x, min.y, min.z ];
	const hi = [ max.x, max.y, max.z ];
	for ( let axis = 0; axis < 3; axis ++ ) {

		if ( d[ axis ] === 0 ) continue;
		const plane = d[ axis ] > 0 ? hi[ axis ] : lo[ axis ];
		const t = ( plane - o[ axis ] ) / d[ axis ];
		if ( t >= 0 && t < best ) best = t;

	}

	return best;

}

export function reflect( incident: Vector3, normal: Vector3 ): Vector3 {

	return incident.clone().sub( normal.clone().multiplyScalar( 2 * incident.dot( normal ) ) );

}

/**
 * Snell's law for a unit incident direction and a unit normal facing against it, eta = n1 / n2:
 * the tangential part scales by eta, the normal part is what keeps the result unit length.
 * null on total internal reflection.
 */
export function snell( incident: Vector3, normal: Vector3, eta: number ): Vector3 | null {

	const cosIncident = - incident.dot( normal );
	const tangential = incident.clone().addScaledVector( normal, cosIncident ).multiplyScalar( eta );
	const sin2 = tangential.lengthSq();
	if ( sin2 > 1 ) return null;
	return tangential.addScaledVector( normal, - Math.sqrt( 1 - sin2 ) );

}
