// The refraction oracles on WebGLRenderer: the scene, trace and judge of refractionOracleScene.ts
// (shared with the WebGPU page), the plain materials bound with three-local-cubemap.
import {
	Color, CubeRefractionMapping, Mesh, MeshBasicMaterial, MeshLambertMaterial,
	MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, Scene, type Material, type PerspectiveCamera,
} from 'three';
import { LocalCubemap, applyLocalCubemap, removeLocalCubemap, type LocalCubemapMaterial } from 'three-local-cubemap';
import { buildWalls, createOracleRenderer } from './checkerRoomWalls.js';
import {
	HEIGHT, OBJECT_LAYER, ROOM, SPHERE_RADIUS, WIDTH, scoreFresnel, scoreRefraction, stageLayout, toOptions,
	type FresnelResult, type RefractionMaterial, type RefractionResult, type RefractionVariant,
} from './refractionOracleScene.js';

export type { FresnelResult, RefractionMaterial, RefractionResult, RefractionSettings,
	RefractionVariant } from './refractionOracleScene.js';

export interface ProgramResult {
	programsBefore: number;
	programsAfter: number;
	compilesBefore: number;
	compilesAfter: number;
	/** Mean |Δ| of the pixels: the new ior, thickness and absorption did take effect. */
	imageChange: number;
	/** Draw calls of one frame with a bound transmissive MeshPhysicalMaterial, and with three's own transmission. */
	boundCalls: number;
	threeTransmissionCalls: number;
}

declare global {
	interface Window {
		runRefractionOracle: ( variant: RefractionVariant ) => Promise<RefractionResult>;
		runFresnelOracle: () => Promise<FresnelResult>;
		runRefractionPrograms: () => Promise<ProgramResult>;
	}
}

const renderer = createOracleRenderer( WIDTH, HEIGHT );

function createMaterial( kind: RefractionMaterial ): LocalCubemapMaterial {

	switch ( kind ) {

		case 'basic': return new MeshBasicMaterial( { color: 0xffffff } );
		case 'lambert': return new MeshLambertMaterial( { color: 0xffffff } );
		case 'phong': return new MeshPhongMaterial( { color: 0xffffff, specular: 0x000000 } );
		case 'standard': return new MeshStandardMaterial( { color: 0xffffff, metalness: 0, roughness: 0 } );
		case 'physical': return new MeshPhysicalMaterial( { color: 0xffffff, metalness: 0, roughness: 0, transmission: 1 } );

	}

}

interface Stage {
	scene: Scene;
	camera: PerspectiveCamera;
	probe: LocalCubemap;
	object: Mesh;
	dispose(): void;
}

const stages = new Map<'water' | 'sphere', Stage>();

/** The stage of a scene, built and baked on first use: every oracle of the page renders its own material in it. */
function stageOf( kind: 'water' | 'sphere' ): Stage {

	let stage = stages.get( kind );
	if ( ! stage ) stages.set( kind, stage = buildStage( kind ) );
	return stage;

}

/** The room, the refracting object (out of the capture) and the probe, baked. */
function buildStage( kind: 'water' | 'sphere' ): Stage {

	const scene = new Scene();
	const walls = buildWalls( ROOM );
	scene.add( ...walls );

	const { geometry, probePosition, box, camera } = stageLayout( kind );
	const object = new Mesh( geometry );
	object.layers.set( OBJECT_LAYER );
	scene.add( object );

	const probe = new LocalCubemap( { position: probePosition, box, resolution: 256 } );
	probe.capture( renderer, scene );

	return {
		scene, camera, probe, object,
		dispose() {

			for ( const wall of walls ) {

				wall.geometry.dispose();
				( wall.material as Material ).dispose();

			}

			geometry.dispose();
			probe.dispose();

		},
	};

}

function render( stage: Stage ): Uint8Array {

	renderer.render( stage.scene, stage.camera );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	return pixels;

}

window.runRefractionOracle = async ( variant: RefractionVariant ): Promise<RefractionResult> => {

	const stage = stageOf( variant.scene );
	const material = createMaterial( variant.material );
	const texture = stage.probe.texture;
	const mapping = texture.mapping;
	if ( variant.refraction === 'plain' ) {

		texture.mapping = CubeRefractionMapping;
		Object.assign( material, { envMap: texture, refractionRatio: 1 / variant.truth.ior } );

	} else {

		applyLocalCubemap( material, stage.probe, { reflections: false, refraction: toOptions( variant.refraction ) } );

	}

	stage.object.material = material;
	const pixels = render( stage );
	texture.mapping = mapping;

	const result = scoreRefraction( pixels, stage.camera, variant );
	if ( variant.refraction !== 'plain' ) removeLocalCubemap( material );
	material.dispose();
	return result;

};

window.runFresnelOracle = async (): Promise<FresnelResult> => {

	const IOR = 1.5;
	const stage = stageOf( 'sphere' );
	const material = new MeshBasicMaterial( { color: 0xffffff } );
	stage.object.material = material;
	const refraction = { ior: IOR, thickness: 2 * SPHERE_RADIUS };

	applyLocalCubemap( material, stage.probe, { reflections: true, refraction } );
	const combined = render( stage );
	applyLocalCubemap( material, stage.probe, { reflections: true } );
	const reflected = render( stage );
	applyLocalCubemap( material, stage.probe, { reflections: false, refraction } );
	const refracted = render( stage );

	const result = scoreFresnel( combined, reflected, refracted, stage.camera, IOR );
	removeLocalCubemap( material );
	material.dispose();
	return result;

};

window.runRefractionPrograms = async (): Promise<ProgramResult> => {

	const stage = stageOf( 'sphere' );
	let compiles = 0;
	const counted = () => {

		const material = new MeshBasicMaterial( { color: 0xffffff } );
		material.onBeforeCompile = () => {

			compiles ++;

		};

		return material;

	};

	// Two spheres, two materials of one type with different optics: one program between them.
	const first = counted();
	const second = counted();
	applyLocalCubemap( first, stage.probe, { refraction: { ior: 1.3 } } );
	applyLocalCubemap( second, stage.probe,
		{ refraction: { ior: 1.7, thickness: 1.5, dispersion: 2, absorption: new Color( 0.5, 0.7, 0.9 ) } } );
	stage.object.material = first;
	const twin = new Mesh( stage.object.geometry, second );
	twin.layers.set( OBJECT_LAYER );
	twin.position.set( 2.2, 0.4, 0.9 );
	twin.scale.setScalar( 0.4 );
	stage.scene.add( twin );

	const before = render( stage );
	const programsBefore = renderer.info.programs?.length ?? 0;
	const compilesBefore = compiles;

	// New optics for the first: uniforms only.
	applyLocalCubemap( first, stage.probe, { refraction: { ior: 1.5, thickness: 1.5, absorption: new Color( 0.6, 0.8, 1 ) } } );
	const after = render( stage );
	let change = 0;
	for ( let i = 0; i < after.length; i += 4 ) change += Math.abs( after[ i ] - before[ i ] ) + Math.abs( after[ i + 1 ] - before[ i + 1 ] )
		+ Math.abs( after[ i + 2 ] - before[ i + 2 ] );

	const result: ProgramResult = {
		programsBefore, programsAfter: renderer.info.programs?.length ?? 0, compilesBefore, compilesAfter: compiles,
		imageChange: change / ( WIDTH * HEIGHT * 3 ), boundCalls: 0, threeTransmissionCalls: 0,
	};

	// A transmissive Physical material: bound, one pass; three's own transmission renders the opaque scene again first.
	stage.scene.remove( twin );
	const glass = new MeshPhysicalMaterial( { color: 0xffffff, roughness: 0, metalness: 0, transmission: 1, thickness: 1.5 } );
	stage.object.material = glass;
	const calls = () => {

		renderer.info.autoReset = false;
		renderer.info.reset();
		render( stage );
		const count = renderer.info.render.calls;
		renderer.info.autoReset = true;
		return count;

	};

	result.threeTransmissionCalls = calls();
	applyLocalCubemap( glass, stage.probe, { refraction: { ior: 1.5, thickness: 2 * SPHERE_RADIUS } } );
	result.boundCalls = calls();

	for ( const m of [ first, second, glass ] ) {

		removeLocalCubemap( m );
		m.dispose();

	}

	return result;

};


document.title = 'ready';
