// The house: a probe per room in one LocalCubemapGroup, blended per pixel on the reflective floors
// and on a mirror ball that wanders from room to room; each room's walls take soft shadows of the
// sun through its windows from that room's own probe; the glass table refracts its room through
// that room's probe. Walk with WASD / arrows and drag to look; in VR (?emulate for an emulated
// headset) with the thumbstick.
import {
	Color, DirectionalLight, HemisphereLight, Mesh, MeshStandardMaterial, NeutralToneMapping, PCFShadowMap,
	PerspectiveCamera, Scene, SphereGeometry, Vector3,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { LocalCubemap, LocalCubemapGroup, LocalCubemapHelper, applyLocalCubemap } from 'three-local-cubemap';
import type { LocalCubemapRefractionOptions } from 'three-local-cubemap';
import { addInfo, createRenderer, isTest, params, readDrawingBuffer, startLoop } from '../shared/harness.js';
import { setupXR } from '../shared/xr.js';
import { EXAMPLES } from '../shared/catalogue.js';
import { buildHouse } from './house.js';
import { addModeSwitch, captureLive, loadingScreen, readyToDraw } from '../shared/loading.js';
import { captureProbes, loadBakedGroup, startupSteps } from '../shared/probes.js';

const example = EXAMPLES.find( ( e ) => e.name === 'house' );
loadingScreen( example?.title ?? 'The house' );

/** Moving things: not in the cubemaps. 1 and 2 are three's eye layers in WebXR. */
const DYNAMIC_LAYER = 3;

/** Test viewpoints (?view=): the living room, the corridor, and the fade zone at the bedroom door. */
export const VIEWS = [
	{ position: new Vector3( 4.8, 1.6, 6.6 ), target: new Vector3( 0.5, 0.6, 2.5 ), ball: new Vector3( 3.0, 0.5, 3.1 ) },
	{ position: new Vector3( - 5.3, 1.6, 0.2 ), target: new Vector3( 2, 0.8, - 0.2 ), ball: new Vector3( - 2.5, 0.5, 0 ) },
	// In the bedroom door's fade zone: the ball's centre has half of each probe (the test checks).
	{ position: new Vector3( 2.2, 1.5, 0.6 ), target: new Vector3( 0, 0.5, - 1.4 ), ball: new Vector3( 0.1, 0.5, - 0.7 ) },
];

const renderer = createRenderer();
renderer.toneMapping = NeutralToneMapping;
renderer.toneMappingExposure = 1.0;
// The floors' and the furniture's sun patches; the walls take theirs from their room's probe.
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = PCFShadowMap;
// Nothing that casts moves (the mirror ball and the glass are on the moving-object layer, which
// the sun's shadow camera does not see): the shadow map is rendered once, in the first capture.
renderer.shadowMap.autoUpdate = false;
renderer.shadowMap.needsUpdate = true;
const scene = new Scene();
scene.background = new Color( '#8ec5f0' );

const house = buildHouse();
scene.add( house.group );

scene.add( new HemisphereLight( 0xdcecff, 0xd8c8b0, 1.6 ) );
// The sun: low in the south-east, so it shines in through the east and south windows.
const sun = new DirectionalLight( 0xffe9c8, 4.2 );
sun.position.set( 13.5, 10.5, - 9 );
sun.castShadow = true;
sun.shadow.mapSize.setScalar( 2048 );
sun.shadow.camera.left = sun.shadow.camera.bottom = - 13;
sun.shadow.camera.right = sun.shadow.camera.top = 13;
sun.shadow.camera.near = 1;
sun.shadow.camera.far = 45;
sun.shadow.bias = - 0.0005;
sun.shadow.normalBias = 0.02;
scene.add( sun );

/** Cube face size of a live capture: the baked files' (public/probes/house/), ?resolution= for the README's screenshot. */
const resolution = Number( params.get( 'resolution' ) ?? 128 );
/** A second bounce shows the floors in each other's reflections. */
const BOUNCES = 2;

// A probe per room: the room is its box, its influence the room grown by the blend distance.
const group = captureLive
	? new LocalCubemapGroup( house.rooms.map( ( room ) => new LocalCubemap( {
		position: room.probe, box: room.box, influence: room.influence, blendDistance: room.blendDistance,
		priority: room.spec.priority, resolution,
	} ) ), { maxProbesPerMaterial: 4 } )
	: await loadBakedGroup( 'house', renderer );
const probes = group.probes;

// Each room's walls: soft shadows of the sun through that room's windows, from that room's probe.
house.rooms.forEach( ( room, i ) => applyLocalCubemap( room.walls, probes[ i ],
	{ reflections: false, shadows: [ { light: sun, softness: 0.6 } ] } ) );
// The floors reflect the house, blended per pixel across the doorways.
for ( const room of house.rooms ) applyLocalCubemap( room.floor.material, group );

// The glass table and the glass ball on it refract the house through the group (not in the
// captures: the moving-object layer); deep in the living room that is its probe alone, bit for bit.
const glassSource: LocalCubemap | LocalCubemapGroup = group;
const refraction = ( thickness: number ): LocalCubemapRefractionOptions => ( { ior: 1.5, thickness, absorption: new Color( '#eef9ff' ) } );
applyLocalCubemap( house.table.top.material, glassSource, { refraction: refraction( 0.1 ) } );
applyLocalCubemap( house.table.ball.material, glassSource, { refraction: { ...refraction( 0.44 ), dispersion: 0.3 } } );
house.table.top.layers.set( DYNAMIC_LAYER );
house.table.ball.layers.set( DYNAMIC_LAYER );


// A mirror ball that wanders from room to room (not in the cubemaps).
const ball = new Mesh( new SphereGeometry( 0.35, 48, 24 ),
	applyLocalCubemap( new MeshStandardMaterial( { metalness: 1, roughness: 0.05 } ), group ) );
ball.layers.set( DYNAMIC_LAYER );
ball.receiveShadow = true;
scene.add( ball );
const path = [ new Vector3( - 3.6, 0.5, 3.6 ), new Vector3( - 3.6, 0.5, 0 ), new Vector3( 0, 0.5, 0 ), new Vector3( 0, 0.5, - 3.2 ),
	new Vector3( 0, 0.5, 0 ), new Vector3( 2.5, 0.5, 0 ), new Vector3( 2.4, 0.5, 3.3 ), new Vector3( - 0.2, 0.5, 3.2 ) ];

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

const info = addInfo( `<b>${example?.title ?? 'The house'}</b><br>${probes.length} probes in one group, blended per pixel (up to ` +
	`${group.maxProbesPerMaterial} per material).<br>Walk: WASD / arrows, drag to ` +
		`look.${renderer.xr.enabled ? ' VR: the button below, thumbstick to move.' : ''}` );

// Captured live (?capture) once the scene is bound: the group's probes, both bounces.
let captureMs = 0;
if ( captureLive ) {

	const start = performance.now();
	await captureProbes( [ {
		name: `${probes.length} probes, ${BOUNCES} bounces`, capture: ( options ) => group.captureAsync( renderer, scene, { ...options, bounces: BOUNCES } ),
	} ] );
	captureMs = performance.now() - start;
	info.innerHTML += `<br>Captured in ${captureMs.toFixed( 0 )} ms.`;

}

window.__example = { renderer, scene, camera, group, probes, helper, ball, captureMs: () => captureMs,
	startup: startupSteps };
addModeSwitch();
await readyToDraw( { renderer, scene, camera } );

const entering = params.has( 'emulate' ) && params.has( 'enter' );
let time = 0;
if ( isTest ) ball.position.copy( view.ball );

startLoop( {
	renderer,
	testFrames: 2,
	readyWhen: entering ? () => renderer.xr.isPresenting : undefined,
	capture: entering ? () => readDrawingBuffer( renderer ) : undefined,
	frame: ( _t, delta ) => {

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
