// The distance-roughness oracle's scene and judge, shared by the WebGL page (distance-roughness.ts)
// and the WebGPU one (webgpu-refraction-oracle.ts): a rough metal floor in the checker room,
// reflecting the wall it meets. The CPU trace sorts the floor's pixels by |hit − x| / |hit − C|:
// near the contact line (small) the reflection must be as sharp as a mirror's, where the ratio
// reaches 1 exactly the plain roughness.
import { Matrix4, Mesh, PerspectiveCamera, Vector3 } from 'three';
import type { CheckerRoomDescription } from '../../oracle/checkerRoom.js';
import { exitBox, reflect } from '../../oracle/raytrace.js';
import { roomLevelPlane } from './checkerRoomWalls.js';

export interface DistanceRoughnessResult {
	nearPixels: number;
	farPixels: number;
	/** Mean |Δ| of horizontal neighbours (sum of channels) in the band: how sharp the reflection is there. */
	nearContrast: number;
	farContrast: number;
}

export const DISTANCE_ROUGHNESS_WIDTH = 320;
export const DISTANCE_ROUGHNESS_HEIGHT = 240;
const WIDTH = DISTANCE_ROUGHNESS_WIDTH;
const HEIGHT = DISTANCE_ROUGHNESS_HEIGHT;
export const DISTANCE_ROUGHNESS_ROOM: CheckerRoomDescription = { min: new Vector3( - 2.1, - 1.3, - 1.9 ),
	max: new Vector3( 2.3, 1.4, 2.0 ), matrix: new Matrix4() };
const ROOM = DISTANCE_ROUGHNESS_ROOM;
const FLOOR_Y = ROOM.min.y + 0.002;
export const DISTANCE_ROUGHNESS_PROBE = new Vector3( 0.6, 0.3, 0.5 );
const PROBE = DISTANCE_ROUGHNESS_PROBE;
const FLOOR_LAYER = 1;

/** The floor, on a layer of its own (out of the capture). */
export function distanceRoughnessFloor(): Mesh {

	const floor = new Mesh( roomLevelPlane( ROOM, FLOOR_Y ) );
	floor.layers.set( FLOOR_LAYER );
	return floor;

}

export function distanceRoughnessCamera( aspect = WIDTH / HEIGHT ): PerspectiveCamera {

	const camera = new PerspectiveCamera( 50, aspect, 0.05, 50 );
	camera.layers.enable( FLOOR_LAYER );
	camera.position.set( 0.3, - 0.55, 1.2 );
	camera.lookAt( 0.0, - 1.25, - 1.9 );
	camera.updateMatrixWorld();
	return camera;

}

const bands = new WeakMap<PerspectiveCamera, Uint8Array>();

/** Each pixel's band, from the CPU trace: 1 near the contact, 2 where the ratio reaches 1, 0 otherwise. */
function bandsOf( camera: PerspectiveCamera ): Uint8Array {

	let band = bands.get( camera );
	if ( band ) return band;
	band = new Uint8Array( WIDTH * HEIGHT );
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

		const direction = new Vector3( ( x + 0.5 ) / WIDTH * 2 - 1, ( y + 0.5 ) / HEIGHT * 2 - 1, 0.5 ).unproject( camera ).sub( camera.position )
			.normalize();
		if ( direction.y >= 0 ) continue;
		const hit = camera.position.clone().addScaledVector( direction, ( FLOOR_Y - camera.position.y ) / direction.y );
		if ( hit.x < ROOM.min.x || hit.x > ROOM.max.x || hit.z < ROOM.min.z || hit.z > ROOM.max.z ) continue;
		const reflected = reflect( direction, new Vector3( 0, 1, 0 ) );
		const wall = hit.clone().addScaledVector( reflected, exitBox( { origin: hit, direction: reflected }, ROOM.min, ROOM.max ) );
		const ratio = wall.distanceTo( hit ) / wall.distanceTo( PROBE );
		band[ y * WIDTH + x ] = ratio < 0.08 ? 1 : ratio >= 1.02 ? 2 : 0;

	}

	bands.set( camera, band );
	return band;

}

/** How sharp the floor's reflection is near the contact and far away (RGBA, bottom row first). */
export function scoreDistanceRoughness( pixels: Uint8Array, camera: PerspectiveCamera ): DistanceRoughnessResult {

	const band = bandsOf( camera );
	const result: DistanceRoughnessResult = { nearPixels: 0, farPixels: 0, nearContrast: 0, farContrast: 0 };
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 1; x < WIDTH; x ++ ) {

		const i = y * WIDTH + x;
		if ( band[ i ] === 0 || band[ i - 1 ] !== band[ i ] ) continue;
		const k = i * 4;
		const contrast = Math.abs( pixels[ k ] - pixels[ k - 4 ] ) + Math.abs( pixels[ k + 1 ] - pixels[ k - 3 ] )
			+ Math.abs( pixels[ k + 2 ] - pixels[ k - 2 ] );
		if ( band[ i ] === 1 ) {

			result.nearPixels ++;
			result.nearContrast += contrast;

		} else {

			result.farPixels ++;
			result.farContrast += contrast;

		}

	}

	result.nearContrast /= Math.max( result.nearPixels, 1 );
	result.farContrast /= Math.max( result.farPixels, 1 );
	return result;

}

/** Pixels that differ between two renders: everywhere, and in the far band. */
export function diffDistanceRoughness( pa: Uint8Array, pb: Uint8Array, camera: PerspectiveCamera ): { all: number; far: number } {

	const band = bandsOf( camera );
	let all = 0, far = 0;
	for ( let i = 0; i < WIDTH * HEIGHT; i ++ ) {

		const k = i * 4;
		if ( pa[ k ] !== pb[ k ] || pa[ k + 1 ] !== pb[ k + 1 ] || pa[ k + 2 ] !== pb[ k + 2 ] ) {

			all ++;
			if ( band[ i ] === 2 ) far ++;

		}

	}

	return { all, far };

}
