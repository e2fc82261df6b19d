// Distance-based roughness: a rough metal floor in the checker room, reflecting the wall it meets.
// The CPU trace sorts the floor's pixels by |hit − x| / |hit − C|: near the contact line (small)
// the reflection must be as sharp as a mirror's, where the ratio reaches 1 exactly the plain roughness.
import {
	Box3, Matrix4, Mesh, MeshStandardMaterial, PerspectiveCamera, Scene,
	ShaderChunk, Vector3, type Material,
} from 'three';
import { LocalCubemap, applyLocalCubemap, registerLocalCubemapChunks } from 'three-local-cubemap';
import type { CheckerRoomDescription } from '../../oracle/checkerRoom.js';
import { exitBox, reflect } from '../../oracle/raytrace.js';
import { buildWalls, createOracleRenderer, roomLevelPlane } from './checkerRoomWalls.js';

export interface DistanceRoughnessVariant {
	roughness: number;
	distanceRoughness: number;
	/** Test-injected: the physical chunk as it was before distance roughness (today's image). */
	legacy?: boolean;
	/** Keep the image under this name for diffRenders. */
	label: string;
}

export interface DistanceRoughnessResult {
	nearPixels: number;
	farPixels: number;
	/** Mean |Δ| of horizontal neighbours (sum of channels) in the band: how sharp the reflection is there. */
	nearContrast: number;
	farContrast: number;
}

declare global {
	interface Window {
		runDistanceRoughness: ( variant: DistanceRoughnessVariant ) => Promise<DistanceRoughnessResult>;
		/** Pixels that differ between two kept images: everywhere, and in the far band. */
		diffRenders: ( a: string, b: string ) => { all: number; far: number };
	}
}

const WIDTH = 320;
const HEIGHT = 240;
const ROOM: CheckerRoomDescription = { min: new Vector3( - 2.1, - 1.3, - 1.9 ), max: new Vector3( 2.3, 1.4, 2.0 ), matrix: new Matrix4() };
const FLOOR_Y = ROOM.min.y + 0.002;
const PROBE = new Vector3( 0.6, 0.3, 0.5 );
const FLOOR_LAYER = 1;

const renderer = createOracleRenderer( WIDTH, HEIGHT );

const scene = new Scene();
scene.add( ...buildWalls( ROOM ) );
const floor = new Mesh( roomLevelPlane( ROOM, FLOOR_Y ) );
floor.layers.set( FLOOR_LAYER );
scene.add( floor );
const probe = new LocalCubemap( { position: PROBE.clone(), box: new Box3( ROOM.min.clone(), ROOM.max.clone() ), resolution: 256 } );
probe.capture( renderer, scene );

const camera = new PerspectiveCamera( 50, WIDTH / HEIGHT, 0.05, 50 );
camera.layers.enable( FLOOR_LAYER );
camera.position.set( 0.3, - 0.55, 1.2 );
camera.lookAt( 0.0, - 1.25, - 1.9 );
camera.updateMatrixWorld();

// Each pixel's band, from the CPU trace: 1 near the contact, 2 where the ratio reaches 1, 0 otherwise.
const band = new Uint8Array( WIDTH * HEIGHT );
for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

	const direction = new Vector3( ( x + 0.5 ) / WIDTH * 2 - 1, ( y + 0.5 ) / HEIGHT * 2 - 1, 0.5 ).unproject( camera ).sub( camera.position ).normalize();
	if ( direction.y >= 0 ) continue;
	const hit = camera.position.clone().addScaledVector( direction, ( FLOOR_Y - camera.position.y ) / direction.y );
	if ( hit.x < ROOM.min.x || hit.x > ROOM.max.x || hit.z < ROOM.min.z || hit.z > ROOM.max.z ) continue;
	const reflected = reflect( direction, new Vector3( 0, 1, 0 ) );
	const wall = hit.clone().addScaledVector( reflected, exitBox( { origin: hit, direction: reflected }, ROOM.min, ROOM.max ) );
	const ratio = wall.distanceTo( hit ) / wall.distanceTo( PROBE );
	band[ y * WIDTH + x ] = ratio < 0.08 ? 1 : ratio >= 1.02 ? 2 : 0;

}

const kept = new Map<string, Uint8Array>();

function injectLegacy( material: Material ): void {

	registerLocalCubemapChunks();
	const table = ShaderChunk as unknown as Record<string, string>;
	const name = 'localcubemap_envmap_physical_pars_fragment';
	const current = table[ name ];
	const legacy = current
		.replace( '#include <localcubemap_distance_roughness_pars_fragment>\n', '' )
		.replace( '#include <localcubemap_distance_roughness_fragment>\n', '' )
		.replace( 'roughnessToMip( localCubemapRoughness )', 'roughnessToMip( roughness )' );
	if ( legacy === current ) throw new Error( 'distance roughness hooks not found in the chunk' );
	material.onBeforeCompile = () => {

		table[ name ] = legacy;
		queueMicrotask( () => {

			table[ name ] = current;

		} );

	};
	material.customProgramCacheKey = () => 'legacy-physical-chunk';

}

window.runDistanceRoughness = async ( variant: DistanceRoughnessVariant ): Promise<DistanceRoughnessResult> => {

	const material = new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness: variant.roughness } );
	if ( variant.legacy ) injectLegacy( material );
	applyLocalCubemap( material, probe );
	probe.distanceRoughness = variant.distanceRoughness;
	floor.material = material;
	renderer.render( scene, camera );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	kept.set( variant.label, pixels );
	material.dispose();

	const result: DistanceRoughnessResult = { nearPixels: 0, farPixels: 0, nearContrast: 0, farContrast: 0 };
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 1; x < WIDTH; x ++ ) {

		const i = y * WIDTH + x;
		if ( band[ i ] === 0 || band[ i - 1 ] !== band[ i ] ) continue;
		const k = i * 4;
		const contrast = Math.abs( pixels[ k ] - pixels[ k - 4 ] ) + Math.abs( pixels[ k + 1 ] - pixels[ k - 3 ] ) + Math.abs( pixels[ k + 2 ] - pixels[ k - 2 ] );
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

};

window.diffRenders = ( a: string, b: string ) => {

	const pa = kept.get( a ) as Uint8Array, pb = kept.get( b ) as Uint8Array;
	let all = 0, far = 0;
	for ( let i = 0; i < WIDTH * HEIGHT; i ++ ) {

		const k = i * 4;
		if ( pa[ k ] !== pb[ k ] || pa[ k + 1 ] !== pb[ k + 1 ] || pa[ k + 2 ] !== pb[ k + 2 ] ) {

			all ++;
			if ( band[ i ] === 2 ) far ++;

		}

	}

	return { all, far };

};

document.title = 'ready';
