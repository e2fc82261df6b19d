// The math of one planar reflection, for one eye: the mirrored camera, its oblique near plane,
// the texture matrix the mirror samples with, and whether the eye sees the mirror at all.
// Pure functions of matrices, so unit tests can check them without WebGL.
import { Frustum, Matrix4, Plane, Vector3, Vector4, type Box3, type Camera, type Sphere } from 'three';

/** Clip space → texture space: [-1, 1] → [0, 1] on x, y and z. */
const CLIP_TO_TEXTURE = new Matrix4().set(
	0.5, 0.0, 0.0, 0.5,
	0.0, 0.5, 0.0, 0.5,
	0.0, 0.0, 0.5, 0.5,
	0.0, 0.0, 0.0, 1.0,
);

/** Mirrors view-space x. */
const FLIP_X = new Matrix4().makeScale( - 1, 1, 1 );

const _reflection = new Matrix4();
const _clipPlane = new Vector4();
const _q = new Vector4();
const _plane = new Plane();
const _frustum = new Frustum();
const _viewProjection = new Matrix4();
const _eyePosition = new Vector3();

/**
 * The reflection across `plane` (unit normal) as a world-space matrix: x ↦ x − 2 (n·x + d) n.
 * Its determinant is −1.
 */
export function reflectionMatrix( plane: Plane, target: Matrix4 ): Matrix4 {

	const { x: a, y: b, z: c } = plane.normal;
	const d = plane.constant;
	return target.set(
		1 - 2 * a * a, - 2 * a * b, - 2 * a * c, - 2 * a * d,
		- 2 * a * b, 1 - 2 * b * b, - 2 * b * c, - 2 * b * d,
		- 2 * a * c, - 2 * b * c, 1 - 2 * c * c, - 2 * c * d,
		0, 0, 0, 1,
	);

}

/** What one eye's reflection needs: in → the eye; out → the reflection camera and texture matrix. */
export interface MirrorCameraMatrices {
	/** Reflection camera → world (a rigid transform, determinant +1). */
	matrixWorld: Matrix4;
	/** World → reflection camera. */
	matrixWorldInverse: Matrix4;
	/** The eye's projection, mirrored on x, with its near plane moved onto the mirror. */
	projectionMatrix: Matrix4;
	projectionMatrixInverse: Matrix4;
	/** World position → projective texture coordinates into this eye's reflection texture. */
	textureMatrix: Matrix4;
}

/**
 * Poses the reflection camera of `eye` in the mirror `plane` (world space, unit normal pointing
 * to the reflected side).
 *
 * The true mirror image is seen through view·R, R the reflection: determinant −1, which turns
 * every triangle's winding around, and three.js only flips winding for mirrored objects, not
 * cameras. So the view gets a flip of x on top (F·view·R, a rigid camera again) and the projection
 * the same flip on both sides (F·P·F, which also mirrors an asymmetric eye frustum's offset).
 * The product F·P·view·R is the mirror image with x negated in clip space: the winding is back to
 * normal and the texture matrix, built from the same product, undoes the flip when sampling.
 */
export function mirrorCamera( eye: Camera, plane: Plane, clipBias: number, out: MirrorCameraMatrices ): MirrorCameraMatrices {

	reflectionMatrix( plane, _reflection );

	// camera → world: R · eyeWorld · F
	out.matrixWorld.multiplyMatrices( _reflection, eye.matrixWorld ).multiply( FLIP_X );
	out.matrixWorldInverse.copy( out.matrixWorld ).invert();

	const projection = out.projectionMatrix.multiplyMatrices( FLIP_X, eye.projectionMatrix ).multiply( FLIP_X );

	// Before the near plane moves: x, y and w rows are unaffected by it anyway.
	out.textureMatrix.multiplyMatrices( CLIP_TO_TEXTURE, projection ).multiply( out.matrixWorldInverse );

	obliqueNearPlane( projection, plane, out.matrixWorldInverse, clipBias,
		( eye as { isOrthographicCamera?: boolean } ).isOrthographicCamera === true );
	out.projectionMatrixInverse.copy( projection ).invert();

	return out;

}

/**
 * Lengyel's oblique near plane: replaces the projection's third row so that the near plane is
 * the mirror, and nothing behind the mirror lands in the reflection.
 * (terathon.com/lengyel/Lengyel-Oblique.pdf, as in three's Reflector.)
 */
export function obliqueNearPlane( projection: Matrix4, worldPlane: Plane, worldToView: Matrix4, clipBias: number,
	orthographic: boolean ): void {

	_plane.copy( worldPlane ).applyMatrix4( worldToView );
	_clipPlane.set( _plane.normal.x, _plane.normal.y, _plane.normal.z, _plane.constant );

	const e = projection.elements;
	// The far corner of the frustum opposite the plane, in view space.
	_q.x = ( Math.sign( _clipPlane.x ) + e[ 8 ] ) / e[ 0 ];
	_q.y = ( Math.sign( _clipPlane.y ) + e[ 9 ] ) / e[ 5 ];
	if ( orthographic ) {

		_q.z = ( 1 - e[ 14 ] ) / e[ 10 ]; // view z of the far plane
		_q.w = 1;

	} else {

		_q.z = - 1;
		_q.w = ( 1 + e[ 10 ] ) / e[ 14 ];

	}

	_clipPlane.multiplyScalar( 2 / _clipPlane.dot( _q ) );

	e[ 2 ] = _clipPlane.x;
	e[ 6 ] = _clipPlane.y;
	if ( orthographic ) {

		e[ 10 ] = _clipPlane.z - clipBias;
		e[ 14 ] = _clipPlane.w - 1;

	} else {

		e[ 10 ] = _clipPlane.z + 1 - clipBias;
		e[ 14 ] = _clipPlane.w;

	}

}

/**
 * Whether `eye` can see the mirror's front: the eye is on the side the normal points to and the
 * mirror's bounds (world space) meet its frustum. The sphere alone is loose for a wide mirror;
 * the box (when given) is tight for one lying along the axes, a floor or a wall.
 */
export function eyeSeesMirror( eye: Camera, plane: Plane, worldSphere: Sphere, worldBox?: Box3 ): boolean {

	_eyePosition.setFromMatrixPosition( eye.matrixWorld );
	if ( ( eye as { isOrthographicCamera?: boolean } ).isOrthographicCamera === true ) {

		// An orthographic eye looks along its −z everywhere: the front is seen when that faces the normal.
		const e = eye.matrixWorld.elements;
		if ( - ( e[ 8 ] * plane.normal.x + e[ 9 ] * plane.normal.y + e[ 10 ] * plane.normal.z ) >= 0 ) return false;

	} else if ( plane.distanceToPoint( _eyePosition ) <= 0 ) {

		return false;

	}

	_viewProjection.multiplyMatrices( eye.projectionMatrix, eye.matrixWorldInverse );
	_frustum.setFromProjectionMatrix( _viewProjection );
	return _frustum.intersectsSphere( worldSphere ) && ( worldBox === undefined || _frustum.intersectsBox( worldBox ) );

}
