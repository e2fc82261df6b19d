import { Vector3 } from 'three';
import { boxExitDistance, correctDirection, type ProxyBox } from './boxIntersection.js';

/**
 * The refraction models as pure functions: the TypeScript twin of
 * `shaders/localcubemap_refraction_pars_fragment.glsl`, function for function, so unit tests pin
 * down the math the shader runs (the browser oracles check the GLSL against a CPU ray trace).
 */

/** GLSL's refract( I, N, eta ): I and N unit, N facing against I; the zero vector on total internal reflection. */
export function refractDirection( incident: Vector3, normal: Vector3, eta: number, target = new Vector3() ): Vector3 {

	const cosine = normal.dot( incident );
	const k = 1 - eta * eta * ( 1 - cosine * cosine );
	if ( k < 0 ) return target.set( 0, 0, 0 );
	return target.copy( incident ).multiplyScalar( eta ).addScaledVector( normal, - ( eta * cosine + Math.sqrt( k ) ) );

}

/** Schlick's approximation of the Fresnel reflectance of air → ior at cos θ (θ from the normal). */
export function schlickFresnel( cosTheta: number, ior: number ): number {

	const f0 = ( ( ior - 1 ) / ( ior + 1 ) ) ** 2;
	const c = Math.min( Math.max( cosTheta, 0 ), 1 );
	return f0 + ( 1 - f0 ) * ( 1 - c ) ** 5;

}

/**
 * The ior of the red, green and blue lookups. three.js's (and glTF KHR_materials_dispersion's)
 * convention: dispersion = 20 / Abbe number, the spread is ±( ior − 1 )·0.025·dispersion around ior.
 */
export function dispersionIors( ior: number, dispersion: number ): [ number, number, number ] {

	const halfSpread = ( ior - 1 ) * 0.025 * dispersion;
	return [ ior - halfSpread, ior, ior + halfSpread ];

}

/** Beer–Lambert: what reaches the eye of one channel after `distance` world units, `absorption` being what is left after one. */
export function transmittance( absorption: number, distance: number ): number {

	return Math.exp( Math.log( Math.max( absorption, 1e-4 ) ) * distance );

}

export interface RefractedRay {
	/** Where the ray leaves the object (thickness > 0) or the surface point (thickness 0). */
	origin: Vector3;
	/** Unit direction the ray travels on to the proxy box. */
	direction: Vector3;
	/** Distance travelled inside the medium: the chord, or (thickness 0) the way to the box. */
	inside: number;
}

/**
 * Mirrors `localCubemapRefractRay`. One interface (thickness 0): refract into the medium, which
 * fills the rest of the box. Two (thickness > 0): the surface is taken as a sphere of that
 * diameter touching it at the point (Unity HDRP's sphere model): refract in, travel the chord,
 * refract out through the exit normal.
 */
export function refractRay( box: ProxyBox, position: Vector3, view: Vector3, normal: Vector3, ior: number,
	thickness: number ): RefractedRay {

	const inward = refractDirection( view, normal, 1 / ior );
	if ( thickness <= 0 ) {

		return { origin: position.clone(), direction: inward, inside: boxExitDistance( box, position, inward ) };

	}

	const radius = 0.5 * thickness;
	const chord = thickness * Math.max( - normal.dot( inward ), 0 );
	const exit = position.clone().addScaledVector( inward, chord );
	// Outward normal at the exit: from the sphere's centre (position − normal·r) to the exit point.
	const exitNormal = exit.clone().sub( position ).addScaledVector( normal, radius ).divideScalar( radius );
	const inwardNormal = exitNormal.clone().negate();
	let outward = refractDirection( inward, inwardNormal, ior );
	// A sphere never reflects totally inside; rounding at grazing entry might: reflect then.
	if ( outward.lengthSq() === 0 ) outward = inward.clone().addScaledVector( inwardNormal, - 2 * inward.dot( inwardNormal ) );
	return { origin: exit, direction: outward, inside: chord };

}

/** Mirrors `localCubemapRefractedLookup`: the corrected cubemap direction of the refracted ray (C → where it meets the box). */
export function refractedLookup(
	box: ProxyBox, probePosition: Vector3, position: Vector3, view: Vector3, normal: Vector3, ior: number, thickness: number,
): { direction: Vector3; inside: number } {

	const ray = refractRay( box, position, view, normal, ior, thickness );
	return { direction: correctDirection( box, probePosition, ray.origin, ray.direction ), inside: ray.inside };

}
