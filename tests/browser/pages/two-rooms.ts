// The two-room oracle: two checker rooms joined by a doorway, a probe baked in each, a mirror
// sphere deep inside one room. Every sphere pixel's expected wall cell comes from a CPU ray trace
// of both rooms (tests/oracle/twoRooms.ts); the test counts matches.
import {
	LinearSRGBColorSpace, Mesh, MeshBasicMaterial, NoToneMapping, PerspectiveCamera, Scene, SphereGeometry, Vector3,
	WebGLRenderer, Box3,
} from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';
import { classifyColour } from '../../oracle/checkerRoom.js';
import { intersectSphere, reflect } from '../../oracle/raytrace.js';
import { TWO_ROOMS, traceTwoRooms as traceOracle } from '../../oracle/twoRooms.js';
import { buildTwoRoomWalls } from './twoRoomWalls.js';

export interface TwoRoomVariant {
	/** The room the mirror sphere (and the camera) is in. */
	room: number;
	/** own: that room's probe alone; other: the other room's probe alone (the negative control). */
	binding: 'own' | 'other';
}

export interface TwoRoomResult {
	considered: number;
	matched: number;
	fraction: number;
	/** Sphere pixels left out because their reflection leaves the room through (or at the edge of) the doorway. */
	throughDoor: number;
}

declare global {
	interface Window { runTwoRooms: ( variant: TwoRoomVariant ) => Promise<TwoRoomResult> }
}

const WIDTH = 320;
const HEIGHT = 240;
/** Camera offsets from the sphere, inside each room. */
const CAMERA_OFFSET = [ new Vector3( 1.7, 0.35, 1.9 ), new Vector3( - 1.6, 0.4, - 1.7 ) ];
/** Doorway-outline margin (world units) within which the captured texel may be either side. */
const DOOR_MARGIN = 0.15;

const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
renderer.setPixelRatio( 1 );
renderer.setSize( WIDTH, HEIGHT );
renderer.outputColorSpace = LinearSRGBColorSpace;
renderer.toneMapping = NoToneMapping;
document.body.appendChild( renderer.domElement );

/** The rooms and their captured probes, made once per page: captures are slow on a CPU rasterizer. */
let cached: { scene: Scene; probes: LocalCubemap[] } | null = null;

function world(): { scene: Scene; probes: LocalCubemap[] } {

	if ( cached ) return cached;
	const scene = new Scene();
	scene.add( ...buildTwoRoomWalls( TWO_ROOMS ) );
	const probes = TWO_ROOMS.rooms.map( ( room ) => new LocalCubemap( {
		position: room.probe, box: new Box3( room.min.clone(), room.max.clone() ), resolution: 256,
	} ).capture( renderer, scene ) );
	return cached = { scene, probes };

}

window.runTwoRooms = async ( variant: TwoRoomVariant ): Promise<TwoRoomResult> => {

	const { scene, probes } = world();
	const room = TWO_ROOMS.rooms[ variant.room ];
	const material = new MeshBasicMaterial( { color: 0xffffff } );
	applyLocalCubemap( material, probes[ variant.binding === 'own' ? variant.room : 1 - variant.room ] );
	const sphere = new Mesh( new SphereGeometry( TWO_ROOMS.sphereRadius, 128, 64 ), material );
	sphere.position.copy( room.sphere );
	scene.add( sphere );

	const camera = new PerspectiveCamera( 50, WIDTH / HEIGHT, 0.05, 50 );
	camera.position.copy( room.sphere ).add( CAMERA_OFFSET[ variant.room ] );
	camera.lookAt( room.sphere );
	camera.updateMatrixWorld();

	renderer.render( scene, camera );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );

	let considered = 0, matched = 0, throughDoor = 0;
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

		const through = new Vector3( ( x + 0.5 ) / WIDTH * 2 - 1, ( y + 0.5 ) / HEIGHT * 2 - 1, 0.5 ).unproject( camera );
		const origin = camera.position.clone();
		const direction = through.sub( origin ).normalize();
		const t = intersectSphere( { origin, direction }, room.sphere, TWO_ROOMS.sphereRadius );
		if ( t === null ) continue;

		const hit = origin.clone().addScaledVector( direction, t );
		const normal = hit.clone().sub( room.sphere ).divideScalar( TWO_ROOMS.sphereRadius );
		if ( Math.abs( direction.dot( normal ) ) < 0.3 ) continue; // silhouette: leave out

		const seen = traceLocal( hit, reflect( direction, normal ), variant.room );
		if ( seen === null ) {

			throughDoor ++;
			continue;

		}

		if ( seen.cell.edge < 0.12 ) continue; // cell edges: leave out

		const k = ( y * WIDTH + x ) * 4;
		considered ++;
		if ( classifyColour( pixels[ k ] / 255, pixels[ k + 1 ] / 255, pixels[ k + 2 ] / 255 ) === seen.colour ) matched ++;

	}

	scene.remove( sphere );
	sphere.geometry.dispose();
	material.dispose();

	return { considered, matched, fraction: considered ? matched / considered : 0, throughDoor };

};

/** The oracle's answer, or null where a local cubemap cannot be right: through the doorway or at its outline. */
function traceLocal( origin: Vector3, direction: Vector3, room: number ) {

	const seen = traceOracle( TWO_ROOMS, room, origin, direction );
	return seen.throughDoor || Math.abs( seen.doorMargin ) < DOOR_MARGIN ? null : seen;

}

document.title = 'ready';
