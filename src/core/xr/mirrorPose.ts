// What both entries' mirrors do alike around the mirror math (core/math/mirrorCamera.ts): the
// mirror's plane and bounds from its world matrix, and the reflection camera posed from matrices.
import {
	Matrix3, Vector3,
	type Box3, type BufferGeometry, type Camera, type Layers, type Matrix4, type Plane, type Sphere,
} from 'three';
import type { MirrorCameraMatrices } from '../math/mirrorCamera.js';

/** The mirror in world space: its plane (local z = 0, facing +z) and bounds, for culling per eye. */
export interface MirrorBounds {
	readonly plane: Plane;
	readonly sphere: Sphere;
	readonly box: Box3;
}

const _normalMatrix = new Matrix3();
const _normal = new Vector3();
const _point = new Vector3();

/** Sets `bounds` from the mirror's geometry and world matrix. */
export function updateMirrorBounds( geometry: BufferGeometry, matrixWorld: Matrix4, bounds: MirrorBounds ): void {

	_normal.set( 0, 0, 1 ).applyMatrix3( _normalMatrix.getNormalMatrix( matrixWorld ) ).normalize();
	_point.setFromMatrixPosition( matrixWorld );
	bounds.plane.setFromNormalAndCoplanarPoint( _normal, _point );

	if ( geometry.boundingSphere === null ) geometry.computeBoundingSphere();
	bounds.sphere.copy( geometry.boundingSphere as Sphere ).applyMatrix4( matrixWorld );
	if ( geometry.boundingBox === null ) geometry.computeBoundingBox();
	bounds.box.copy( geometry.boundingBox as Box3 ).applyMatrix4( matrixWorld );

}

/** A reflection camera posed from matrices (render() must not recompute them from position and rotation), and those matrices. */
export function posedByMatrices<C extends Camera>( camera: C, textureMatrix: Matrix4 ): { camera: C; matrices: MirrorCameraMatrices } {

	camera.matrixAutoUpdate = false;
	camera.matrixWorldAutoUpdate = false;
	return {
		camera,
		matrices: {
			matrixWorld: camera.matrixWorld,
			matrixWorldInverse: camera.matrixWorldInverse,
			projectionMatrix: camera.projectionMatrix,
			projectionMatrixInverse: camera.projectionMatrixInverse,
			textureMatrix,
		},
	};

}

/** The eye's near and far (the background reads far), and the layers the pass renders: `layers`, or the eye's. */
export function takeEyeRange( camera: Camera, eye: Camera, layers: Layers | null ): void {

	const from = eye as { near?: number; far?: number };
	const to = camera as { near?: number; far?: number };
	if ( from.near !== undefined ) to.near = from.near;
	if ( from.far !== undefined ) to.far = from.far;
	camera.layers.mask = ( layers ?? eye.layers ).mask;

}
