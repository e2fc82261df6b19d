// Distance-based roughness on WebGLRenderer: the scene and judge of distanceRoughnessScene.ts
// (shared with the WebGPU page), and the test-injected legacy chunk as the "0 = today's image" control.
import { Box3, MeshStandardMaterial, Scene, ShaderChunk, type Material } from 'three';
import { LocalCubemap, applyLocalCubemap, registerLocalCubemapChunks } from 'three-local-cubemap';
import { buildWalls, createOracleRenderer } from './checkerRoomWalls.js';
import {
	DISTANCE_ROUGHNESS_HEIGHT, DISTANCE_ROUGHNESS_PROBE, DISTANCE_ROUGHNESS_ROOM, DISTANCE_ROUGHNESS_WIDTH,
	diffDistanceRoughness, distanceRoughnessCamera, distanceRoughnessFloor, scoreDistanceRoughness, type DistanceRoughnessResult,
} from './distanceRoughnessScene.js';

export type { DistanceRoughnessResult } from './distanceRoughnessScene.js';

export interface DistanceRoughnessVariant {
	roughness: number;
	distanceRoughness: number;
	/** Test-injected: the physical chunk as it was before distance roughness (today's image). */
	legacy?: boolean;
	/** Drawn first with the probe at this distanceRoughness, then switched: the kept image is the draw after the switch. */
	switchedFrom?: number;
	/** Keep the image under this name for diffRenders. */
	label: string;
}

declare global {
	interface Window {
		runDistanceRoughness: ( variant: DistanceRoughnessVariant ) => Promise<DistanceRoughnessResult>;
		/** Pixels that differ between two kept images: everywhere, and in the far band. */
		diffRenders: ( a: string, b: string ) => { all: number; far: number };
	}
}

const renderer = createOracleRenderer( DISTANCE_ROUGHNESS_WIDTH, DISTANCE_ROUGHNESS_HEIGHT );

const scene = new Scene();
scene.add( ...buildWalls( DISTANCE_ROUGHNESS_ROOM ) );
const floor = distanceRoughnessFloor();
scene.add( floor );
const probe = new LocalCubemap( { position: DISTANCE_ROUGHNESS_PROBE.clone(),
	box: new Box3( DISTANCE_ROUGHNESS_ROOM.min.clone(), DISTANCE_ROUGHNESS_ROOM.max.clone() ), resolution: 256 } );
probe.capture( renderer, scene );

const camera = distanceRoughnessCamera();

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
	floor.material = material;
	if ( variant.switchedFrom !== undefined ) {

		probe.distanceRoughness = variant.switchedFrom;
		renderer.render( scene, camera );

	}

	probe.distanceRoughness = variant.distanceRoughness;
	renderer.render( scene, camera );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( DISTANCE_ROUGHNESS_WIDTH * DISTANCE_ROUGHNESS_HEIGHT * 4 );
	gl.readPixels( 0, 0, DISTANCE_ROUGHNESS_WIDTH, DISTANCE_ROUGHNESS_HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	kept.set( variant.label, pixels );
	material.dispose();

	const result = scoreDistanceRoughness( pixels, camera );
	return result;

};

window.diffRenders = ( a: string, b: string ) => diffDistanceRoughness( kept.get( a ) as Uint8Array, kept.get( b ) as Uint8Array, camera );

document.title = 'ready';
