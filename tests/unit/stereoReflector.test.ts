// The mirror math of StereoReflector (no WebGL): the reflection, the mirrored camera with its
// oblique near plane and texture matrix, culling, the per-eye hook, and option errors.
import { describe, expect, it } from 'vitest';
import {
	ArrayCamera, Box3, Group, Layers, Matrix4, OrthographicCamera, PerspectiveCamera, Plane, PlaneGeometry, Scene, ShaderChunk, Sphere,
	Vector3, Vector4,
	type ShaderMaterial, type WebGLRenderer,
} from 'three';
import { Reflector, type ReflectorOptions } from 'three/examples/jsm/objects/Reflector.js';
import {
	eyeSeesMirror, getEyeIndex, LocalCubemap, LocalCubemapGroup, mirrorCamera, onEyeCameras, reflectionMatrix, StereoReflector,
	type MirrorCameraMatrices,
	type ReflectorShader as ReflectorShaderContract,
} from 'three-local-cubemap';

import { EyeReflections, type EyeReflection } from '../../src/webgl/xr/eyeReflections.js';

/** three's own shader; @types/three does not declare the static. */
const ReflectorShader = ( Reflector as unknown as { ReflectorShader: ReflectorShaderContract } ).ReflectorShader;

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

	return { matrixWorld: new Matrix4(), matrixWorldInverse: new Matrix4(), projectionMatrix: new Matrix4(),
		projectionMatrixInverse: new Matrix4(), textureMatrix: new Matrix4() };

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
		expect( Math.max( ...r.clone().multiply( r ).elements.map( ( v,
			i ) => Math.abs( v - new Matrix4().elements[ i ] ) ) ) ).toBeLessThan( 1e-12 );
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
			const eyeOfImage = new Vector4( ...mirrorOf( p, wall ).toArray(),
				1 ).applyMatrix4( e.matrixWorldInverse ).applyMatrix4( e.projectionMatrix );
			expect( - viaMirror.x / viaMirror.w ).toBeCloseTo( eyeOfImage.x / eyeOfImage.w, 10 );
			expect( viaMirror.y / viaMirror.w ).toBeCloseTo( eyeOfImage.y / eyeOfImage.w, 10 );

		}

	} );

	it( 'negative control: without the flip on both sides of the projection, an asymmetric eye frustum lands elsewhere', () => {

		const e = eye();
		const m = mirrorCamera( e, wall, 0, matrices() );
		const p = new Vector3( 0.3, 1.5, 1.2 );
		const wrong = new Vector4( p.x, p.y, p.z, 1 ).applyMatrix4( m.matrixWorldInverse ).applyMatrix4( e.projectionMatrix );
		const eyeOfImage = new Vector4( ...mirrorOf( p, wall ).toArray(),
			1 ).applyMatrix4( e.matrixWorldInverse ).applyMatrix4( e.projectionMatrix );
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
			const eyeOfImage = new Vector4( ...mirrorOf( p, plane ).toArray(),
				1 ).applyMatrix4( e.matrixWorldInverse ).applyMatrix4( e.projectionMatrix );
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
		expect( () => new StereoReflector( undefined, { resolutionScale: 0.5, textureWidth: 256 } ) ).toThrow( /give resolutionScale or textureWidth\/textureHeight, not both/ );
		expect( () => new StereoReflector( undefined, { textureWidth: 0.5, textureHeight: 2 } ) ).toThrow( /textureWidth must be a number of pixels, at least 1, got number 0.5/ );
		expect( () => new StereoReflector( undefined, { textureHeight: NaN } ) ).toThrow( /textureHeight must be a number of pixels/ );
		expect( () => new StereoReflector( undefined, { clipBias: NaN } ) ).toThrow( /clipBias must be a finite number/ );
		expect( () => new StereoReflector( undefined, { probe: {} as never } ) ).toThrow( /probe must be a LocalCubemap/ );
		expect( () => new StereoReflector( undefined, { layers: 3 as never } ) ).toThrow( /layers must be a THREE.Layers/ );
		expect( () => new StereoReflector( undefined, { colour: 1 } as never ) ).toThrow( /options has unknown key "colour"/ );
		expect( () => new StereoReflector( {} as never ) ).toThrow( /geometry must be a THREE.BufferGeometry/ );
		expect( () => new StereoReflector( undefined, { multisample: 2.5 } ) ).toThrow( /multisample must be a non-negative integer, got number 2.5/ );
		expect( () => new StereoReflector( undefined, { samples: - 1 } ) ).toThrow( /samples must be a non-negative integer/ );
		expect( () => new StereoReflector( undefined, { multisample: 4, samples: 0 } ) ).toThrow( /multisample \(number 4\) and its alias samples \(number 0\) disagree/ );
		expect( () => new StereoReflector( undefined, { color: 0xff0000, tint: 0x00ff00 } ) ).toThrow( /give color .* or tint .*, not both/ );
		expect( () => new StereoReflector( undefined, { tint: 0x00ff00, blend: 'overlay' } ) ).toThrow( /tint multiplies the reflection; with blend 'overlay' give color instead/ );
		expect( () => new StereoReflector( undefined, { blend: 'screen' as never } ) ).toThrow( /blend must be 'overlay' or 'multiply', got the string 'screen'/ );

	} );

	it( 'takes the package\'s own options as before: tint multiplies, resolutionScale, layers', () => {

		const layers = new Layers();
		layers.set( 3 );
		const r = new StereoReflector( new PlaneGeometry( 2, 2 ), { tint: '#ff0000', layers, clipBias: 0.01, resolutionScale: 0.5 } );
		expect( r.tint.getHex() ).toBe( 0xff0000 );
		expect( r.tint ).toBe( r.material.uniforms.color.value );
		expect( r.material.blend ).toBe( 'multiply' );
		expect( r.reflectionLayers ).toBe( layers );
		expect( r.clipBias ).toBe( 0.01 );
		expect( r.material.defines ).toEqual( { USE_STEREO_REFLECTOR: '', STEREO_REFLECTOR_MULTIPLY: '' } );
		expect( r.getEyeTexture( 0 ) ).toBeNull();
		// Sized per eye from its viewport: 1×1 until the first pass.
		expect( [ r.getRenderTarget().width, r.getRenderTarget().height ] ).toEqual( [ 1, 1 ] );
		r.dispose();

	} );

	it( 'defaults as three\'s Reflector: color 0x7F7F7F by overlay, 512 × 512, multisample 4, clipBias 0', () => {

		const ours = new StereoReflector( new PlaneGeometry( 2, 2 ) );
		const theirs = new Reflector( new PlaneGeometry( 2, 2 ) );
		expect( ours.material.blend ).toBe( 'overlay' );
		expect( ours.material.uniforms.color.value.getHex() ).toBe( ( theirs.material as ShaderMaterial ).uniforms.color.value.getHex() );
		expect( ours.material.uniforms.color.value.getHex() ).toBe( 0x7f7f7f );
		const target = ours.getRenderTarget(), theirTarget = theirs.getRenderTarget();
		expect( [ target.width, target.height, target.samples, target.texture.type ] ).toEqual( [ theirTarget.width, theirTarget.height,
			theirTarget.samples, theirTarget.texture.type ] );
		expect( [ target.width, target.height, target.samples ] ).toEqual( [ 512, 512, 4 ] );
		expect( ours.clipBias ).toBe( 0 );
		ours.dispose();
		theirs.dispose();

	} );

	it( 'takes Reflector\'s options as Reflector does: fractional sizes (floored, as WebGL does with three\'s), one side alone, multisample and its alias samples', () => {

		// innerWidth * devicePixelRatio on some phones.
		// Typed as three's own options: the one-line swap type-checks too.
		const options: ReflectorOptions = { textureWidth: 1078.875, textureHeight: 2340.25, color: 0xc1cbcb, clipBias: 0.003, multisample: 0 };
		const phone = new StereoReflector( undefined, options );
		expect( [ phone.getRenderTarget().width, phone.getRenderTarget().height, phone.getRenderTarget().samples ] ).toEqual( [ 1078, 2340, 0 ] );
		expect( phone.color.getHex() ).toBe( 0xc1cbcb );
		expect( phone.clipBias ).toBe( 0.003 );
		phone.dispose();

		const wide = new StereoReflector( undefined, { textureWidth: 1024 } );
		expect( [ wide.getRenderTarget().width, wide.getRenderTarget().height ] ).toEqual( [ 1024, 512 ] );
		wide.dispose();

		const alias = new StereoReflector( undefined, { samples: 2 } );
		expect( alias.getRenderTarget().samples ).toBe( 2 );
		alias.dispose();
		const both = new StereoReflector( undefined, { samples: 2, multisample: 2 } );
		expect( both.getRenderTarget().samples ).toBe( 2 );
		both.dispose();

	} );

	it( 'runs a shader in Reflector\'s contract (its own uniform copy, name, color) and says what to do where it cannot', () => {

		const r = new StereoReflector( undefined, { shader: ReflectorShader, color: 0x336699 } );
		expect( r.material.builtIn ).toBe( false );
		expect( r.material.name ).toBe( 'ReflectorShader' );
		expect( r.material.fragmentShader ).toBe( ReflectorShader.fragmentShader );
		expect( r.material.uniforms.color.value.getHex() ).toBe( 0x336699 );
		expect( r.material.uniforms.textureMatrix.value ).not.toBe( ReflectorShader.uniforms.textureMatrix.value );
		expect( ReflectorShader.uniforms.color.value ).toBeNull(); // the shared shader object is untouched
		expect( () => {

			r.material.blend = 'multiply';

		} ).toThrow( /blend is the business of your own shader/ );
		r.dispose();

		const noTexture = { ...ReflectorShader, uniforms: { color: { value: null }, textureMatrix: { value: null } } };
		expect( () => new StereoReflector( undefined, { shader: noTexture } ) ).toThrow( /shader.uniforms lacks "tDiffuse": a Reflector shader declares color, tDiffuse and textureMatrix/ );
		expect( () => new StereoReflector( undefined, { shader: { uniforms: {} } as never } ) ).toThrow( /shader needs vertexShader and fragmentShader strings/ );
		expect( () => new StereoReflector( undefined, { shader: ReflectorShader, tint: 0xffffff } ) ).toThrow( /with a shader of your own, give color/ );
		const probe = new LocalCubemap( { position: new Vector3(), box: new Box3( new Vector3( - 1, - 1, - 1 ), new Vector3( 1, 1, 1 ) ),
			resolution: 16 } );
		expect( () => new StereoReflector( undefined, { shader: ReflectorShader, probe } ) ).toThrow( /combined mode \(probe\) needs the built-in shader/ );
		const custom = new StereoReflector( undefined, { shader: ReflectorShader } );
		expect( () => {

			custom.probe = probe;

		} ).toThrow( /combined mode \(probe\) needs the built-in shader/ );
		custom.dispose();
		probe.dispose();

	} );

	it( 'turns combined mode off, with a warning, when its probe or group is disposed under it', () => {

		const box = new Box3( new Vector3( - 1, - 1, - 1 ), new Vector3( 1, 1, 1 ) );
		const warnings: string[] = [];
		const warn = console.warn;
		console.warn = ( message: string ) => warnings.push( message );
		try {

			const probe = new LocalCubemap( { position: new Vector3(), box, resolution: 16 } );
			const mirror = new StereoReflector( undefined, { probe } );
			expect( mirror.probe ).toBe( probe );
			probe.dispose();
			expect( mirror.probe ).toBeNull();
			expect( warnings ).toHaveLength( 1 );
			expect( warnings[ 0 ] ).toMatch( /StereoReflector: its probe was disposed while the mirror used it; combined mode is off/ );

			const group = new LocalCubemapGroup( [ new LocalCubemap( { position: new Vector3(), box, resolution: 16 } ) ] );
			mirror.probe = group;
			group.dispose();
			expect( mirror.probe ).toBeNull();
			expect( warnings[ 1 ] ).toMatch( /its group was disposed/ );

			// A probe the mirror no longer uses, or a disposed mirror, is not followed any more.
			const other = new LocalCubemap( { position: new Vector3(), box, resolution: 16 } );
			mirror.probe = other;
			mirror.probe = null;
			other.dispose();
			const last = new LocalCubemap( { position: new Vector3(), box, resolution: 16 } );
			mirror.probe = last;
			mirror.dispose();
			last.dispose();
			expect( warnings ).toHaveLength( 2 );

		} finally {

			console.warn = warn;

		}

	} );

	it( 'registers its chunks under stereoreflector_*', () => {

		const r = new StereoReflector();
		for ( const name of [ 'stereoreflector_pars_vertex', 'stereoreflector_vertex', 'stereoreflector_pars_fragment', 'stereoreflector_fragment' ] ) {

			expect( ( ShaderChunk as unknown as Record<string, string> )[ name ], name ).toContain( 'USE_STEREO_REFLECTOR' );

		}

		expect( r.material.vertexShader ).toContain( '#include <stereoreflector_vertex>' );
		r.dispose();

	} );

} );

describe( 'StereoReflector and the scene\'s per-eye hook', () => {

	const fakeRenderer = () => ( { info: { render: { frame: 0 } } } ) as unknown as WebGLRenderer;
	type BeforeRender = ( renderer: WebGLRenderer, scene: Scene, camera: unknown, target: null ) => void;
	const render = ( scene: Scene,
		renderer: WebGLRenderer ) => ( scene.onBeforeRender as unknown as BeforeRender )( renderer, scene, new PerspectiveCamera(), null );

	it( 'joins when added (directly or with its group), leaves when removed, follows a group moved to another scene', () => {

		const a = new Scene(), b = new Scene();
		const own = a.onBeforeRender;
		const mirror = new StereoReflector();
		mirror.visible = false; // no pass (no WebGL here): only the hook's bookkeeping runs

		a.add( mirror );
		expect( a.onBeforeRender, 'joined when added' ).not.toBe( own );
		a.remove( mirror );
		expect( a.onBeforeRender, 'left when removed' ).toBe( own );

		const group = new Group();
		group.add( mirror );
		expect( a.onBeforeRender ).toBe( own );
		a.add( group );
		expect( a.onBeforeRender, 'joined with its group' ).not.toBe( own );

		// Moving the group: the mirror gets no event; A's next render finds it gone and follows it to B.
		b.add( group );
		expect( b.onBeforeRender ).toBe( own );
		render( a, fakeRenderer() );
		expect( a.onBeforeRender, 'left A' ).toBe( own );
		expect( b.onBeforeRender, 'joined B' ).not.toBe( own );

		// A group of groups that joins a scene later.
		b.remove( group );
		const outer = new Group();
		outer.add( group );
		render( b, fakeRenderer() );
		expect( b.onBeforeRender, 'left B' ).toBe( own );
		a.add( outer );
		expect( a.onBeforeRender, 'joined A with the outer group' ).not.toBe( own );

		mirror.dispose();
		expect( a.onBeforeRender, 'dispose leaves the hook' ).toBe( own );

	} );

} );

describe( 'EyeReflections (the per-eye targets)', () => {

	const disposed = ( reflection: EyeReflection ) => {

		const state = { disposed: false };
		reflection.target.addEventListener( 'dispose', () => {

			state.disposed = true;

		} );
		return state;

	};

	it( 'makes an eye on first use, trims the eyes beyond the count (leaving XR), frees an unused fallback, and tears down once', () => {

		const reflections = new EyeReflections( { fixed: null, scale: 0.5, samples: 4 } );
		const left = reflections.eye( 0, new PerspectiveCamera() );
		const right = reflections.eye( 1, new PerspectiveCamera() );
		expect( reflections.eye( 0, new PerspectiveCamera() ) ).toBe( left );
		expect( left.target.samples ).toBe( 4 );
		const rightGone = disposed( right );
		reflections.current = right;

		reflections.begin( 1 ); // one eye again
		expect( rightGone.disposed ).toBe( true );
		expect( reflections.peek( 1 ) ).toBeUndefined();
		expect( reflections.current, 'the drawn eye was freed' ).toBeNull();

		const fallback = reflections.fallback( new PerspectiveCamera() );
		const fallbackGone = disposed( fallback );
		reflections.begin( 1 );
		reflections.begin( 1 );
		expect( fallbackGone.disposed, 'still recent' ).toBe( false );
		reflections.begin( 1 );
		expect( fallbackGone.disposed, 'unused for three runs' ).toBe( true );

		// An orthographic eye gets an orthographic camera; the texture matrix object stays.
		const matrix = left.matrices.textureMatrix;
		reflections.eye( 0, new OrthographicCamera() );
		expect( ( left.camera as OrthographicCamera ).isOrthographicCamera ).toBe( true );
		expect( left.matrices.textureMatrix ).toBe( matrix );
		expect( left.matrices.projectionMatrix ).toBe( left.camera.projectionMatrix );

		const leftGone = disposed( left );
		reflections.dispose();
		expect( leftGone.disposed ).toBe( true );
		expect( reflections.peek( 0 ) ).toBeUndefined();

	} );

} );
