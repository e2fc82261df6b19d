// Soft shadows from the local cubemap: a room lit through a window by a moving light. The static
// room's shadows come from the cubemap's alpha (soft, cheap, no re-capture as the light moves);
// a moving object casts an ordinary shadow map into the same light.
import {
	AmbientLight, Box3, BoxGeometry, Color, DoubleSide, HemisphereLight, Mesh, MeshLambertMaterial, MeshStandardMaterial,
	PCFShadowMap, PerspectiveCamera, PlaneGeometry, PointLight, Scene, SphereGeometry, TorusKnotGeometry, Vector3,
	type Material,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { LocalCubemap, applyLocalCubemap, type LocalCubemapShadowOptions, type LocalCubemapMaterial } from 'three-local-cubemap';
import { addInfo, createRenderer, isTest, startLoop } from '../shared/harness.js';
import { tileTexture } from '../shared/room.js';
import { EXAMPLES } from '../shared/catalogue.js';
import { addModeSwitch, captureLive, loadingScreen, readyToDraw } from '../shared/loading.js';
import { captureProbes, loadBakedProbes, startupSteps } from '../shared/probes.js';

const TITLE = EXAMPLES.find( ( e ) => e.name === 'soft-shadows' )?.title ?? 'Soft shadows';
loadingScreen( TITLE );

/** Static geometry lives on layer 0 (in the cubemap), moving objects on this one (in the shadow map). */
const DYNAMIC_LAYER = 3; // 1 and 2 are three's left and right eye layers in WebXR

const renderer = createRenderer();
renderer.shadowMap.enabled = true;
// PCFShadowMap, not PCFSoftShadowMap: r187 removed the soft one (and warns, falling back to this).
renderer.shadowMap.type = PCFShadowMap;
const scene = new Scene();
scene.background = new Color( '#9cc9ef' ); // sky behind the window: alpha 0 in the capture all the same

const camera = new PerspectiveCamera( 62, innerWidth / innerHeight, 0.05, 100 );
camera.position.set( - 3.4, 2.6, 2.6 );
camera.layers.enable( DYNAMIC_LAYER );
const controls = new OrbitControls( camera, renderer.domElement );
controls.target.set( 0.6, 0.7, - 0.3 );
controls.update();

// The room: 8 × 4 × 6, a window with a cross of mullions in the +x wall, one pane of 50 % glass.
const box = new Box3( new Vector3( - 4, 0, - 3 ), new Vector3( 4, 4, 3 ) );
const windowRect = { y: [ 1.0, 3.2 ], z: [ - 1.6, 1.2 ] };
const mullion = 0.12;
const statics: Mesh[] = [];
const shadowReceivers: LocalCubemapMaterial[] = [];

function wallMaterial( colour: string, seed: number, repeat: [ number, number ] ): MeshLambertMaterial {

	const map = tileTexture( new Color( colour ), 4, 64, seed );
	map.repeat.set( ...repeat );
	const material = new MeshLambertMaterial( { map, side: DoubleSide } );
	shadowReceivers.push( material );
	return material;

}

/**
 * A plane for the piece [a0, a1] × [b0, b1] of the room's wall on `axis`, its UVs those of the whole
 * wall there: the pieces around the window continue one tiling instead of each squeezing all of it.
 */
function wallPiece( axis: 'x' | 'y' | 'z', a0: number, a1: number, b0: number, b1: number ): PlaneGeometry {

	const [ a, b ] = ( { x: [ 'z', 'y' ], y: [ 'x', 'z' ], z: [ 'x', 'y' ] } as const )[ axis ];
	const geometry = new PlaneGeometry( a1 - a0, b1 - b0 );
	const uv = geometry.attributes.uv;
	for ( let i = 0; i < uv.count; i ++ ) {

		const wa = a0 + uv.getX( i ) * ( a1 - a0 ), wb = b0 + uv.getY( i ) * ( b1 - b0 );
		uv.setXY( i, ( wa - box.min[ a ] ) / ( box.max[ a ] - box.min[ a ] ), ( wb - box.min[ b ] ) / ( box.max[ b ] - box.min[ b ] ) );

	}

	return geometry;

}

function rect( material: Material, axis: 'x' | 'y' | 'z', at: number, a0: number, a1: number, b0: number, b1: number ): void {

	if ( a1 - a0 <= 1e-6 || b1 - b0 <= 1e-6 ) return;
	const mesh = new Mesh( wallPiece( axis, a0, a1, b0, b1 ), material );
	const ca = ( a0 + a1 ) / 2, cb = ( b0 + b1 ) / 2;
	if ( axis === 'x' ) {

		mesh.rotation.y = - Math.PI / 2; mesh.position.set( at, cb, ca );

	} // a = z, b = y

	if ( axis === 'y' ) {

		mesh.rotation.x = Math.PI / 2; mesh.position.set( ca, at, cb );

	} // a = x, b = z

	if ( axis === 'z' ) {

		mesh.position.set( ca, cb, at );

	} // a = x, b = y

	mesh.receiveShadow = true;
	scene.add( mesh );
	statics.push( mesh );

}

const { min, max } = box;
const walls = {
	window: wallMaterial( '#eeeeee', 3, [ 2, 1 ] ),
	back: wallMaterial( '#d9a066', 1, [ 2, 1 ] ),
	side: wallMaterial( '#6fa8dc', 2, [ 2, 1 ] ),
	ceiling: wallMaterial( '#cccccc', 5, [ 2, 2 ] ),
};
rect( walls.back, 'x', min.x, min.z, max.z, min.y, max.y );
rect( walls.side, 'z', min.z, min.x, max.x, min.y, max.y );
rect( walls.side, 'z', max.z, min.x, max.x, min.y, max.y );
rect( walls.ceiling, 'y', max.y, min.x, max.x, min.z, max.z );
// +x wall around the window, then the mullions.
const [ wy0, wy1 ] = windowRect.y, [ wz0, wz1 ] = windowRect.z;
rect( walls.window, 'x', max.x, min.z, wz0, min.y, max.y );
rect( walls.window, 'x', max.x, wz1, max.z, min.y, max.y );
rect( walls.window, 'x', max.x, wz0, wz1, min.y, wy0 );
rect( walls.window, 'x', max.x, wz0, wz1, wy1, max.y );
const midZ = ( wz0 + wz1 ) / 2, midY = ( wy0 + wy1 ) / 2;
rect( walls.window, 'x', max.x, midZ - mullion / 2, midZ + mullion / 2, wy0, wy1 );
rect( walls.window, 'x', max.x, wz0, wz1, midY - mullion / 2, midY + mullion / 2 );
// Frosted glass in the lower left pane: its opacity is its alpha, so half the light gets through.
const glass = new MeshLambertMaterial( { color: '#bfe6ff', transparent: true, opacity: 0.5, side: DoubleSide, depthWrite: false } );
rect( glass, 'x', max.x - 0.001, wz0, midZ - mullion / 2, wy0, midY - mullion / 2 );

const floorMap = tileTexture( new Color( '#bcb0a0' ), 8, 128, 11 );
floorMap.repeat.set( 3, 2 );
const floorMaterial = new MeshStandardMaterial( { map: floorMap, roughness: 0.85, metalness: 0 } );
shadowReceivers.push( floorMaterial );
rect( floorMaterial, 'y', min.y, min.x, max.x, min.z, max.z );
statics[ statics.length - 1 ].rotation.x = - Math.PI / 2; // the floor faces up

scene.add( new AmbientLight( 0xffffff, 0.12 ) );
scene.add( new HemisphereLight( 0xbcd7ff, 0x554433, 0.25 ) );

// The sun-like lamp outside, swinging along an arc past the window.
const sun = new PointLight( 0xfff1d6, 420, 0, 2 );
sun.castShadow = true;
sun.shadow.mapSize.set( 512, 512 );
sun.shadow.bias = - 0.002;
sun.shadow.camera.near = 0.5;
sun.shadow.camera.far = 30;
// Only moving objects go into the shadow map: the room is already shadowed by the cubemap.
sun.shadow.camera.layers.set( DYNAMIC_LAYER );
scene.add( sun );

function placeSun( t: number ): void {

	const a = 0.55 * Math.sin( t * 0.35 );
	sun.position.set( max.x + 3.2, 4.7 + 0.5 * Math.cos( t * 0.35 ), 4.5 * a );

}

// Moving objects: on the dynamic layer, so neither captured in the cubemap nor left out of the shadow map.
const knot = new Mesh( new TorusKnotGeometry( 0.32, 0.11, 128, 16 ), new MeshStandardMaterial( { color: '#e06666', roughness: 0.4 } ) );
const ball = new Mesh( new SphereGeometry( 0.3, 32, 16 ), new MeshStandardMaterial( { color: '#93c47d', roughness: 0.5 } ) );
for ( const m of [ knot, ball ] ) {

	m.layers.set( DYNAMIC_LAYER );
	m.castShadow = true;
	scene.add( m );

}

function placeObjects( t: number ): void {

	knot.position.set( 1.4 + 0.8 * Math.cos( t * 0.7 ), 1.1, - 0.2 + 0.9 * Math.sin( t * 0.7 ) );
	knot.rotation.set( t * 0.6, t * 0.9, 0 );
	ball.position.set( 0.2 + 0.6 * Math.sin( t * 0.5 ), 0.3 + Math.abs( Math.sin( t * 1.6 ) ) * 0.8, 0.9 );

}

// The probe, baked once from the room's centre: layer 0 only, so the moving objects stay out.
let probe: LocalCubemap;
if ( captureLive ) {

	probe = new LocalCubemap( { position: new Vector3( 0, 1.7, 0 ), box, resolution: 256 } );
	await captureProbes( [ { name: 'the room', capture: ( options ) => probe.captureAsync( renderer, scene, options ) } ] );

} else {

	[ probe ] = await loadBakedProbes( 'soft-shadows', [ 'probe' ], renderer );

}

const settings = {
	cubemapShadows: true,
	shadowMap: true,
	softness: 0.3,
	animateLight: ! isTest,
	animateObjects: ! isTest,
	showProbe: false,
};

// One entry shared by every receiver: its softness is read each frame.
const sunShadow: LocalCubemapShadowOptions = { light: sun, softness: settings.softness };

function applyShadows(): void {

	for ( const material of shadowReceivers ) {

		applyLocalCubemap( material, probe, { reflections: false, shadows: settings.cubemapShadows ? [ sunShadow ] : [] } );

	}

}

applyShadows();

const probeMarker = new Mesh( new BoxGeometry( 0.08, 0.08, 0.08 ), new MeshStandardMaterial( { color: 0xffff00, emissive: 0xffff00 } ) );
probeMarker.position.copy( probe.position );
probeMarker.layers.set( DYNAMIC_LAYER );
probeMarker.visible = settings.showProbe;
scene.add( probeMarker );

addInfo( `<b>${TITLE}</b><br>
	The window's shadow comes from the cubemap's alpha, baked once: sharp at the sill, softer the further the light travels.
	The moving objects cast ordinary shadow maps into the same light; the room is kept out of the shadow map by layers.` );

const gui = new GUI( { title: 'Soft shadows' } );
gui.add( settings, 'cubemapShadows' ).name( 'cubemap shadows (static)' ).onChange( applyShadows );
gui.add( settings, 'shadowMap' ).name( 'shadow map (dynamic)' ).onChange( ( on: boolean ) => {

	sun.castShadow = on;

} );
gui.add( settings, 'softness', 0, 3, 0.05 ).onChange( ( v: number ) => {

	sunShadow.softness = v; // no recompile

} );
gui.add( settings, 'animateLight' ).name( 'move the light' );
gui.add( settings, 'animateObjects' ).name( 'move the objects' );
gui.add( settings, 'showProbe' ).name( 'show probe' ).onChange( ( v: boolean ) => {

	probeMarker.visible = v;

} );

window.__example = { renderer, scene, camera, probe, settings, sun, sunShadow, applyShadows, windowRect, box, knot, startup: startupSteps };
addModeSwitch();
await readyToDraw( { renderer, scene, camera } );

// Each animation runs on its own clock, so pausing one freezes it where it is. In ?test mode both
// follow the harness's time (fixed steps), so every run renders the same frames.
const LIGHT_START = 2.2, OBJECT_START = 1.0;
let lightTime = LIGHT_START, objectTime = OBJECT_START;

startLoop( {
	renderer,
	testFrames: 3,
	frame: ( time, delta ) => {

		if ( isTest ) {

			lightTime = LIGHT_START + time;
			objectTime = OBJECT_START + time;

		} else {

			controls.update();
			if ( settings.animateLight ) lightTime += delta;
			if ( settings.animateObjects ) objectTime += delta;

		}

		placeSun( lightTime );
		placeObjects( objectTime );
		renderer.render( scene, camera );

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );
