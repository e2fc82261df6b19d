// The house: a probe per room in one LocalCubemapGroup, blended per pixel on the reflective floors
// and on a mirror ball that wanders from room to room; each room's walls take soft shadows of the
// sun through its windows from that room's own probe. Walk with WASD / arrows and drag to look;
// in VR (?emulate for an emulated headset) with the thumbstick.
import {
	AmbientLight, Color, DirectionalLight, HemisphereLight, Mesh, MeshStandardMaterial, PerspectiveCamera, Scene,
	SphereGeometry, Vector3,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { LocalCubemap, LocalCubemapGroup, LocalCubemapHelper, applyLocalCubemap } from 'three-local-cubemap';
import { addInfo, createRenderer, isTest, params, readDrawingBuffer, startLoop } from '../shared/harness.js';
import { setupXR } from '../shared/xr.js';
import { EXAMPLES } from '../shared/catalogue.js';
import { buildHouse } from './house.js';

/** Moving things: not in the cubemaps. 1 and 2 are three's eye layers in WebXR. */
const DYNAMIC_LAYER = 3;

/** Test viewpoints (?view=): the living room, the corridor, and the fade zone at the bedroom door. */
export const VIEWS = [
	{ position: new Vector3( 4.8, 1.6, 6.6 ), target: new Vector3( 0.5, 0.6, 2.5 ), ball: new Vector3( 2.2, 0.5, 3.4 ) },
	{ position: new Vector3( - 5.3, 1.6, 0.2 ), target: new Vector3( 2, 0.8, - 0.2 ), ball: new Vector3( - 2.5, 0.5, 0 ) },
	{ position: new Vector3( 2.2, 1.5, 0.5 ), target: new Vector3( 0, 0.5, - 1.6 ), ball: new Vector3( 0.1, 0.5, - 1.3 ) },
];

const renderer = createRenderer();
const scene = new Scene();
scene.background = new Color( '#a9d3f5' );

const house = buildHouse();
scene.add( house.group );

scene.add( new AmbientLight( 0xffffff, 0.25 ) );
scene.add( new HemisphereLight( 0xcfe6ff, 0x6b5a48, 0.6 ) );
// The sun: low in the south-east, so it shines in through the east and south windows.
const sun = new DirectionalLight( 0xfff0d8, 3.2 );
sun.position.set( 9, 7, - 6 );
scene.add( sun );

// A probe per room: the room is its box, its influence the room grown by the blend distance.
const probes = house.rooms.map( ( room ) => new LocalCubemap( {
	position: room.probe, box: room.box, influence: room.influence, blendDistance: room.blendDistance,
	priority: room.spec.priority, resolution: isTest ? 32 : 256,
} ) );
const group = new LocalCubemapGroup( probes, { maxProbesPerMaterial: 4 } );

// Each room's walls: soft shadows of the sun through that room's windows, from that room's probe.
house.rooms.forEach( ( room, i ) => applyLocalCubemap( room.walls, probes[ i ], { reflections: false, shadows: [ { light: sun, softness: 0.6 } ] } ) );
// The floors reflect the house, blended per pixel across the doorways.
for ( const room of house.rooms ) applyLocalCubemap( room.floor.material, group );

// Captured in the first frame, after the page has loaded (a second bounce shows the floors in
// each other's reflections; tests take one, on a CPU rasterizer).
let captureMs = - 1;
function captureOnce(): void {

	if ( captureMs >= 0 ) return;
	const start = performance.now();
	group.capture( renderer, scene, { bounces: isTest ? 1 : 2 } );
	captureMs = performance.now() - start;
	info.innerHTML += `<br>Captured in ${captureMs.toFixed( 0 )} ms.`;

}

// A mirror ball that wanders from room to room (not in the cubemaps).
const ball = new Mesh( new SphereGeometry( 0.35, 48, 24 ), applyLocalCubemap( new MeshStandardMaterial( { metalness: 1, roughness: 0.05 } ), group ) );
ball.layers.set( DYNAMIC_LAYER );
scene.add( ball );
const path = [ new Vector3( - 3.6, 0.5, 3.6 ), new Vector3( - 3.6, 0.5, 0 ), new Vector3( 0, 0.5, 0 ), new Vector3( 0, 0.5, - 3.2 ), new Vector3( 0, 0.5, 0 ), new Vector3( 2.5, 0.5, 0 ), new Vector3( 2.5, 0.5, 4.2 ), new Vector3( - 0.2, 0.5, 3.2 ) ];

function placeBall( time: number ): void {

	const legs = path.length;
	const t = ( time * 0.25 ) % legs;
	const i = Math.floor( t );
	ball.position.lerpVectors( path[ i ], path[ ( i + 1 ) % legs ], t - i );

}

const helper = new LocalCubemapHelper( group, { mirrorBall: 0.12 } );
helper.visible = false;
helper.traverse( ( o ) => o.layers.set( DYNAMIC_LAYER ) );
scene.add( helper );

const view = VIEWS[ Math.min( VIEWS.length - 1, Math.max( 0, Number( params.get( 'view' ) ?? 0 ) ) ) ];
const camera = new PerspectiveCamera( 65, innerWidth / innerHeight, 0.05, 60 );
camera.position.copy( view.position );
camera.layers.enable( DYNAMIC_LAYER );
const controls = new OrbitControls( camera, renderer.domElement );
controls.target.copy( view.target );
controls.update();

// Walking: the keys move the camera and what it orbits together, on the floor plane.
const keys = new Set<string>();
addEventListener( 'keydown', ( e ) => keys.add( e.key.toLowerCase() ) );
addEventListener( 'keyup', ( e ) => keys.delete( e.key.toLowerCase() ) );
const forward = new Vector3();
const right = new Vector3();

function walk( delta: number ): void {

	const f = ( keys.has( 'w' ) || keys.has( 'arrowup' ) ? 1 : 0 ) - ( keys.has( 's' ) || keys.has( 'arrowdown' ) ? 1 : 0 );
	const r = ( keys.has( 'd' ) || keys.has( 'arrowright' ) ? 1 : 0 ) - ( keys.has( 'a' ) || keys.has( 'arrowleft' ) ? 1 : 0 );
	if ( f === 0 && r === 0 ) return;
	camera.getWorldDirection( forward ).setY( 0 ).normalize();
	right.crossVectors( forward, camera.up ).normalize();
	const step = forward.multiplyScalar( f * 2.2 * delta ).addScaledVector( right, r * 2.2 * delta );
	camera.position.add( step );
	controls.target.add( step );

}

const xr = setupXR( renderer, { scene, camera, start: new Vector3( 4.5, 0, 6.5 ), lookAt: new Vector3( 0, 0, 2 ) } );

const settings = { helper: false, moving: ! isTest };
if ( ! isTest ) {

	const gui = new GUI( { title: 'House' } );
	gui.add( settings, 'helper' ).name( 'show probes (helper)' ).onChange( ( v: boolean ) => ( helper.visible = v ) );
	gui.add( settings, 'moving' ).name( 'mirror ball moves' );

}

const example = EXAMPLES.find( ( e ) => e.name === 'house' );
const info = addInfo( `<b>${example?.title ?? 'The house'}</b><br>${probes.length} probes in one group, blended per pixel (up to ${group.maxProbesPerMaterial} per material).<br>Walk: WASD / arrows, drag to look.${renderer.xr.enabled ? ' VR: the button below, thumbstick to move.' : ''}` );

window.__example = { renderer, scene, camera, group, probes, helper, captureMs: () => captureMs };

const entering = params.has( 'emulate' ) && params.has( 'enter' );
let time = 0;
if ( isTest ) ball.position.copy( view.ball );

startLoop( {
	renderer,
	testFrames: 2,
	readyWhen: entering ? () => renderer.xr.isPresenting : undefined,
	capture: entering ? () => readDrawingBuffer( renderer ) : undefined,
	frame: ( _t, delta ) => {

		captureOnce();
		if ( settings.moving ) {

			time += delta;
			placeBall( time );

		}

		walk( delta );
		xr.locomotion( delta );
		if ( ! renderer.xr.isPresenting ) controls.update();
		renderer.render( scene, camera );

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );

if ( entering ) xr.enter().catch( ( error: Error ) => console.error( error ) );
