// The reflection oracle on WebGLRenderer: the scene and the judge of reflectionOracleScene.ts (a
// checker room, an off-centre mirror sphere, a probe baked off-centre, every sphere pixel against
// a CPU ray trace), the package's materials, and three.js's plain envMap as the negative control.
import {
	HalfFloatType, LinearFilter, Mesh, MeshBasicMaterial,
	MeshLambertMaterial, MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, MixOperation, Scene, ShaderChunk, SphereGeometry,
	Vector3, WebGLCubeRenderTarget, type Material,
} from 'three';
import {
	LocalCubemap, applyLocalCubemap, registerLocalCubemapChunks, removeLocalCubemap, type LocalCubemapMaterial,
} from 'three-local-cubemap';
import { buildWalls, createOracleRenderer } from './checkerRoomWalls.js';
import {
	HEIGHT, SPHERE_RADIUS, WIDTH, oracleCamera, oracleProbeBox, oracleRoom, paintCubeTexture, scoreReflection, type OracleResult,
} from './reflectionOracleScene.js';

export type OracleMaterial = 'basic' | 'lambert' | 'phong' | 'standard' | 'physical';

export interface ReflectionVariant {
	material: OracleMaterial;
	/** capture: probe.capture() into a cube render target; cubeTexture: a CubeTexture made from images. */
	source: 'capture' | 'cubeTexture';
	/** false: three.js's plain envMap, the negative control. */
	correction: boolean;
	/** Rotate the room and give the probe a boxMatrix. */
	oriented: boolean;
	/** Standard material only; default 0. */
	roughness?: number;
	/** false: capture into a cube target without mipmaps (the reference the default must match). Default true. */
	mipmaps?: boolean;
	/** Test-injected body of `localCubemapSampleMirror` (a negative control: the implicit-derivative lookup). */
	mirrorLookup?: string;
}

export type { OracleResult } from './reflectionOracleScene.js';

declare global {
	interface Window { runReflectionOracle: ( variant: ReflectionVariant ) => Promise<OracleResult> }
}

/** A mirror of each kind: Lambert and Phong mix the envMap in fully (MixOperation), PBR is a smooth metal. */
function createMirror( kind: OracleMaterial, roughness = 0 ): LocalCubemapMaterial {

	switch ( kind ) {

		case 'basic': return new MeshBasicMaterial( { color: 0xffffff } );
		case 'lambert': return new MeshLambertMaterial( { color: 0xffffff, combine: MixOperation, reflectivity: 1 } );
		case 'phong': return new MeshPhongMaterial( { color: 0xffffff, combine: MixOperation, reflectivity: 1, specular: 0x000000 } );
		case 'standard': return new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness } );
		case 'physical': return new MeshPhysicalMaterial( { color: 0xffffff, metalness: 1, roughness } );

	}

}

/** Replaces the mirror lookup's body for this material's program only (its own cache key). */
function injectMirrorLookup( material: Material, body: string ): void {

	registerLocalCubemapChunks();
	const table = ShaderChunk as unknown as Record<string, string>;
	const name = 'localcubemap_mirror_pars_fragment';
	const original = table[ name ];
	const injected = original.replace( /(vec4 localCubemapSampleMirror\([^)]*\)\s*\{)[\s\S]*?\n\t\}/, `$1\n${body}\n\t}` );
	if ( injected === original ) throw new Error( 'mirror lookup not found in the chunk' );
	material.onBeforeCompile = () => {

		table[ name ] = injected;
		queueMicrotask( () => {

			table[ name ] = original;

		} );

	};

	material.customProgramCacheKey = () => `mirror-injected:${body}`;

}

const renderer = createOracleRenderer( WIDTH, HEIGHT );

interface Stage {
	scene: Scene;
	probe: LocalCubemap;
	room: ReturnType<typeof oracleRoom>[ 'room' ];
	matrix: ReturnType<typeof oracleRoom>[ 'matrix' ];
	sphereWorld: Vector3;
}

const stages = new Map<string, Stage>();

/** The room of a variant with its probe, captured (or painted) once: every variant of it renders its own mirror in it. */
function stageOf( variant: ReflectionVariant ): Stage {

	const key = `${variant.source} ${variant.oriented} ${variant.mipmaps !== false}`;
	let stage = stages.get( key );
	if ( stage ) return stage;

	const { matrix, room, probeWorld, sphereWorld } = oracleRoom( variant.oriented );
	const scene = new Scene();
	scene.add( ...buildWalls( room ) );
	const { box, boxMatrix } = oracleProbeBox( variant.oriented, matrix );
	const cubeTexture = variant.source === 'cubeTexture' ? paintCubeTexture( room, probeWorld, 128 ) : undefined;
	const flatTarget = variant.mipmaps === false
		? new WebGLCubeRenderTarget( 256, { type: HalfFloatType, generateMipmaps: false, minFilter: LinearFilter } ) : undefined;
	const probe = new LocalCubemap( { position: probeWorld, box, boxMatrix, resolution: 256, texture: cubeTexture ?? flatTarget } );
	if ( variant.source === 'capture' ) probe.capture( renderer, scene );
	stage = { scene, probe, room, matrix, sphereWorld };
	stages.set( key, stage );
	return stage;

}

window.runReflectionOracle = async ( variant: ReflectionVariant ): Promise<OracleResult> => {

	const { scene, probe, room, matrix, sphereWorld } = stageOf( variant );
	const material = createMirror( variant.material, variant.roughness ?? 0 );
	if ( variant.mirrorLookup !== undefined ) injectMirrorLookup( material, variant.mirrorLookup );
	if ( variant.correction ) applyLocalCubemap( material, probe );
	else ( material as MeshBasicMaterial ).envMap = probe.envMapFor( material );

	const sphere = new Mesh( new SphereGeometry( SPHERE_RADIUS, 128, 64 ), material );
	sphere.position.copy( sphereWorld );
	scene.add( sphere );

	const camera = oracleCamera( matrix, sphereWorld );

	renderer.render( scene, camera );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );

	const result = scoreReflection( pixels, camera, room );

	// The stage stays for the next variant; the mirror goes.
	scene.remove( sphere );
	sphere.geometry.dispose();
	if ( variant.correction ) removeLocalCubemap( material );
	material.dispose();

	return result;

};

document.title = 'ready';
