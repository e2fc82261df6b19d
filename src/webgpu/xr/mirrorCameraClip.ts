// The shared mirror math (src/core/math/mirrorCamera.ts) is written for WebGLRenderer: clip z in [−1, 1],
// render targets sampled with v up. WebGPURenderer samples render targets with v down on BOTH its
// backends (WebGPU's textures are stored top row first; on the WebGL2 backend three's TextureNode
// flips v of every render-target texture, builder.isFlipY()), so the texture matrix always gets v
// flipped; only the WebGPU backend's clip z runs over [0, 1] and needs the depth remap. These wrap
// the math for either backend, so nothing is written twice.
import { Matrix4, WebGPUCoordinateSystem, type Box3, type Camera, type CoordinateSystem, type Plane, type Sphere } from 'three';
import { eyeSeesMirror, mirrorCamera, type MirrorCameraMatrices } from '../../core/math/mirrorCamera.js';

/** WebGPU clip → WebGL clip: z ↦ 2z − w. */
const WEBGPU_TO_WEBGL_DEPTH = new Matrix4().set( 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2, - 1, 0, 0, 0, 1 );
/** WebGL clip → WebGPU clip: z ↦ (z + w) / 2. */
const WEBGL_TO_WEBGPU_DEPTH = new Matrix4().set( 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 1 );
/** v ↦ 1 − v (texture coordinates are projective: applied to x, y, z, w before the divide). */
const FLIP_V = new Matrix4().set( 1, 0, 0, 0, 0, - 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1 );

interface EyeInWebGLClip { matrixWorld: Matrix4; matrixWorldInverse: Matrix4; projectionMatrix: Matrix4; isOrthographicCamera?: boolean }

const _eye: EyeInWebGLClip = { matrixWorld: new Matrix4(), matrixWorldInverse: new Matrix4(), projectionMatrix: new Matrix4() };

/** `eye` as the WebGL-clip math wants it: itself, or a copy with its projection's depth remapped. */
function inWebGLClip( eye: Camera, coordinateSystem: CoordinateSystem ): Camera {

	if ( coordinateSystem !== WebGPUCoordinateSystem ) return eye;
	_eye.matrixWorld.copy( eye.matrixWorld );
	_eye.matrixWorldInverse.copy( eye.matrixWorldInverse );
	_eye.projectionMatrix.multiplyMatrices( WEBGPU_TO_WEBGL_DEPTH, eye.projectionMatrix );
	_eye.isOrthographicCamera = ( eye as { isOrthographicCamera?: boolean } ).isOrthographicCamera;
	// The cast: the mirror math reads only the matrices and the flag set here, not a whole Camera.
	return _eye as unknown as Camera;

}

/**
 * mirrorCamera() for WebGPURenderer, an eye whose projection is in `coordinateSystem`'s clip space
 * (the backend's); the results are in it too, and the texture matrix samples with WebGPURenderer's v down.
 */
export function mirrorCameraIn( coordinateSystem: CoordinateSystem, eye: Camera, plane: Plane, clipBias: number,
	out: MirrorCameraMatrices ): MirrorCameraMatrices {

	mirrorCamera( inWebGLClip( eye, coordinateSystem ), plane, clipBias, out );
	if ( coordinateSystem === WebGPUCoordinateSystem ) {

		out.projectionMatrix.premultiply( WEBGL_TO_WEBGPU_DEPTH );
		out.projectionMatrixInverse.copy( out.projectionMatrix ).invert();

	}

	// Both backends: render targets are sampled v down (see the top of this file).
	out.textureMatrix.premultiply( FLIP_V );
	return out;

}

/** eyeSeesMirror() for an eye whose projection is in `coordinateSystem`'s clip space. */
export function eyeSeesMirrorIn( coordinateSystem: CoordinateSystem, eye: Camera, plane: Plane, worldSphere: Sphere,
	worldBox?: Box3 ): boolean {

	return eyeSeesMirror( inWebGLClip( eye, coordinateSystem ), plane, worldSphere, worldBox );

}
