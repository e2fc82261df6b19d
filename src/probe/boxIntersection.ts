import { Matrix3, Vector3, type Matrix4 } from 'three';

/**
 * The TypeScript twin of `shaders/localcubemap_pars_fragment.glsl`, line for line,
 * so unit tests pin down the math the shader runs.
 */
export interface ProxyBox {
	/** Box-space minimum corner. */
	boxMin: Vector3;
	/** Box-space maximum corner. */
	boxMax: Vector3;
	/** World → box space (identity for an axis-aligned world box). */
	worldToBox: Matrix4;
	/** How far outside the box (box units) a point still counts as inside. */
	insideTolerance: number;
}

const TINY = 1e-8;
const _origin = new Vector3();
const _dir = new Vector3();
const _linear = new Matrix3();

function safeComponent( v: number ): number {

	return Math.abs( v ) < TINY ? TINY : v;

}

/** Mirrors `localCubemapContains`. */
export function boxContains( box: ProxyBox, worldPoint: Vector3 ): boolean {

	const p = _origin.copy( worldPoint ).applyMatrix4( box.worldToBox );
	const t = box.insideTolerance;
	return p.x >= box.boxMin.x - t && p.y >= box.boxMin.y - t && p.z >= box.boxMin.z - t &&
		p.x <= box.boxMax.x + t && p.y <= box.boxMax.y + t && p.z <= box.boxMax.z + t;

}

/** Mirrors `localCubemapExitDistance`: t at which origin + t·dir leaves the box (≥ 0). */
export function boxExitDistance( box: ProxyBox, worldOrigin: Vector3, worldDir: Vector3 ): number {

	const o = _origin.copy( worldOrigin ).applyMatrix4( box.worldToBox );
	// mat3( worldToBox ) * dir: the linear part only, no normalisation, as in GLSL.
	const d = _dir.copy( worldDir ).applyMatrix3( _linear.setFromMatrix4( box.worldToBox ) );
	d.set( safeComponent( d.x ), safeComponent( d.y ), safeComponent( d.z ) );

	const fx = Math.max( ( box.boxMax.x - o.x ) / d.x, ( box.boxMin.x - o.x ) / d.x );
	const fy = Math.max( ( box.boxMax.y - o.y ) / d.y, ( box.boxMin.y - o.y ) / d.y );
	const fz = Math.max( ( box.boxMax.z - o.z ) / d.z, ( box.boxMin.z - o.z ) / d.z );

	return Math.max( Math.min( fx, fy, fz ), 0 );

}

/** Mirrors `localCubemapExitPoint`. */
export function boxExitPoint( box: ProxyBox, worldOrigin: Vector3, worldDir: Vector3, target = new Vector3() ): Vector3 {

	const t = boxExitDistance( box, worldOrigin, worldDir );
	return target.copy( worldDir ).multiplyScalar( t ).add( worldOrigin );

}

/** Mirrors `localCubemapCorrectDirection`: the cubemap lookup direction C→P (unnormalised). */
export function correctDirection( box: ProxyBox, probePosition: Vector3, worldOrigin: Vector3, worldDir: Vector3, target = new Vector3() ): Vector3 {

	if ( ! boxContains( box, worldOrigin ) ) return target.copy( worldDir );

	boxExitPoint( box, worldOrigin, worldDir, target ).sub( probePosition );
	return target.lengthSq() > 1e-12 ? target : target.copy( worldDir );

}
