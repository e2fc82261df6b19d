// Two scenes on WebGPURenderer, node materials bound with three-local-cubemap/webgpu: the
// reflections room (default) and the frozen lake (?scene=lake), whose StereoReflector reflects per
// eye in WebXR. WebGPU where the browser has it, else three's WebGL2 backend; ?test forces that
// backend (the one headless browsers have, so the pixel tests always see the same one), and so does
// the lake: three r187's WebXR on WebGPURenderer has multiview only on the WebGL2 backend.
// ?emulate: iwer's emulated Quest 3 on the lake, multiview through its layers polyfill (see
// ../shared/webgpuXR.ts); press ENTER VR.
import { Euler, Quaternion } from 'three';
import { WebGPURenderer } from 'three/webgpu';
import { VRButton } from 'three/examples/jsm/webxr/VRButton.js';
import { XRDevice, metaQuest3 } from 'iwer';
import GUI from 'lil-gui';
import { addInfo, isTest, params } from '../shared/harness.js';
import { EXAMPLES } from '../shared/catalogue.js';
import { installRuntimeWithLayers, readXREyes, shimMultiviewAttach, type EyeImage } from '../shared/webgpuXR.js';
import { createReflectionsRoom } from './room.js';
import { createFrozenLake, type LakeScene } from './lake.js';
import type { ExampleScene } from './scene.js';
import { finishLoading, loadingScreen, readyToDraw } from '../shared/loading.js';

const title = EXAMPLES.find( ( e ) => e.name === 'webgpu' )?.title;
loadingScreen( title );

const SCENES = { room: 'the reflections room', lake: 'the frozen lake' } as const;
type SceneName = keyof typeof SCENES;
const emulate = params.has( 'emulate' );
const requested = params.get( 'scene' ) ?? ( emulate ? 'lake' : 'room' );
if ( ! ( requested in SCENES ) ) throw new Error( 'three-local-cubemap example: ?scene must be one of ' +
	`${Object.keys( SCENES ).join( ', ' )}, got "${requested}"` );
const sceneName = requested as SceneName;
const xrScene = sceneName === 'lake';

// The emulated headset must be installed before anything asks navigator.xr.
let device: XRDevice | null = null;
if ( emulate && xrScene ) {

	device = new XRDevice( metaQuest3, { stereoEnabled: true } );
	installRuntimeWithLayers( device );
	device.stereoEnabled = true;
	device.ipd = Number( params.get( 'ipd' ) ?? 0.063 );
	device.position.set( 0, 1.6, 0 );
	const look = new Quaternion().setFromEuler( new Euler( - 0.42, 0, 0 ) );
	device.quaternion.set( look.x, look.y, look.z, look.w );

}

let gl: WebGL2RenderingContext | null = null;
let renderer: WebGPURenderer;
if ( xrScene ) {

	// Our own WebGL2 context: XR-compatible from the start, and the emulation's multiview shim on it.
	// Emulated, without MSAA: three asks a multisampled multiview target of an antialiased context,
	// which desktop Chromium's OVR_multiview2 does not have.
	const antialias = ! isTest && ! device;
	const canvas = document.createElement( 'canvas' );
	gl = canvas.getContext( 'webgl2', { antialias, xrCompatible: true } as WebGLContextAttributes ) as WebGL2RenderingContext;
	if ( device ) shimMultiviewAttach( gl );
	renderer = new WebGPURenderer( { canvas, context: gl, forceWebGL: true, multiview: true,
		antialias } as ConstructorParameters<typeof WebGPURenderer>[ 0 ] );

} else {

	renderer = new WebGPURenderer( { antialias: ! isTest, forceWebGL: isTest } );

}

renderer.setPixelRatio( isTest ? 1 : Math.min( window.devicePixelRatio, 2 ) );
renderer.setSize( window.innerWidth, window.innerHeight );
document.body.appendChild( renderer.domElement );
await renderer.init();
if ( xrScene ) {

	renderer.xr.enabled = true;
	renderer.xr.setReferenceSpaceType( 'local-floor' );

}

// The WebGPU entry has no probe files yet (no load()): the probe is captured here, live, with
// captureAsync() (a task per step, the loading screen following).
const screen = loadingScreen();
const capturing = 'Building the scene and capturing the probe';
await screen.step( capturing, 0, 1, 'the WebGPU entry captures live: it has no baked files yet' );
const capture = { onProgress: ( fraction: number, step: string ) => screen.set( capturing, fraction, 1, step ) };
const example: ExampleScene = await ( xrScene ? createFrozenLake( renderer, capture ) : createReflectionsRoom( renderer, capture ) );
const { scene, camera } = example;
const lake = xrScene ? ( example as LakeScene ).lake : null;
const backend = ( renderer.backend as { isWebGPUBackend?: boolean } ).isWebGPUBackend ? 'WebGPU' : 'its WebGL2 backend';
const xrNote = ! xrScene ? '' : emulate ? ' Emulated Quest 3: press ENTER VR to see both eyes.'
	: ' Add <code>?emulate</code> to the address for an emulated headset.';
const info = addInfo( `<b>${title}</b><br>On <code>WebGPURenderer</code> (${backend}). ${example.info}${xrNote}<br><span ` +
	'id="passes"></span>' );
const passesLabel = info.querySelector( '#passes' ) as HTMLElement;

if ( ! isTest ) {

	const gui = new GUI( { title: 'Local cubemap (WebGPU)' } );
	const choice = { scene: sceneName };
	const sceneByLabel = Object.fromEntries( Object.entries( SCENES ).map( ( [ k, v ] ) => [ v, k ] ) );
	gui.add( choice, 'scene', sceneByLabel ).name( 'scene' ).onChange( ( name: SceneName ) => {

		const next = new URLSearchParams( location.search );
		next.set( 'scene', name );
		if ( name !== 'lake' ) next.delete( 'emulate' );
		location.search = next.toString();

	} );
	example.panel( gui );
	if ( xrScene ) document.body.appendChild( VRButton.createButton( renderer as never ) );

}

/** A test has no one to press the button: it enters at once, on the Layers API (multiview's condition). */
async function enterEmulatedSession(): Promise<void> {

	const session = await ( navigator as Navigator & { xr: XRSystem } )
		.xr.requestSession( 'immersive-vr', { requiredFeatures: [ 'local-floor', 'layers' ] } );
	await renderer.xr.setSession( session as never );

}

window.__example = { renderer, scene, camera, device, sceneName, ...example.handles };

window.addEventListener( 'resize', () => {

	renderer.setSize( window.innerWidth, window.innerHeight );
	camera.aspect = window.innerWidth / window.innerHeight;
	camera.updateProjectionMatrix();

} );

/** Both eyes side by side, as a PNG data URL. */
function eyesImage( eyes: EyeImage[] ): string {

	const canvas = document.createElement( 'canvas' );
	canvas.width = eyes.reduce( ( w, eye ) => w + eye.width, 0 );
	canvas.height = Math.max( ...eyes.map( ( eye ) => eye.height ) );
	const context = canvas.getContext( '2d' ) as CanvasRenderingContext2D;
	let x = 0;
	for ( const eye of eyes ) {

		context.putImageData( new ImageData( new Uint8ClampedArray( eye.data ), eye.width, eye.height ), x, 0 );
		x += eye.width;

	}

	return canvas.toDataURL( 'image/png' );

}

const GL_ERRORS: Record<number, string> = { 0x0500: 'INVALID_ENUM', 0x0501: 'INVALID_VALUE', 0x0502: 'INVALID_OPERATION',
	0x0505: 'OUT_OF_MEMORY', 0x0506: 'INVALID_FRAMEBUFFER_OPERATION' };
const backendGL = ( renderer.backend as { gl?: WebGL2RenderingContext } ).gl ?? null;

/** Pending WebGL errors: reported on the console (where the tests catch them) when they are three's. */
function drainGLErrors( report: string | null ): void {

	if ( backendGL === null ) return;
	for ( let error = backendGL.getError(), n = 0; error !== backendGL.NO_ERROR && n < 16; error = backendGL.getError(), n ++ ) {

		if ( report !== null ) console.error( `WebGL error ${GL_ERRORS[ error ] ?? error} ${report}` );

	}

}

// The loop. Under ?test: fixed steps and a fixed number of frames, then the image; with ?emulate
// the desktop frames first (their image kept in __example.desktop), then the same number of frames
// in the emulated session (one page load for both pixel tests).
const TEST_FRAMES = EXAMPLES.find( ( e ) => e.name === 'webgpu' )?.testFrames ?? 3;
let phase: 'desktop' | 'entering' | 'xr' = 'desktop';
let time = 0, frames = 0, last = performance.now();
await readyToDraw();
await renderer.setAnimationLoop( () => {

	const presenting = renderer.xr.isPresenting;
	if ( isTest && ( phase === 'entering' || ( phase === 'xr' && ! presenting ) ) ) return;
	const now = performance.now();
	time += isTest ? 1 / 60 : Math.min( ( now - last ) / 1000, 0.1 );
	last = now;
	example.update( time );
	if ( presenting && device ) {

		// What is pending now is the layers polyfill's composite of the last frame, not three's.
		drainGLErrors( null );
		renderer.resetState(); // the polyfill draws behind three's cached GL state

	}

	renderer.render( scene, camera );
	finishLoading();
	if ( lake ) passesLabel.textContent = 'reflection passes this frame: ' +
		`${lake.info.passes}${lake.info.multiview ? ' (multiview: both eyes in one)' : ''}`;
	if ( ! isTest ) return;

	drainGLErrors( `in ${phase} frame ${frames + 1}` );
	if ( ++ frames < TEST_FRAMES ) return;
	// Read in the same task as the draw: the drawing buffer (or the XR layer) is still the frame's.
	if ( phase === 'desktop' && device ) {

		window.__example!.desktop = { image: renderer.domElement.toDataURL( 'image/png' ), info: { ...lake!.info } };
		phase = 'entering';
		frames = 0;
		enterEmulatedSession().then( () => {

			phase = 'xr';

		} ).catch( ( error: Error ) => console.error( `could not enter the emulated session: ${error.message}` ) );
		return;

	}

	renderer.setAnimationLoop( null );
	window.__exampleImage = phase === 'xr' && gl ? eyesImage( readXREyes( renderer as never, gl, renderer.xr.useMultiview() ) )
		: renderer.domElement.toDataURL( 'image/png' );
	window.__exampleReady = true;

} );
