// The WebGPU StereoReflector's mirror math in WebGPU's clip convention (z in [0, 1], v down),
// against the shared WebGL-clip math it wraps: the same image, the oblique near plane on the mirror
// at WebGPU's near depth (0), and v flipped (on both backends: three's node materials sample render
// targets with v down, the WebGL2 backend flipping it for GL's storage). The direct call, unwrapped, must get the near plane wrong.
import { describe, expect, it } from 'vitest';
import { Matrix4, PerspectiveCamera, Plane, Sphere, Vector3, Vector4, WebGLCoordinateSystem, WebGPUCoordinateSystem } from 'three';
import { mirrorCamera, type MirrorCameraMatrices } from '../../src/xr/mirrorCamera.js';
import { eyeSeesMirrorIn, mirrorCameraIn } from '../../src/webgpu/xr/mirrorCameraClip.js';

function matrices(): MirrorCameraMatrices {

	return { matrixWorld: new Matrix4(), matrixWorldInverse: new Matrix4(), projectionMatrix: new Matrix4(), projectionMatrixInverse: new Matrix4(), textureMatrix: new Matrix4() };

}

function eye( coordinateSystem: typeof WebGLCoordinateSystem | typeof WebGPUCoordinateSystem ): PerspectiveCamera {

	const camera = new PerspectiveCamera( 80, 1.2, 0.05, 50 );
	camera.coordinateSystem = coordinateSystem;
	camera.position.set( 0.15, 1.6, 2 );
	camera.rotation.set( - 0.2, 0.1, 0 );
	camera.updateMatrixWorld();
	camera.updateProjectionMatrix();
	return camera;

}

/** Clip → NDC of world point p through the mirrored camera. */
function ndc( m: MirrorCameraMatrices, p: Vector3 ): Vector3 {

	const v = new Vector4( p.x, p.y, p.z, 1 ).applyMatrix4( m.matrixWorldInverse ).applyMatrix4( m.projectionMatrix );
	return new Vector3( v.x / v.w, v.y / v.w, v.z / v.w );

}

function texture( m: MirrorCameraMatrices, p: Vector3 ): [ number, number ] {

	const v = new Vector4( p.x, p.y, p.z, 1 ).applyMatrix4( m.textureMatrix );
	return [ v.x / v.w, v.y / v.w ];

}

describe( 'the WebGPU mirror math (mirrorCameraClip)', () => {

	// A wall mirror at z = 0 facing +z, and points on it and in front of it (all in view).
	const plane = new Plane( new Vector3( 0, 0, 1 ), 0 );
	const onMirror = [ new Vector3( 0.3, 1.2, 0 ), new Vector3( - 0.4, 1.7, 0 ), new Vector3( 0.1, 1.4, 0 ) ];
	const inFront = [ new Vector3( 0.2, 1.3, 1.2 ), new Vector3( - 0.3, 1.5, 0.6 ) ];

	const gl = mirrorCameraIn( WebGLCoordinateSystem, eye( WebGLCoordinateSystem ), plane, 0, matrices() );
	const gpu = mirrorCameraIn( WebGPUCoordinateSystem, eye( WebGPUCoordinateSystem ), plane, 0, matrices() );

	it( 'in WebGL clip it is the shared math itself, but for v (node materials sample every render target with v down)', () => {

		const direct = mirrorCamera( eye( WebGLCoordinateSystem ), plane, 0, matrices() );
		expect( gl.projectionMatrix.equals( direct.projectionMatrix ) ).toBe( true );
		for ( const p of [ ...onMirror, ...inFront ] ) {

			const [ u0, v0 ] = texture( direct, p ), [ u1, v1 ] = texture( gl, p );
			expect( u1 ).toBeCloseTo( u0, 9 );
			expect( v1 ).toBeCloseTo( 1 - v0, 9 );

		}

	} );

	it( 'puts the oblique near plane on the mirror at WebGPU\'s near depth 0 (WebGL\'s −1), the image alike', () => {

		for ( const p of onMirror ) {

			expect( ndc( gl, p ).z ).toBeCloseTo( - 1, 6 );
			expect( ndc( gpu, p ).z ).toBeCloseTo( 0, 6 );

		}

		for ( const p of [ ...onMirror, ...inFront ] ) {

			const a = ndc( gl, p ), b = ndc( gpu, p );
			expect( b.x ).toBeCloseTo( a.x, 9 );
			expect( b.y ).toBeCloseTo( a.y, 9 );
			// Depth order kept: WebGPU's z is WebGL's remapped, (z + 1) / 2.
			expect( b.z ).toBeCloseTo( ( a.z + 1 ) / 2, 6 );

		}

	} );

	it( 'samples alike in both conventions: v down, as three\'s node materials read render targets on either backend', () => {

		const direct = mirrorCamera( eye( WebGLCoordinateSystem ), plane, 0, matrices() );
		for ( const p of [ ...onMirror, ...inFront ] ) {

			const [ u0, v0 ] = texture( direct, p ), [ u1, v1 ] = texture( gpu, p );
			expect( u1 ).toBeCloseTo( u0, 9 );
			expect( v1 ).toBeCloseTo( 1 - v0, 9 );
			const [ u2, v2 ] = texture( gl, p );
			expect( u2 ).toBeCloseTo( u1, 9 );
			expect( v2 ).toBeCloseTo( v1, 9 );

		}

	} );

	it( 'the negative control: the WebGL math on a WebGPU projection misplaces the near plane', () => {

		const unwrapped = mirrorCamera( eye( WebGPUCoordinateSystem ), plane, 0, matrices() );
		const errors = onMirror.map( ( p ) => Math.abs( ndc( unwrapped, p ).z - 0 ) );
		expect( Math.max( ...errors ) ).toBeGreaterThan( 1e-3 );

	} );

	it( 'sees the mirror in either convention alike', () => {

		const sphere = new Sphere( new Vector3( 0, 1.6, 0 ), 1 );
		expect( eyeSeesMirrorIn( WebGPUCoordinateSystem, eye( WebGPUCoordinateSystem ), plane, sphere ) ).toBe( true );
		expect( eyeSeesMirrorIn( WebGLCoordinateSystem, eye( WebGLCoordinateSystem ), plane, sphere ) ).toBe( true );
		const behind = new Sphere( new Vector3( 0, 1.6, 9 ), 0.5 );
		expect( eyeSeesMirrorIn( WebGPUCoordinateSystem, eye( WebGPUCoordinateSystem ), plane, behind ) ).toBe( false );

	} );

} );
