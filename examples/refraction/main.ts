// Refraction through local cubemaps: a glass sphere, a pool of water over a tiled floor and a
// dispersive crystal, each refracting the room as a cubemap corrected against a box.
import {
	AmbientLight, Box3, BoxGeometry, Color, IcosahedronGeometry, Mesh, MeshLambertMaterial, MeshPhongMaterial,
	MeshPhysicalMaterial, MeshStandardMaterial, PerspectiveCamera, PlaneGeometry, PointLight, Scene, SphereGeometry, Vector3,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { LocalCubemap, applyLocalCubemap, type LocalCubemapRefractionOptions } from 'three-local-cubemap';
import { addInfo, createRenderer, isTest, startLoop } from '../shared/harness.js';
import { createRoom, tileTexture } from '../shared/room.js';
import { EXAMPLES } from '../shared/catalogue.js';
import { addModeSwitch, captureLive, loadingScreen, readyToDraw } from '../shared/loading.js';
import { captureProbes, loadBakedProbes, startupSteps } from '../shared/probes.js';

const TITLE = EXAMPLES.find( ( e ) => e.name === 'refraction' )?.title ?? 'Refraction';
loadingScreen( TITLE );

/** Refracting objects live on this layer: the captures (layer 0) see the room without them, as ARM does. */
const REFRACTING_LAYER = 3; // 1 and 2 are three's left and right eye layers in WebXR

const renderer = createRenderer();
const scene = new Scene();
scene.background = new Color( '#202020' );

const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.05, 100 );
camera.position.set( 3.6, 2.7, 4.2 );
camera.layers.enable( REFRACTING_LAYER );
const controls = new OrbitControls( camera, renderer.domElement );
controls.target.set( - 0.2, 0.6, - 0.4 );
controls.update();

const room = createRoom( new Vector3( 10, 4, 8 ), new Vector3( 0, 2, 0 ) );
scene.add( room.group );
scene.add( new AmbientLight( 0xffffff, 1.2 ) );
const lamp = new PointLight( 0xfff0dd, 25, 0, 2 );
lamp.position.set( 0, 3.6, 0 );
scene.add( lamp );

// The pool: a basin of tiled walls on the floor; its inside is the water's proxy box.
const pool = new Box3( new Vector3( 0.6, 0.02, - 3.4 ), new Vector3( 4.2, 0.62, - 0.6 ) );
const poolTiles = tileTexture( new Color( '#7fc4d8' ), 8, 128, 21 );
poolTiles.repeat.set( 3, 2 );
const poolMaterial = new MeshLambertMaterial( { map: poolTiles } );
const poolFloor = new Mesh( new PlaneGeometry( pool.max.x - pool.min.x, pool.max.z - pool.min.z ).rotateX( - Math.PI / 2 ), poolMaterial );
poolFloor.position.set( ( pool.min.x + pool.max.x ) / 2, pool.min.y + 0.001, ( pool.min.z + pool.max.z ) / 2 );
scene.add( poolFloor );
const rim = 0.12;
const height = pool.max.y - pool.min.y + 0.1;
for ( const [ sx, sz, x, z ] of [
	[ pool.max.x - pool.min.x + 2 * rim, rim, ( pool.min.x + pool.max.x ) / 2, pool.min.z - rim / 2 ],
	[ pool.max.x - pool.min.x + 2 * rim, rim, ( pool.min.x + pool.max.x ) / 2, pool.max.z + rim / 2 ],
	[ rim, pool.max.z - pool.min.z, pool.min.x - rim / 2, ( pool.min.z + pool.max.z ) / 2 ],
	[ rim, pool.max.z - pool.min.z, pool.max.x + rim / 2, ( pool.min.z + pool.max.z ) / 2 ],
] ) {

	const wall = new Mesh( new BoxGeometry( sx, height, sz ), poolMaterial );
	wall.position.set( x, pool.min.y + height / 2, z );
	scene.add( wall );

}

const waterLevel = pool.max.y - 0.12;
const water = new Mesh( new PlaneGeometry( pool.max.x - pool.min.x, pool.max.z - pool.min.z, 32, 32 ).rotateX( - Math.PI / 2 ),
	new MeshStandardMaterial( { color: 0xe8f6ff, roughness: 0.02 } ) );
water.position.set( ( pool.min.x + pool.max.x ) / 2, waterLevel, ( pool.min.z + pool.max.z ) / 2 );
water.layers.set( REFRACTING_LAYER );
scene.add( water );

// A pedestal for the crystal, static: in the captures.
const pedestal = new Mesh( new BoxGeometry( 0.7, 0.8, 0.7 ), new MeshStandardMaterial( { color: '#5b4a3a', roughness: 0.7 } ) );
pedestal.position.set( - 2.6, 0.4, - 1.6 );
scene.add( pedestal );

const SPHERE_RADIUS = 0.7;
const glass = new Mesh( new SphereGeometry( SPHERE_RADIUS, 64, 32 ),
	new MeshPhysicalMaterial( { color: 0xffffff, roughness: 0, metalness: 0, transmission: 1 } ) );
glass.position.set( - 0.6, SPHERE_RADIUS + 0.02, 0.9 );
glass.layers.set( REFRACTING_LAYER );
scene.add( glass );

const CRYSTAL_RADIUS = 0.55;
const crystal = new Mesh( new IcosahedronGeometry( CRYSTAL_RADIUS, 0 ),
	new MeshPhongMaterial( { color: 0xffffff, flatShading: true, specular: 0x444444, shininess: 80 } ) );
crystal.position.set( - 2.6, 0.8 + CRYSTAL_RADIUS + 0.05, - 1.6 );
crystal.layers.set( REFRACTING_LAYER );
scene.add( crystal );

// The room's probe sits at the glass sphere's centre (ARM's set-up); the pool has its own, under water.
let roomProbe: LocalCubemap, poolProbe: LocalCubemap;
if ( captureLive ) {

	roomProbe = new LocalCubemap( { position: glass.position.clone(), box: room.box, resolution: 256 } );
	poolProbe = new LocalCubemap( { position: pool.getCenter( new Vector3() ).setY( 0.25 ), box: pool, resolution: 128 } );
	await captureProbes( [
		{ name: 'the room', capture: ( options ) => roomProbe.captureAsync( renderer, scene, options ) },
		{ name: 'the pool', capture: ( options ) => poolProbe.captureAsync( renderer, scene, options ) },
	] );

} else {

	[ roomProbe, poolProbe ] = await loadBakedProbes( 'refraction', [ 'room', 'pool' ], renderer );

}

const settings = {
	fresnel: true,
	glassIor: 1.5,
	glassThickness: 2 * SPHERE_RADIUS,
	waterIor: 1.33,
	waterAbsorption: '#b8e4ee',
	crystalIor: 1.7,
	dispersion: 6,
};

function refraction( ior: number, extra: Partial<LocalCubemapRefractionOptions> = {} ): LocalCubemapRefractionOptions {

	return { ior, ...extra };

}

/** Rebinding changes uniforms only: every material keeps its program. */
function bind(): void {

	const reflections = settings.fresnel;
	applyLocalCubemap( glass.material, roomProbe,
		{ reflections, refraction: refraction( settings.glassIor, { thickness: settings.glassThickness } ) } );
	applyLocalCubemap( water.material, poolProbe,
		{ reflections, refraction: refraction( settings.waterIor, { absorption: new Color( settings.waterAbsorption ) } ) } );
	applyLocalCubemap( crystal.material, roomProbe,
		{ reflections, refraction: refraction( settings.crystalIor, { thickness: 2 * CRYSTAL_RADIUS, dispersion: settings.dispersion } ) } );

}

bind();

addInfo( `<b>${TITLE}</b><br>
	A glass sphere (MeshPhysicalMaterial, its transmission pass replaced),
	water over a tiled pool (its own probe and box) and a dispersive crystal: each refracts a cubemap corrected against its box,
	mixed with the reflection by Fresnel.` );

const gui = new GUI( { title: 'Local cubemap refraction' } );
gui.add( settings, 'fresnel' ).name( 'reflections (Fresnel mix)' ).onChange( bind );
const glassFolder = gui.addFolder( 'Glass sphere' );
glassFolder.add( settings, 'glassIor', 1.01, 2.4, 0.01 ).name( 'ior' ).onChange( bind );
glassFolder.add( settings, 'glassThickness', 0, 3, 0.01 ).name( 'thickness (0 = one interface)' ).onChange( bind );
const waterFolder = gui.addFolder( 'Water' );
waterFolder.add( settings, 'waterIor', 1.01, 2, 0.01 ).name( 'ior' ).onChange( bind );
waterFolder.addColor( settings, 'waterAbsorption' ).name( 'absorption (per metre)' ).onChange( bind );
const crystalFolder = gui.addFolder( 'Crystal' );
crystalFolder.add( settings, 'crystalIor', 1.01, 2.4, 0.01 ).name( 'ior' ).onChange( bind );
crystalFolder.add( settings, 'dispersion', 0, 20, 0.1 ).name( 'dispersion (20 / Abbe)' ).onChange( bind );

window.__example = { renderer, scene, camera, roomProbe, poolProbe, settings, bind, startup: startupSteps };
addModeSwitch();
await readyToDraw( { renderer, scene, camera } );

startLoop( {
	renderer,
	testFrames: 2,
	frame: ( time ) => {

		if ( ! isTest ) controls.update();
		crystal.rotation.set( 0.3, time * 0.4, 0.2 );
		renderer.render( scene, camera );

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );
