// Parallax-corrected reflections: a room, a reflective floor, spheres of several roughnesses.
import {
	AmbientLight, Box3, Box3Helper, BoxGeometry, Color, Mesh, MeshStandardMaterial, PerspectiveCamera,
	PointLight, Scene, SphereGeometry, Vector3,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { LocalCubemap, applyLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';
import { addInfo, createRenderer, isTest, startLoop } from '../shared/harness.js';
import { createRoom } from '../shared/room.js';
import { EXAMPLES } from '../shared/catalogue.js';
import { addModeSwitch, captureLive, loadingScreen, readyToDraw } from '../shared/loading.js';
import { captureProbes, loadBakedProbes, startupSteps } from '../shared/probes.js';

const TITLE = EXAMPLES.find( ( e ) => e.name === 'reflections' )?.title ?? 'Reflections';
loadingScreen( TITLE );

const DYNAMIC_LAYER = 3; // 1 and 2 are three's left and right eye layers in WebXR

const renderer = createRenderer();
const scene = new Scene();
scene.background = new Color( '#202020' );

const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.05, 100 );
camera.position.set( 3.9, 2.4, 3.6 );
camera.layers.enable( DYNAMIC_LAYER );
const controls = new OrbitControls( camera, renderer.domElement );
controls.target.set( - 0.6, 0.8, - 0.6 );
controls.update();

const room = createRoom( new Vector3( 10, 4, 8 ), new Vector3( 0, 2, 0 ) );
scene.add( room.group );
// A polished floor: mostly mirror, a little blur.
Object.assign( room.floor.material as MeshStandardMaterial, { roughness: 0.04, metalness: 0.85 } );

// Static furniture: gives the reflections parallax to get right or wrong.
const furniture = [
	{ size: [ 1.2, 2.4, 1.2 ], at: [ - 3.6, 1.2, - 2.6 ], colour: '#c27ba0' },
	{ size: [ 2.2, 0.9, 0.9 ], at: [ 3.4, 0.45, - 3.0 ], colour: '#f1c232' },
	{ size: [ 0.6, 3.99, 0.6 ], at: [ 1.6, 2.0, - 2.2 ], colour: '#45818e' },
];
for ( const f of furniture ) {

	const mesh = new Mesh( new BoxGeometry( ...( f.size as [ number, number, number ] ) ),
		new MeshStandardMaterial( { color: f.colour, roughness: 0.8 } ) );
	mesh.position.set( ...( f.at as [ number, number, number ] ) );
	scene.add( mesh );

}

scene.add( new AmbientLight( 0xffffff, 1.2 ) );
const lamp = new PointLight( 0xfff0dd, 25, 0, 2 );
lamp.position.set( 0, 3.6, 0 );
scene.add( lamp );

// Spheres: moving or not, they are not in the cubemap (another layer), only reflect it.
const roughnesses = [ 0, 0.2, 0.45, 0.7 ];
const spheres = roughnesses.map( ( roughness, i ) => {

	const sphere = new Mesh( new SphereGeometry( 0.55, 48, 24 ), new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness } ) );
	sphere.position.set( - 2.4 + i * 1.6, 0.8, 0.6 );
	sphere.layers.set( DYNAMIC_LAYER );
	scene.add( sphere );
	return sphere;

} );

const RESOLUTION = 256;
/** A probe of this page's own capture (not a loaded one, which cannot capture again). */
const liveProbe = ( position: Vector3, box: Box3 ) => new LocalCubemap( { position, box, resolution: RESOLUTION } );
let probe: LocalCubemap;
let probeIsLive = captureLive;
if ( captureLive ) {

	probe = liveProbe( new Vector3( 0.5, 1.4, 0.3 ), room.box );
	await captureProbes( [ { name: 'the room', capture: ( options ) => probe.captureAsync( renderer, scene, options ) } ] );

} else {

	[ probe ] = await loadBakedProbes( 'reflections', [ 'probe' ], renderer );

}

const reflective = [ room.floor.material as MeshStandardMaterial, ...spheres.map( ( s ) => s.material as MeshStandardMaterial ) ];

const settings = {
	correction: true,
	probeX: probe.position.x, probeY: probe.position.y, probeZ: probe.position.z,
	boxScale: 1,
	showBox: true,
};

function applyCorrection(): void {

	for ( const material of reflective ) {

		if ( settings.correction ) applyLocalCubemap( material, probe );
		else {

			removeLocalCubemap( material );
			material.envMap = probe.environmentTexture; // three.js's plain, uncorrected lookup
			material.needsUpdate = true;

		}

	}

}

applyCorrection();

const boxHelper = new Box3Helper( probe.box, 0xffff00 );
const probeMarker = new Mesh( new SphereGeometry( 0.06, 12, 6 ), new MeshStandardMaterial( { color: 0xffff00, emissive: 0xffff00 } ) );
probeMarker.layers.set( DYNAMIC_LAYER );
probeMarker.position.copy( probe.position );
scene.add( probeMarker );
boxHelper.layers.set( DYNAMIC_LAYER );
scene.add( boxHelper );

const info = addInfo( `<b>${TITLE}</b><br>
	The floor and the spheres sample a cubemap baked at the yellow dot,
	corrected against the yellow box. Turn the correction off to see three.js's plain envMap: reflections slide and float.` );

function moveProbe(): void {

	if ( ! probeIsLive ) {

		// The baked probe cannot capture: a live one takes its place (the box helper follows its box).
		const baked = probe;
		probe = liveProbe( baked.position.clone(), baked.box.clone() );
		baked.dispose();
		boxHelper.box = probe.box;
		probeIsLive = true;
		applyCorrection();
		window.__example!.probe = probe;

	}

	probe.position.set( settings.probeX, settings.probeY, settings.probeZ );
	try {

		probe.update();
		probe.capture( renderer, scene ); // a probe moved in the room must be baked again from there
		info.style.color = '';

	} catch ( error ) {

		info.style.color = '#f88';
		console.warn( ( error as Error ).message );

	}

	probeMarker.position.copy( probe.position );

}

function resizeBox(): void {

	const size = room.box.getSize( new Vector3() ).multiplyScalar( settings.boxScale );
	const resized = new Box3().setFromCenterAndSize( room.box.getCenter( new Vector3() ), size );
	const previous = probe.box.clone();
	probe.box.copy( resized );
	try {

		probe.update(); // uniforms only: the cubemap stays, the correction follows the box

	} catch ( error ) {

		probe.box.copy( previous );
		probe.update();
		console.warn( ( error as Error ).message );

	}

}

const gui = new GUI( { title: 'Local cubemap' } );
gui.add( settings, 'correction' ).name( 'parallax correction' ).onChange( applyCorrection );
const probeFolder = gui.addFolder( 'Probe (re-captured)' );
probeFolder.add( settings, 'probeX', room.box.min.x + 0.2, room.box.max.x - 0.2, 0.05 ).name( 'x' ).onFinishChange( moveProbe );
probeFolder.add( settings, 'probeY', room.box.min.y + 0.2, room.box.max.y - 0.2, 0.05 ).name( 'y' ).onFinishChange( moveProbe );
probeFolder.add( settings, 'probeZ', room.box.min.z + 0.2, room.box.max.z - 0.2, 0.05 ).name( 'z' ).onFinishChange( moveProbe );
gui.add( settings, 'boxScale', 0.6, 1.6, 0.01 ).name( 'proxy box scale' ).onChange( resizeBox );
gui.add( settings, 'showBox' ).name( 'show box and probe' ).onChange( ( v: boolean ) => {

	boxHelper.visible = probeMarker.visible = v;

} );

window.__example = { renderer, scene, camera, probe, settings, applyCorrection, startup: startupSteps };
addModeSwitch();
await readyToDraw( { renderer, scene, camera } );

startLoop( {
	renderer,
	testFrames: 3,
	frame: ( time ) => {

		if ( ! isTest ) controls.update();
		spheres.forEach( ( s, i ) => {

			s.position.y = 0.8 + 0.15 * Math.sin( time * 1.3 + i );

		} );
		renderer.render( scene, camera );

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );
