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
	/** boxMin and boxMax grown by insideTolerance: what the containment test compares with. */
	insideMin: Vector3;
	insideMax: Vector3;
}

const TINY = 1e-8;
const _origin = new Vector3();
const _dir = new Vector3();
const _corrected = new Vector3();
const _linear = new Matrix3();

function safeComponent( v: number ): number {

	return Math.abs( v ) < TINY ? TINY : v;

}

/** Mirrors `localCubemapContainsBoxPoint`: a box-space point against the grown box. */
function boxContainsBoxPoint( box: ProxyBox, p: Vector3 ): boolean {

	return p.x >= box.insideMin.x && p.y >= box.insideMin.y && p.z >= box.insideMin.z &&
		p.x <= box.insideMax.x && p.y <= box.insideMax.y && p.z <= box.insideMax.z;

}

/** Mirrors `localCubemapContains`. */
export function boxContains( box: ProxyBox, worldPoint: Vector3 ): boolean {

	return boxContainsBoxPoint( box, _origin.copy( worldPoint ).applyMatrix4( box.worldToBox ) );

}

/** Mirrors `localCubemapBoxExitDistance`: from the box-space origin and direction. */
function boxExitDistanceInBox( box: ProxyBox, o: Vector3, boxDir: Vector3 ): number {

	const d = _dir.set( safeComponent( boxDir.x ), safeComponent( boxDir.y ), safeComponent( boxDir.z ) );

	const fx = Math.max( ( box.boxMax.x - o.x ) / d.x, ( box.boxMin.x - o.x ) / d.x );
	const fy = Math.max( ( box.boxMax.y - o.y ) / d.y, ( box.boxMin.y - o.y ) / d.y );
	const fz = Math.max( ( box.boxMax.z - o.z ) / d.z, ( box.boxMin.z - o.z ) / d.z );

	return Math.max( Math.min( fx, fy, fz ), 0 );

}

/** Mirrors `localCubemapDirectionToBox`: mat3( worldToBox ) * dir, the linear part only, no normalisation, as in GLSL. */
function directionToBox( box: ProxyBox, worldDir: Vector3 ): Vector3 {

	return _dir.copy( worldDir ).applyMatrix3( _linear.setFromMatrix4( box.worldToBox ) );

}

/** Mirrors `localCubemapExitDistance`: t at which origin + t·dir leaves the box (≥ 0). */
export function boxExitDistance( box: ProxyBox, worldOrigin: Vector3, worldDir: Vector3 ): number {

	const o = _origin.copy( worldOrigin ).applyMatrix4( box.worldToBox );
	return boxExitDistanceInBox( box, o, directionToBox( box, worldDir ) );

}

/** Mirrors `localCubemapExitPoint`. */
export function boxExitPoint( box: ProxyBox, worldOrigin: Vector3, worldDir: Vector3, target = new Vector3() ): Vector3 {

	const t = boxExitDistance( box, worldOrigin, worldDir );
	return target.copy( worldDir ).multiplyScalar( t ).add( worldOrigin );

}

/**
 * Mirrors `localCubemapCorrectDirection`: the cubemap lookup direction C→P (unnormalised), P where
 * the ray leaves the box. No containment test: outside the box P is where the ray leaves the far
 * side (or the origin, t = 0), continuous through the box faces; C on the exit point falls back
 * to the uncorrected direction.
 */
export function correctDirection( box: ProxyBox, probePosition: Vector3, worldOrigin: Vector3, worldDir: Vector3,
	target = new Vector3() ): Vector3 {

	const corrected = boxExitPoint( box, worldOrigin, worldDir, _corrected ).sub( probePosition );

	return corrected.lengthSq() > 1e-12 ? target.copy( corrected ) : target.copy( worldDir );

}
