// The mirror math of StereoReflector (no WebGL): the reflection, the mirrored camera with its
// oblique near plane and texture matrix, culling, the per-eye hook, and option errors.
import { describe, expect, it } from 'vitest';
import {
	ArrayCamera, Layers, Matrix4, OrthographicCamera, PerspectiveCamera, Plane, PlaneGeometry, Scene, Sphere, Vector3, Vector4,
	type WebGLRenderer,
} from 'three';
import { eyeSeesMirror, getEyeIndex, mirrorCamera, onEyeCameras, reflectionMatrix, StereoReflector, type MirrorCameraMatrices } from 'three-local-cubemap';

function mirrorOf( p: Vector3, plane: Plane ): Vector3 {

	return p.clone().addScaledVector( plane.normal, - 2 * plane.distanceToPoint( p ) );

}

/** An eye with an asymmetric frustum (as XR eyes have), looking at the mirror z = 0 from z = 3. */
function eye( x = 0.15 ): PerspectiveCamera {

	const camera = new PerspectiveCamera();
	camera.position.set( x, 1.6, 3 );
	camera.lookAt( 0.1, 1.4, 0 );
	camera.updateMatrixWorld();
	camera.projectionMatrix.makePerspective( - 0.06, 0.04, 0.05, - 0.05, 0.05, 100 );
	camera.projectionMatrixInverse.copy( camera.projectionMatrix ).invert();
	return camera;

}

function matrices(): MirrorCameraMatrices {

	return { matrixWorld: new Matrix4(), matrixWorldInverse: new Matrix4(), projectionMatrix: new Matrix4(), projectionMatrixInverse: new Matrix4(), textureMatrix: new Matrix4() };

}

function clip( m: MirrorCameraMatrices, p: Vector3 ): Vector4 {

	return new Vector4( p.x, p.y, p.z, 1 ).applyMatrix4( m.matrixWorldInverse ).applyMatrix4( m.projectionMatrix );

}

const wall = new Plane( new Vector3( 0, 0, 1 ), 0 ); // z = 0, reflecting towards +z
const tilted = new Plane( new Vector3( 0.3, 0.9, 0.2 ).normalize(), - 0.4 );

describe( 'reflectionMatrix', () => {

	it( 'reflects across the plane, fixes the plane, is its own inverse, has determinant −1', () => {

		const r = reflectionMatrix( tilted, new Matrix4() );
		const p = new Vector3( 1.2, - 0.7, 2.5 );
		expect( p.clone().applyMatrix4( r ).distanceTo( mirrorOf( p, tilted ) ) ).toBeLessThan( 1e-12 );
		const onPlane = tilted.coplanarPoint( new Vector3() ).add( new Vector3( 0.2, 0, - 0.3 ).projectOnPlane( tilted.normal ) );
		expect( onPlane.clone().applyMatrix4( r ).distanceTo( onPlane ) ).toBeLessThan( 1e-12 );
		expect( Math.max( ...r.clone().multiply( r ).elements.map( ( v, i ) => Math.abs( v - new Matrix4().elements[ i ] ) ) ) ).toBeLessThan( 1e-12 );
		expect( r.determinant() ).toBeCloseTo( - 1, 12 );

	} );

} );

describe( 'mirrorCamera', () => {

	it( 'sees a point where the eye sees its mirror image, with x flipped in clip space; the camera is rigid', () => {

		const e = eye();
		const m = mirrorCamera( e, wall, 0, matrices() );
		expect( m.matrixWorld.determinant() ).toBeCloseTo( 1, 10 );

		for ( const p of [ new Vector3( 0.3, 1.5, 1.2 ), new Vector3( - 0.8, 2.1, 0.4 ), new Vector3( 0.1, 0.9, 2.2 ) ] ) {

			const viaMirror = clip( m, p );
			const eyeOfImage = new Vector4( ...mirrorOf( p, wall ).toArray(), 1 ).applyMatrix4( e.matrixWorldInverse ).applyMatrix4( e.projectionMatrix );
			expect( - viaMirror.x / viaMirror.w ).toBeCloseTo( eyeOfImage.x / eyeOfImage.w, 10 );
			expect( viaMirror.y / viaMirror.w ).toBeCloseTo( eyeOfImage.y / eyeOfImage.w, 10 );

		}

	} );

	it( 'negative control: without the flip on both sides of the projection, an asymmetric eye frustum lands elsewhere', () => {

		const e = eye();
		const m = mirrorCamera( e, wall, 0, matrices() );
		const p = new Vector3( 0.3, 1.5, 1.2 );
		const wrong = new Vector4( p.x, p.y, p.z, 1 ).applyMatrix4( m.matrixWorldInverse ).applyMatrix4( e.projectionMatrix );
		const eyeOfImage = new Vector4( ...mirrorOf( p, wall ).toArray(), 1 ).applyMatrix4( e.matrixWorldInverse ).applyMatrix4( e.projectionMatrix );
		expect( Math.abs( - wrong.x / wrong.w - eyeOfImage.x / eyeOfImage.w ) ).toBeGreaterThan( 0.05 );

	} );

	it( 'puts the near plane on the mirror: on it depth −1, behind it clipped, in front inside', () => {

		for ( const plane of [ wall, tilted ] ) {

			const m = mirrorCamera( eye(), plane, 0, matrices() );
			const base = plane.coplanarPoint( new Vector3() );
			const along = new Vector3( 0.1, 0.05, 0 ).projectOnPlane( plane.normal );
			const on = base.clone().add( along );
			const front = on.clone().addScaledVector( plane.normal, 0.5 );
			const behind = on.clone().addScaledVector( plane.normal, - 0.5 );
			const depth = ( p: Vector3 ) => {

				const c = clip( m, p );
				return c.z / c.w;

			};

			expect( depth( on ) ).toBeCloseTo( - 1, 6 );
			expect( depth( front ) ).toBeGreaterThan( - 1 );
			expect( depth( front ) ).toBeLessThan( 1 );
			expect( Math.abs( depth( behind ) ) ).toBeGreaterThan( 1 );

		}

	} );

	it( 'an orthographic eye: the same mirror image, the near plane on the mirror', () => {

		const e = new OrthographicCamera( - 1.2, 0.8, 1, - 1, 0.1, 50 );
		e.position.set( 0.2, 1.6, 3 );
		e.lookAt( 0, 1.5, 0 );
		e.updateMatrixWorld();
		for ( const plane of [ wall, tilted ] ) {

			const m = mirrorCamera( e, plane, 0, matrices() );
			const p = new Vector3( 0.3, 1.5, 1.2 ).addScaledVector( plane.normal, 0.5 );
			const viaMirror = clip( m, p );
			const eyeOfImage = new Vector4( ...mirrorOf( p, plane ).toArray(), 1 ).applyMatrix4( e.matrixWorldInverse ).applyMatrix4( e.projectionMatrix );
			expect( - viaMirror.x / viaMirror.w ).toBeCloseTo( eyeOfImage.x / eyeOfImage.w, 10 );
			expect( viaMirror.y / viaMirror.w ).toBeCloseTo( eyeOfImage.y / eyeOfImage.w, 10 );
			const on = plane.coplanarPoint( new Vector3() ).add( new Vector3( 0.1, 0.05, 0 ).projectOnPlane( plane.normal ) );
			const c = clip( m, on );
			expect( c.z / c.w ).toBeCloseTo( - 1, 6 );
			const behind = clip( m, on.clone().addScaledVector( plane.normal, - 0.5 ) );
			expect( behind.z / behind.w ).toBeLessThan( - 1 );

		}

	} );

	it( 'texture matrix: world point → the texel the reflection camera drew it at', () => {

		const m = mirrorCamera( eye(), tilted, 0, matrices() );
		const p = new Vector3( 0.4, 1.7, 1.1 );
		const c = clip( m, p );
		const t = new Vector4( p.x, p.y, p.z, 1 ).applyMatrix4( m.textureMatrix );
		expect( t.x / t.w ).toBeCloseTo( ( c.x / c.w + 1 ) / 2, 10 );
		expect( t.y / t.w ).toBeCloseTo( ( c.y / c.w + 1 ) / 2, 10 );

	} );

} );

describe( 'eyeSeesMirror', () => {

	const sphere = new Sphere( new Vector3( 0, 1.6, 0 ), 1 );

	it( 'true in front, false from behind the plane, false outside the frustum', () => {

		expect( eyeSeesMirror( eye(), wall, sphere ) ).toBe( true );
		const behind = eye();
		behind.position.z = - 3;
		behind.lookAt( 0, 1.6, 0 );
		behind.updateMatrixWorld();
		expect( eyeSeesMirror( behind, wall, sphere ) ).toBe( false );
		const away = eye();
		away.lookAt( 0, 1.6, 10 );
		away.updateMatrixWorld();
		expect( eyeSeesMirror( away, wall, sphere ) ).toBe( false );

	} );

} );

describe( 'onEyeCameras / getEyeIndex', () => {

	const fakeRenderer = () => ( { info: { render: { frame: 0 } } } ) as unknown as WebGLRenderer;
	type BeforeRender = ( renderer: WebGLRenderer, scene: Scene, camera: unknown, target: null ) => void;
	const render = ( scene: Scene, renderer: WebGLRenderer, camera: unknown ) => {

		( scene.onBeforeRender as unknown as BeforeRender )( renderer, scene, camera, null );
		renderer.info.render.frame ++; // what WebGLRenderer.render() does next

	};

	it( 'gives the XR eyes (or the one camera) before the draws, chains the scene\'s own hook, and unhooks', () => {

		const scene = new Scene();
		const calls: string[] = [];
		const own = () => calls.push( 'own' );
		scene.onBeforeRender = own;
		const renderer = fakeRenderer();
		const left = new PerspectiveCamera(), right = new PerspectiveCamera();
		const xr = new ArrayCamera( [ left, right ] );
		const seen: number[] = [];
		const off = onEyeCameras( scene, ( _r, _s, eyes ) => {

			calls.push( 'hook' );
			seen.push( eyes.length );
			// A pass rendered from the hook does not call it again.
			render( scene, renderer, new PerspectiveCamera() );

		} );

		render( scene, renderer, xr );
		expect( calls ).toEqual( [ 'own', 'hook', 'own' ] );
		expect( seen ).toEqual( [ 2 ] );
		expect( getEyeIndex( scene, renderer, right ) ).toBe( 1 );
		expect( getEyeIndex( scene, renderer, left ) ).toBe( 0 );
		expect( getEyeIndex( scene, renderer, new PerspectiveCamera() ) ).toBe( - 1 );

		const single = new PerspectiveCamera();
		render( scene, renderer, single );
		expect( getEyeIndex( scene, renderer, single ) ).toBe( 0 );
		renderer.info.render.frame ++; // another render in between: stale
		expect( getEyeIndex( scene, renderer, single ) ).toBe( - 1 );

		off();
		expect( scene.onBeforeRender ).toBe( own );

	} );

	it( 'names the bad argument', () => {

		expect( () => onEyeCameras( {} as Scene, () => {} ) ).toThrow( /onEyeCameras: needs a THREE.Scene/ );
		expect( () => onEyeCameras( new Scene(), 3 as never ) ).toThrow( /callback must be a function/ );

	} );

} );

describe( 'StereoReflector options', () => {

	it( 'rejects bad options with the name of the problem', () => {

		expect( () => new StereoReflector( undefined, { resolutionScale: 0 } ) ).toThrow( /StereoReflector: resolutionScale must be a positive number/ );
		expect( () => new StereoReflector( undefined, { textureWidth: 256 } ) ).toThrow( /give both textureWidth and textureHeight/ );
		expect( () => new StereoReflector( undefined, { textureWidth: 1.5, textureHeight: 2 } ) ).toThrow( /textureWidth must be a positive integer/ );
		expect( () => new StereoReflector( undefined, { clipBias: NaN } ) ).toThrow( /clipBias must be a finite number/ );
		expect( () => new StereoReflector( undefined, { probe: {} as never } ) ).toThrow( /probe must be a LocalCubemap/ );
		expect( () => new StereoReflector( undefined, { layers: 3 as never } ) ).toThrow( /layers must be a THREE.Layers/ );
		expect( () => new StereoReflector( undefined, { colour: 1 } as never ) ).toThrow( /unknown option "colour"/ );
		expect( () => new StereoReflector( {} as never ) ).toThrow( /geometry must be a THREE.BufferGeometry/ );

	} );

	it( 'takes good ones', () => {

		const layers = new Layers();
		layers.set( 3 );
		const r = new StereoReflector( new PlaneGeometry( 2, 2 ), { tint: '#ff0000', layers, clipBias: 0.01 } );
		expect( r.tint.getHex() ).toBe( 0xff0000 );
		expect( r.reflectionLayers ).toBe( layers );
		expect( r.material.defines ).toEqual( { USE_STEREO_REFLECTOR: '' } );
		expect( r.getEyeTexture( 0 ) ).toBeNull();
		r.dispose();

	} );

} );
