// Test page for StereoReflector in emulated WebXR (iwer, Quest 3, both eyes side by side on the
// canvas). The spec drives it through window.__xrTest: build a scene, enter/leave XR, render
// frames, read the canvas, the eye cameras and a log of framebuffer binds and draws.
import {
	BoxGeometry, Box3, Color, Layers, Mesh, MeshBasicMaterial, PerspectiveCamera, PlaneGeometry, Quaternion,
	Euler, LinearSRGBColorSpace, Scene, SphereGeometry, Vector3, Vector4, WebGLRenderTarget, BackSide, type Camera, type WebGLRenderer,
} from 'three';
import { Reflector } from 'three/examples/jsm/objects/Reflector.js';
import { LocalCubemap, LocalCubemapGroup, StereoReflector, onEyeCameras } from 'three-local-cubemap';
import { createEmulatedHeadset } from './emulatedHeadset.js';
import { readDrawingBuffer } from '../../../examples/shared/harness.js';

const WIDTH = 512;
const HEIGHT = 256;
/** Layer of the objects only the reflections see (mirror scene) or of the dynamic objects (combined). */
const MARKER_LAYER = 3;

const { device, renderer } = createEmulatedHeadset( WIDTH, HEIGHT );

const camera = new PerspectiveCamera( 90, WIDTH / HEIGHT, 0.05, 100 );

let scene = new Scene();
let reflector: StereoReflector | null = null;
let threeReflector: Reflector | null = null;
let probe: LocalCubemap | null = null;
let uncorrectedProbe: LocalCubemap | null = null;
let disposeScene: () => void = () => {};

export type SceneKind = 'mirror' | 'combined';
export type MirrorPlacement = 'front' | 'behind' | 'backfacing' | 'rightEyeOnly';

interface BuildOptions {
	placement?: MirrorPlacement;
	/** Negative control of the no-mid-pass-switch test: three's own Reflector, which renders inside the draw. */
	threeReflector?: boolean;
	/** A second StereoReflector behind the viewer, facing the first: a mirror seen in a mirror. */
	facingMirror?: boolean;
}

function pose( position: Vector3, pitch: number ): void {

	device.position.set( position.x, position.y, position.z );
	const q = new Quaternion().setFromEuler( new Euler( pitch, 0, 0 ) );
	device.quaternion.set( q.x, q.y, q.z, q.w );
	camera.position.copy( position );
	camera.quaternion.copy( q );
	camera.updateMatrixWorld();

}

/** A vertical mirror at z = 0 and a red marker in front of it that only the reflection sees. */
function buildMirror( options: BuildOptions ): void {

	scene.background = new Color( 0x000000 );
	pose( new Vector3( 0, 1.6, 2 ), 0 );
	camera.layers.set( 0 );

	const marker = new Mesh( new SphereGeometry( 0.08, 24, 12 ), new MeshBasicMaterial( { color: 0xff0000 } ) );
	marker.position.set( 0.27, 1.53, 1.2 );
	marker.layers.set( MARKER_LAYER );
	marker.name = 'marker';
	scene.add( marker );

	// A dim wall behind the viewer, so the mirror is not all black.
	const wall = new Mesh( new PlaneGeometry( 8, 6 ), new MeshBasicMaterial( { color: 0x202040 } ) );
	wall.position.set( 0, 1.6, 5 );
	wall.rotation.y = Math.PI;
	scene.add( wall );

	const layers = new Layers();
	layers.enable( MARKER_LAYER );
	const placement = options.placement ?? 'front';
	// A small mirror just past the left eye's right frustum edge, inside the right eye's.
	const geometry = placement === 'rightEyeOnly' ? new PlaneGeometry( 0.2, 0.2 ) : new PlaneGeometry( 6, 4 );
	let mirror: Mesh;
	if ( options.threeReflector ) {

		mirror = threeReflector = new Reflector( geometry, { textureWidth: 256, textureHeight: 256, multisample: 0, color: 0xffffff } );
		// The marker layer in three's reflection too. r187 clones one reflection camera per viewing
		// camera (getReflectionCamera, which copies its layers); three 0.170 renders with one fixed
		// `reflector.camera`, whose layers stay as set here.
		const versioned = threeReflector as unknown as { getReflectionCamera?: ( cam: Camera ) => Camera; camera: Camera };
		if ( versioned.getReflectionCamera ) {

			versioned.getReflectionCamera = ( ( original ) => function ( this: Reflector, cam: Camera ) {

				const reflectionCamera = original.call( this, cam );
				reflectionCamera.layers.mask = layers.mask;
				return reflectionCamera;

			} )( versioned.getReflectionCamera );

		} else {

			versioned.camera.layers.mask = layers.mask;

		}

	} else {

		mirror = reflector = new StereoReflector( geometry, { resolutionScale: 1, layers } );

	}

	if ( placement === 'front' ) mirror.position.set( 0, 1.6, 0 );
	if ( placement === 'rightEyeOnly' ) mirror.position.set( 1.5, 1.6, 0.5 );
	if ( placement === 'behind' ) {

		mirror.position.set( 0, 1.6, 8 );
		mirror.rotation.y = Math.PI; // faces the viewer's back

	}

	if ( placement === 'backfacing' ) {

		mirror.position.set( 0, 1.6, 0 );
		mirror.rotation.y = Math.PI; // the viewer is behind its plane

	}

	mirror.name = 'mirror';
	scene.add( mirror );

	let second: StereoReflector | null = null;
	if ( options.facingMirror ) {

		second = new StereoReflector( new PlaneGeometry( 6, 4 ), { resolutionScale: 0.5 } );
		second.position.set( 0, 1.6, 4.5 );
		second.rotation.y = Math.PI;
		second.name = 'second mirror';
		scene.add( second );

	}

	disposeScene = () => {

		second?.dispose();
		second?.geometry.dispose();
		marker.geometry.dispose();
		( marker.material as MeshBasicMaterial ).dispose();
		wall.geometry.dispose();
		( wall.material as MeshBasicMaterial ).dispose();
		reflector?.dispose();
		if ( threeReflector ) {

			threeReflector.dispose();
			threeReflector.geometry.dispose();

		}

	};

}

/** The combined scene's room: flat colours (unlit), so a pixel's colour names the wall it shows. */
export const ROOM = { min: [ - 3, 0, - 4 ], max: [ 3, 3, 3 ] };
export const STATIC_MARKER = [ 0.8, 2.3, - 3.99 ];
export const DYNAMIC_MARKER = [ - 0.7, 2.0, - 1.5 ];
export const PROBE_POSITION = [ 0, 1.5, - 0.5 ];

/** A room with a floor mirror in combined mode: the room from a probe, a dynamic red sphere from the planar pass. */
function buildCombined(): void {

	scene.background = new Color( 0x000000 );
	pose( new Vector3( 0, 1.6, 2 ), - 0.45 );
	camera.layers.set( 0 );
	camera.layers.enable( MARKER_LAYER );

	const box = new Box3( new Vector3( ...ROOM.min ), new Vector3( ...ROOM.max ) );
	const size = box.getSize( new Vector3() );
	// +x, -x, +y, -y (the floor is the mirror), +z, -z
	const colours = [ 0x3050a0, 0xa06020, 0x808080, 0x000000, 0x606030, 0x603080 ];
	const wallMaterials = colours.map( ( color, i ) => new MeshBasicMaterial( { color, side: BackSide, visible: i !== 3 } ) );
	const walls = new Mesh( new BoxGeometry( size.x, size.y, size.z ), wallMaterials );
	box.getCenter( walls.position );
	scene.add( walls );

	const staticMarker = new Mesh( new PlaneGeometry( 0.4, 0.4 ), new MeshBasicMaterial( { color: 0x00ff00 } ) );
	staticMarker.position.set( STATIC_MARKER[ 0 ], STATIC_MARKER[ 1 ], STATIC_MARKER[ 2 ] );
	scene.add( staticMarker );

	const dynamicMarker = new Mesh( new SphereGeometry( 0.12, 24, 12 ), new MeshBasicMaterial( { color: 0xff0000 } ) );
	dynamicMarker.position.set( DYNAMIC_MARKER[ 0 ], DYNAMIC_MARKER[ 1 ], DYNAMIC_MARKER[ 2 ] );
	dynamicMarker.layers.set( MARKER_LAYER );
	scene.add( dynamicMarker );

	probe = new LocalCubemap( { position: new Vector3( ...PROBE_POSITION ), box, resolution: 256 } );
	// The uncorrected control: the same cubemap against a box so large that the correction vanishes.
	uncorrectedProbe = new LocalCubemap( { position: probe.position,
		box: new Box3().setFromCenterAndSize( probe.position, new Vector3( 1e4, 1e4, 1e4 ) ), texture: probe.texture } );

	const dynamicLayers = new Layers();
	dynamicLayers.set( MARKER_LAYER );
	reflector = new StereoReflector( new PlaneGeometry( size.x, size.z ), { resolutionScale: 1, layers: dynamicLayers, probe } );
	reflector.rotation.x = - Math.PI / 2;
	reflector.position.set( walls.position.x, box.min.y, walls.position.z );
	reflector.name = 'mirror';
	scene.add( reflector );
	scene.updateMatrixWorld();

	// Captured with the mirror in the room: it must not sample the cubemap it is drawn into.
	probe.capture( renderer, scene );

	disposeScene = () => {

		walls.geometry.dispose();
		for ( const m of wallMaterials ) m.dispose();
		staticMarker.geometry.dispose();
		( staticMarker.material as MeshBasicMaterial ).dispose();
		dynamicMarker.geometry.dispose();
		( dynamicMarker.material as MeshBasicMaterial ).dispose();
		reflector?.geometry.dispose();
		reflector?.dispose();
		uncorrectedProbe?.dispose();
		probe?.dispose();

	};

}

/** Every bindFramebuffer and draw call of the frames rendered while recording. */
interface GLEvent { kind: 'bind' | 'draw'; framebuffer: number; viewport?: number[] }
let recording: GLEvent[] | null = null;
{

	const gl = renderer.getContext() as WebGL2RenderingContext;
	const ids = new WeakMap<WebGLFramebuffer, number>();
	let nextId = 1;
	let drawFramebuffer = 0;
	const idOf = ( fb: WebGLFramebuffer | null ) => {

		if ( fb === null ) return 0;
		let id = ids.get( fb );
		if ( id === undefined ) ids.set( fb, id = nextId ++ );
		return id;

	};

	const bind = gl.bindFramebuffer.bind( gl );
	gl.bindFramebuffer = ( target: GLenum, fb: WebGLFramebuffer | null ) => {

		if ( target === gl.FRAMEBUFFER || target === gl.DRAW_FRAMEBUFFER ) {

			drawFramebuffer = idOf( fb );
			recording?.push( { kind: 'bind', framebuffer: drawFramebuffer } );

		}

		bind( target, fb );

	};

	for ( const name of [ 'drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced' ] as const ) {

		const original = ( gl[ name ] as ( ...args: unknown[] ) => void ).bind( gl );
		( gl as unknown as Record<string, unknown> )[ name ] = ( ...args: unknown[] ) => {

			if ( recording ) recording.push( { kind: 'draw', framebuffer: drawFramebuffer,
				viewport: Array.from( gl.getParameter( gl.VIEWPORT ) as Int32Array ) } );
			original( ...args );

		};

	}

}

let shareLeft = false;
let lastPixels = '';

function installShareLeft(): void {

	const r = reflector as StereoReflector;
	const pick = r.onBeforeRender.bind( r );
	// The negative control: every eye samples the left eye's texture with the left eye's matrix.
	r.onBeforeRender = ( rend: WebGLRenderer, sc: Scene, cam: Camera ) => {

		pick( rend, sc, cam );
		if ( ! shareLeft ) return;
		const texture = r.getEyeTexture( 0 );
		const matrix = r.getEyeTextureMatrix( 0 );
		if ( texture && matrix ) {

			r.material.uniforms.tDiffuse.value = texture;
			r.material.uniforms.textureMatrix.value.multiplyMatrices( matrix, r.matrixWorld );

		}

	};

}

function frames( count: number, record = false ): Promise<GLEvent[]> {

	return new Promise( ( resolve ) => {

		let n = 0;
		const log: GLEvent[] = [];
		renderer.setAnimationLoop( () => {

			n ++;
			// Only the last frame is logged: the first ones may still compile programs.
			recording = record && n === count ? log : null;
			renderer.render( scene, camera );
			recording = null;
			for ( let e = renderer.getContext().getError(), i = 0; e !== 0 && i < 8; e = renderer.getContext().getError(), i ++ ) {

				console.error( `WebGL error ${e} in frame ${n}` );

			}

			if ( n >= count ) {

				lastPixels = readDrawingBuffer( renderer );

				renderer.setAnimationLoop( null );
				resolve( log );

			}

		} );

	} );

}

const api = {

	build( kind: SceneKind, options: BuildOptions = {} ): void {

		disposeScene();
		reflector = null;
		threeReflector = null;
		probe = uncorrectedProbe = null;
		shareLeft = false;
		scene = new Scene();
		if ( kind === 'mirror' ) buildMirror( options );
		else buildCombined();
		if ( reflector ) installShareLeft();

	},

	async enter(): Promise<void> {

		const session = await ( navigator as Navigator & { xr: XRSystem } )
			.xr.requestSession( 'immersive-vr', { requiredFeatures: [ 'local-floor' ] } );
		await renderer.xr.setSession( session as unknown as XRSession );

	},

	async exit(): Promise<void> {

		const session = renderer.xr.getSession();
		if ( ! session ) return;
		const ended = new Promise<void>( ( resolve ) => renderer.xr.addEventListener( 'sessionend', () => resolve() ) );
		await session.end();
		await ended;

	},

	frames( count: number ): Promise<void> {

		return frames( count ).then( () => undefined );

	},

	/** Renders `count` frames and returns the GL calls of the last one. */
	record( count: number ): Promise<GLEvent[]> {

		return frames( count, true );

	},

	/** The canvas as drawn by the last frame of frames()/record(), as a PNG data URL. */
	canvas(): string {

		return lastPixels;

	},

	/** The cameras the last frame was drawn with: both eyes in XR, else the one camera. */
	eyes(): Array<{ projection: number[]; view: number[]; viewport: number[] }> {

		const cameras = renderer.xr.isPresenting ? renderer.xr.getCamera().cameras : [ camera ];
		return cameras.map( ( c ) => {

			const viewport = ( c as { viewport?: { x: number; y: number; z: number; w: number } } ).viewport;
			return {
				projection: c.projectionMatrix.toArray(),
				view: c.matrixWorldInverse.toArray(),
				viewport: viewport ? [ viewport.x, viewport.y, viewport.z, viewport.w ] : [ 0, 0, WIDTH, HEIGHT ],
			};

		} );

	},

	/** The mirror's plane (unit normal, constant) in world space. */
	mirrorPlane(): number[] {

		const mirror = scene.getObjectByName( 'mirror' ) as Mesh;
		mirror.updateMatrixWorld();
		const n = new Vector3( 0, 0, 1 ).transformDirection( mirror.matrixWorld );
		const p = new Vector3().setFromMatrixPosition( mirror.matrixWorld );
		return [ n.x, n.y, n.z, - n.dot( p ) ];

	},

	markerPosition(): number[] {

		return ( scene.getObjectByName( 'marker' ) as Mesh ).position.toArray();

	},

	/** The combined scene's markers: a green patch on the far wall (static), a red sphere (dynamic layer). */
	markers(): { STATIC_MARKER: number[]; DYNAMIC_MARKER: number[] } {

		return { STATIC_MARKER, DYNAMIC_MARKER };

	},

	shareLeftTexture( on: boolean ): void {

		shareLeft = on;

	},

	/**
	 * Combined mode with a group, on the desktop camera (not presenting), linear output and the
	 * multiply blend with white, so a pixel is the static lookup itself: the mirror with the probe,
	 * with a group of that probe alone, with each of two probes alone (the first one's weight
	 * fading from 1 at x = -1 to 0 at x = 1 across the floor, in front of the second, which takes the
	 * rest), and with the group of the two. Per mirror pixel: each probe's share at its floor point.
	 */
	groupCombined() {

		if ( ! reflector || ! probe ) throw new Error( 'build the combined scene first' );
		const room = new Box3( new Vector3( ...ROOM.min ), new Vector3( ...ROOM.max ) );
		const west = new LocalCubemap( { position: probe.position.clone(), box: room, texture: probe.texture,
			influence: new Box3( new Vector3( - 4, - 3, - 6 ), new Vector3( 1, 6, 5 ) ), blendDistance: 2, priority: 1 } );
		const second = new LocalCubemap( { position: new Vector3( 1.8, 1.1, 1.6 ), box: room, resolution: 256 } ).capture( renderer, scene );
		const east = new LocalCubemap( { position: second.position.clone(), box: room, texture: second.texture,
			influence: new Box3( new Vector3( - 10, - 10, - 10 ), new Vector3( 10, 10, 10 ) ) } );
		const one = new LocalCubemapGroup( [ probe ] );
		const two = new LocalCubemapGroup( [ west, east ] );
		const saved = { colorSpace: renderer.outputColorSpace, blend: reflector.material.blend, color: reflector.color.getHex(),
			probe: reflector.probe };
		renderer.outputColorSpace = LinearSRGBColorSpace;
		reflector.material.blend = 'multiply';
		reflector.color.set( 0xffffff );
		const gl = renderer.getContext();
		const width = gl.drawingBufferWidth, height = gl.drawingBufferHeight;
		const render = ( source: LocalCubemap | LocalCubemapGroup ) => {

			reflector!.probe = source;
			renderer.render( scene, camera );
			const out = new Uint8Array( width * height * 4 );
			gl.readPixels( 0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, out );
			return Array.from( out );

		};

		const images = { probe: render( probe ), one: render( one ), west: render( west ), east: render( east ), two: render( two ) };
		const slot = [ west, east ].map( ( p ) => two.order.indexOf( p ) );
		// The floor point of each pixel (bottom row first, as readPixels): [ west share, east share ], or null off the mirror.
		const shares: Array<number[] | null> = [];
		for ( let y = 0; y < height; y ++ ) for ( let x = 0; x < width; x ++ ) {

			const origin = camera.position.clone();
			const direction = new Vector3( ( x + 0.5 ) / width * 2 - 1, ( y + 0.5 ) / height * 2 - 1, 0.5 ).unproject( camera ).sub( origin )
				.normalize();
			const t = - origin.y / direction.y;
			const hit = origin.addScaledVector( direction, t );
			const onMirror = t > 0 && hit.x > room.min.x + 0.05 && hit.x < room.max.x - 0.05 && hit.z > room.min.z + 0.05
				&& hit.z < room.max.z - 0.05;
			const s = two.sharesAt( hit ).shares;
			shares.push( onMirror ? slot.map( ( i ) => s[ i ] ) : null );

		}

		renderer.outputColorSpace = saved.colorSpace;
		reflector.material.blend = saved.blend;
		reflector.color.setHex( saved.color );
		reflector.probe = saved.probe;
		one.remove( probe ); // the combined scene's probe stays
		one.dispose();
		two.dispose(); // west and east (east's texture is second's)
		second.dispose();
		return { images, shares };

	},

	setProbeCorrection( on: boolean ): void {

		if ( reflector && probe && uncorrectedProbe ) reflector.probe = on ? probe : uncorrectedProbe;

	},

	/**
	 * The control of the combined test: no planar pass, the dynamic sphere baked into the probe
	 * instead, as a plain local cubemap would show it.
	 */
	dynamicFromProbe(): void {

		if ( ! reflector || ! probe ) return;
		const all = new Layers();
		all.enableAll();
		probe.capture( renderer, scene, { layers: all } );
		const none = new Layers();
		none.disableAll();
		reflector.reflectionLayers = none;

	},

	/**
	 * Renderer state after one desktop render with a user's own viewport, scissor, clear colour,
	 * autoClear and render target: with the reflector's passes, without them (the mirror hidden),
	 * and with a per-eye hook that changes the clear colour and forgets to put it back (the control).
	 */
	stateAroundRender( intoTarget: boolean ) {

		const target = new WebGLRenderTarget( 200, 100 );
		const read = () => {

			const gl = renderer.getContext();
			return {
				renderTarget: renderer.getRenderTarget() === target ? 'user target' : renderer.getRenderTarget() === null ? 'canvas' : 'other',
				viewport: renderer.getCurrentViewport( new Vector4() ).toArray(),
				scissor: renderer.getScissor( new Vector4() ).toArray(),
				scissorTest: renderer.getScissorTest(),
				clearColor: renderer.getClearColor( new Color() ).getHex(),
				clearAlpha: renderer.getClearAlpha(),
				autoClear: renderer.autoClear,
				xrEnabled: renderer.xr.enabled,
				shadowAutoUpdate: renderer.shadowMap.autoUpdate,
				glViewport: Array.from( gl.getParameter( gl.VIEWPORT ) as Int32Array ),
				glScissor: Array.from( gl.getParameter( gl.SCISSOR_BOX ) as Int32Array ),
				glScissorTest: gl.isEnabled( gl.SCISSOR_TEST ),
				background: scene.background === null ? null : ( scene.background as Color ).getHex(),
			};

		};

		const renderOnce = () => {

			// A render target carries its own viewport and scissor; the canvas's are the renderer's.
			target.viewport.set( 10, 20, 120, 60 );
			target.scissor.set( 5, 6, 100, 50 );
			target.scissorTest = true;
			renderer.setViewport( 10, 20, 120, 60 );
			renderer.setScissor( 5, 6, 100, 50 );
			renderer.setScissorTest( true );
			renderer.setRenderTarget( intoTarget ? target : null );
			renderer.setClearColor( 0x123456, 0.5 );
			renderer.autoClear = false;
			renderer.clear();
			renderer.render( scene, camera );
			const state = read();
			renderer.setRenderTarget( null );
			renderer.setScissorTest( false );
			renderer.setViewport( 0, 0, WIDTH, HEIGHT );
			renderer.setScissor( 0, 0, WIDTH, HEIGHT );
			renderer.setClearColor( 0x000000, 1 );
			renderer.autoClear = true;
			return state;

		};

		const r = reflector as StereoReflector;
		const withPasses = renderOnce();
		const passes = r.info.passes;
		r.visible = false;
		const without = renderOnce();
		r.visible = true;
		const off = onEyeCameras( scene, ( rend ) => rend.setClearColor( 0xff00ff, 1 ) );
		const leaky = renderOnce();
		off();
		target.dispose();
		return { withPasses, passes, without, leaky };

	},

	/** GPU resources and the renderer state a pass could leave wrong. */
	state() {

		const gl = renderer.getContext();
		return {
			memory: { ...renderer.info.memory },
			programs: renderer.info.programs?.length ?? - 1,
			renderTarget: renderer.getRenderTarget() === null ? null : 'set',
			xrEnabled: renderer.xr.enabled,
			presenting: renderer.xr.isPresenting,
			shadowAutoUpdate: renderer.shadowMap.autoUpdate,
			clearColor: renderer.getClearColor( new Color() ).getHex(),
			clearAlpha: renderer.getClearAlpha(),
			glViewport: Array.from( gl.getParameter( gl.VIEWPORT ) as Int32Array ),
			glScissor: Array.from( gl.getParameter( gl.SCISSOR_BOX ) as Int32Array ),
			scissorTest: gl.isEnabled( gl.SCISSOR_TEST ),
			framebufferBound: gl.getParameter( gl.FRAMEBUFFER_BINDING ) !== null,
			canvas: [ renderer.domElement.width, renderer.domElement.height ],
		};

	},

	info( name = 'mirror' ) {

		const r = name === 'mirror' ? reflector : scene.getObjectByName( name ) as StereoReflector | undefined;
		return r ? { ...r.info } : null;

	},

};

declare global {
	interface Window { __xrTest: typeof api; __xrTestReady?: boolean }
}

window.__xrTest = api;
window.__xrTestReady = true;
