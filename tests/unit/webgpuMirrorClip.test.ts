// The WebGPU StereoReflector's mirror math for WebGPURenderer's two backends, against the shared
// WebGLRenderer math it wraps: the same image, the oblique near plane on the mirror at WebGPU's near
// depth (0) on the WebGPU backend, and on BOTH backends a texture matrix that samples v down (three
// r187's TextureNode flips render-target v on the WebGL2 backend, WebGPU stores them top row first),
// pinned against the projected mirror image of points. The unwrapped math must get the near plane
// (WebGPU) and the rows (either backend) wrong.
import { describe, expect, it } from 'vitest';
import { Matrix4, PerspectiveCamera, Plane, Sphere, Vector3, Vector4, WebGLCoordinateSystem, WebGPUCoordinateSystem } from 'three';
import { mirrorCamera, type MirrorCameraMatrices } from '../../src/core/math/mirrorCamera.js';
import { eyeSeesMirrorIn, mirrorCameraIn } from '../../src/webgpu/xr/mirrorCameraClip.js';

function matrices(): MirrorCameraMatrices {

	return { matrixWorld: new Matrix4(), matrixWorldInverse: new Matrix4(), projectionMatrix: new Matrix4(),
		projectionMatrixInverse: new Matrix4(), textureMatrix: new Matrix4() };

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

	it( 'in WebGL clip the camera is the shared math itself', () => {

		const direct = mirrorCamera( eye( WebGLCoordinateSystem ), plane, 0, matrices() );
		expect( gl.projectionMatrix.equals( direct.projectionMatrix ) ).toBe( true );
		expect( gl.matrixWorldInverse.equals( direct.matrixWorldInverse ) ).toBe( true );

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

	// The texel a point's reflection is at, computed without the texture matrix: mirror the point
	// across the plane, project it through the eye (x and y of clip agree in both conventions), negate
	// x (the reflection camera renders x-mirrored, mirrorCamera's F), and map NDC to WebGPURenderer's
	// texture coordinates, v down: (x, y) ↦ ((x + 1) / 2, (1 − y) / 2).
	function expectedTexel( coordinateSystem: typeof WebGLCoordinateSystem | typeof WebGPUCoordinateSystem, p: Vector3 ): [ number, number ] {

		const camera = eye( coordinateSystem );
		const image = p.clone().sub( plane.normal.clone().multiplyScalar( 2 * plane.distanceToPoint( p ) ) );
		const clip = new Vector4( image.x, image.y, image.z, 1 ).applyMatrix4( camera.matrixWorldInverse )
			.applyMatrix4( camera.projectionMatrix );
		return [ ( 1 - clip.x / clip.w ) / 2, ( 1 - clip.y / clip.w ) / 2 ];

	}

	it( 'on both backends the texture matrix samples each point\'s reflection where its mirror image projects, v down', () => {

		const backends = [[ 'WebGL2 backend', WebGLCoordinateSystem, gl ], [ 'WebGPU backend', WebGPUCoordinateSystem, gpu ]] as const;
		for ( const [ name, coordinateSystem, m ] of backends ) {

			for ( const p of [ ...onMirror, ...inFront ] ) {

				const [ u, v ] = texture( m, p ), [ eu, ev ] = expectedTexel( coordinateSystem, p );
				expect( u, `${name} u` ).toBeCloseTo( eu, 9 );
				expect( v, `${name} v` ).toBeCloseTo( ev, 9 );

			}

		}

	} );

	it( 'the negative control: WebGLRenderer\'s texture matrix (v up) puts the rows upside down on WebGPURenderer', () => {

		const direct = mirrorCamera( eye( WebGLCoordinateSystem ), plane, 0, matrices() );
		const points = [ ...onMirror, ...inFront ];
		for ( const p of points ) {

			const [ u, v ] = texture( direct, p ), [ eu, ev ] = expectedTexel( WebGLCoordinateSystem, p );
			expect( u ).toBeCloseTo( eu, 9 );
			expect( v, 'the row mirrored about the centre row' ).toBeCloseTo( 1 - ev, 9 );

		}

		// Wrong by |2v − 1| of the image's height: 0.1 is ~26 px of a 256 px eye.
		const rowErrors = points.map( ( p ) => Math.abs( texture( direct, p )[ 1 ] - expectedTexel( WebGLCoordinateSystem, p )[ 1 ] ) );
		expect( Math.max( ...rowErrors ) ).toBeGreaterThan( 0.1 );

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
