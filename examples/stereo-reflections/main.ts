// A frozen lake in a room: a StereoReflector in combined mode. The room comes from a local
// cubemap (parallax-corrected), the moving objects from a planar pass per eye. VRButton enters VR
// on a headset; ?emulate installs iwer's emulated Quest 3 so a desktop browser shows both eyes.
import {
	AmbientLight, BoxGeometry, CircleGeometry, Color, Euler, Group, Layers, Mesh, MeshStandardMaterial, PerspectiveCamera,
	PointLight, Quaternion, Scene, SphereGeometry, TorusKnotGeometry, Vector3,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { VRButton } from 'three/examples/jsm/webxr/VRButton.js';
import { XRDevice, metaQuest3 } from 'iwer';
import GUI from 'lil-gui';
import { LocalCubemap, StereoReflector } from 'three-local-cubemap';
import { addInfo, createRenderer, isTest, params, readDrawingBuffer, startLoop } from '../shared/harness.js';
import { createRoom } from '../shared/room.js';
import { EXAMPLES } from '../shared/catalogue.js';
import { addModeSwitch, captureLive, loadingScreen, readyToDraw } from '../shared/loading.js';
import { captureProbes, loadBakedProbes, startupSteps } from '../shared/probes.js';

const TITLE = EXAMPLES.find( ( e ) => e.name === 'stereo-reflections' )?.title ?? 'Stereo reflections';
loadingScreen( TITLE );

/** Layers 1 and 2 are three's left/right-eye layers in XR: the moving objects take 3. */
const DYNAMIC_LAYER = 3;
const emulate = params.has( 'emulate' );

// The emulated headset must be installed before anything asks navigator.xr.
let device: XRDevice | null = null;
if ( emulate ) {

	device = new XRDevice( metaQuest3, { stereoEnabled: true } );
	device.installRuntime( { forceInstall: true } );
	device.stereoEnabled = true;
	device.position.set( 0, 1.6, 0 );
	const look = new Quaternion().setFromEuler( new Euler( - 0.42, 0, 0 ) );
	device.quaternion.set( look.x, look.y, look.z, look.w );

}

const renderer = createRenderer();
renderer.xr.enabled = true;
const scene = new Scene();
scene.background = new Color( '#202020' );

// In VR the user stands at the lake's edge: the dolly carries the camera there.
const dolly = new Group();
scene.add( dolly );
const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.05, 100 );
camera.position.set( 0, 2.4, 5.2 );
camera.layers.enable( DYNAMIC_LAYER );
dolly.add( camera );
const controls = new OrbitControls( camera, renderer.domElement );
controls.target.set( 0, 0.4, 0 );
controls.update();

renderer.xr.addEventListener( 'sessionstart', () => dolly.position.set( 0, 0, 4.2 ) );
renderer.xr.addEventListener( 'sessionend', () => dolly.position.set( 0, 0, 0 ) );

const room = createRoom( new Vector3( 10, 4, 8 ), new Vector3( 0, 2, 0 ) );
scene.add( room.group );

// Static: in the cubemap, and so in the lake through the probe.
const pillars = [
	{ size: [ 0.8, 4, 0.8 ], at: [ - 3.6, 2, - 2.8 ], colour: '#c27ba0' },
	{ size: [ 2.4, 1.1, 1.0 ], at: [ 3.2, 0.55, - 3.0 ], colour: '#f1c232' },
	{ size: [ 0.6, 4, 0.6 ], at: [ 3.8, 2, 2.6 ], colour: '#45818e' },
];
for ( const p of pillars ) {

	const mesh = new Mesh( new BoxGeometry( ...( p.size as [ number, number, number ] ) ),
		new MeshStandardMaterial( { color: p.colour, roughness: 0.7 } ) );
	mesh.position.set( ...( p.at as [ number, number, number ] ) );
	scene.add( mesh );

}

const ambient = new AmbientLight( 0xffffff, 1.1 );
const lamp = new PointLight( 0xfff0dd, 30, 0, 2 );
lamp.position.set( 0, 3.6, 0.5 );
// Lights light only what shares a layer with the camera: the planar pass sees just the dynamic layer.
ambient.layers.enable( DYNAMIC_LAYER );
lamp.layers.enable( DYNAMIC_LAYER );
scene.add( ambient, lamp );

// Dynamic: not in the cubemap; the lake's planar pass renders them, per eye.
const dynamic = new Group();
const colours = [ '#ff5544', '#44cc66', '#4488ff' ];
const balls = colours.map( ( colour ) => {

	const ball = new Mesh( new SphereGeometry( 0.28, 32, 16 ),
		new MeshStandardMaterial( { color: colour, roughness: 0.35, metalness: 0.1 } ) );
	ball.layers.set( DYNAMIC_LAYER );
	dynamic.add( ball );
	return ball;

} );
const knot = new Mesh( new TorusKnotGeometry( 0.32, 0.1, 96, 12 ),
	new MeshStandardMaterial( { color: '#eeeeee', roughness: 0.2, metalness: 0.6 } ) );
knot.layers.set( DYNAMIC_LAYER );
knot.position.set( 0, 1.1, 0 );
dynamic.add( knot );
scene.add( dynamic );

// Baked once, from the middle of the room, before the lake is in it.
let probe: LocalCubemap;
if ( captureLive ) {

	probe = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: room.box, resolution: 256 } );
	await captureProbes( [ { name: 'the room', capture: ( options ) => probe.captureAsync( renderer, scene, options ) } ] );

} else {

	[ probe ] = await loadBakedProbes( 'stereo-reflections', [ 'probe' ], renderer );

}

const dynamicLayers = new Layers();
dynamicLayers.set( DYNAMIC_LAYER );
const lake = new StereoReflector( new CircleGeometry( 2.6, 96 ), {
	probe,
	layers: dynamicLayers,
	tint: '#d4ecff',
	resolutionScale: isTest ? 0.5 : 1,
	samples: isTest ? 0 : 4,
	clipBias: 0.002,
} );
lake.rotation.x = - Math.PI / 2;
lake.position.set( 0, room.floor.position.y + 0.015, 0 );
scene.add( lake );

const settings = { combined: true, tint: '#d4ecff', resolutionScale: isTest ? 0.5 : 1 };

const info = addInfo( `<b>${TITLE}</b><br>
	The lake reflects the room from a local cubemap and the moving objects from one planar pass per eye, rendered before the main pass.
	${emulate ? 'Emulated Quest 3: press ENTER VR to see both eyes.' : 'Add <code>?emulate</code> to the address for an emulated headset.'}<br>
	<span id="passes"></span>` );
const passesLabel = info.querySelector( '#passes' ) as HTMLElement;

if ( ! isTest ) {

	document.body.appendChild( VRButton.createButton( renderer ) );
	const gui = new GUI( { title: 'Frozen lake' } );
	gui.add( settings, 'combined' ).name( 'room from the probe' ).onChange( ( on: boolean ) => {

		// Off: a plain mirror, the planar pass renders everything.
		lake.probe = on ? probe : null;
		lake.reflectionLayers = on ? dynamicLayers : null;

	} );
	gui.addColor( settings, 'tint' ).onChange( ( c: string ) => lake.tint.set( c ) );

} else if ( emulate ) {

	// A test has no one to press the button: enter at once.
	( navigator as Navigator & { xr: XRSystem } ).xr.requestSession( 'immersive-vr', { optionalFeatures: [ 'local-floor' ] } )
		.then( ( session ) => renderer.xr.setSession( session ) )
		.catch( ( error: Error ) => console.error( `could not enter the emulated session: ${error.message}` ) );

}

window.__example = { renderer, scene, camera, probe, lake, device, startup: startupSteps };
addModeSwitch();
await readyToDraw( { renderer, scene, camera } );

const ORBIT = new Vector3();
startLoop( {
	renderer,
	testFrames: 3,
	readyWhen: emulate ? () => renderer.xr.isPresenting : undefined,
	capture: emulate ? () => readDrawingBuffer( renderer ) : undefined,
	frame: ( time ) => {

		if ( ! isTest && ! renderer.xr.isPresenting ) controls.update();
		balls.forEach( ( ball, i ) => {

			const a = time * 0.6 + i * 2.094;
			ORBIT.set( Math.cos( a ) * 1.6, 0.45 + 0.25 * Math.sin( time * 1.7 + i ), Math.sin( a ) * 1.6 );
			ball.position.copy( ORBIT );

		} );
		knot.rotation.set( time * 0.7, time * 0.4, 0 );
		renderer.render( scene, camera );
		passesLabel.textContent = `reflection passes this frame: ${lake.info.passes}`;

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );
