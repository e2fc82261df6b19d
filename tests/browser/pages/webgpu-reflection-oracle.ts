// The reflection oracle on WebGPURenderer (WebGL2 backend): the same scene, CPU trace and judge as
// the WebGL page (reflectionOracleScene.ts), node materials bound with three-local-cubemap/webgpu.
// Negative controls: three's plain envMap, and three's own getParallaxCorrectNormal (C tied to the
// box centre; axis-aligned boxes only, as it knows no box orientation).
import { type CubeTexture, Mesh, MeshBasicMaterial, MeshStandardMaterial, MixOperation, Scene,
	SphereGeometry, UnsignedByteType, Vector3 } from 'three';
import {
	MeshBasicNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial, MeshPhysicalNodeMaterial, MeshStandardNodeMaterial,
	RenderTarget, type Node,
} from 'three/webgpu';
import { cubeTexture, getParallaxCorrectNormal, pmremTexture, positionWorld, reflectVector, uniform } from 'three/tsl';
import {
	LocalCubemap, applyLocalCubemap, correctDirectionNode, removeLocalCubemap, type LocalCubemapNodeMaterial,
} from 'three-local-cubemap/webgpu';
import { buildWalls } from './checkerRoomWalls.js';
import type { OracleMaterial } from './reflection-oracle.js';
import {
	HEIGHT, SPHERE_RADIUS, WIDTH, oracleCamera, oracleProbeBox, oracleRoom, paintCubeTexture, scoreReflection, type OracleResult,
} from './reflectionOracleScene.js';
import { createNodeOracleRenderer } from './webgpu-oracleRenderer.js';

export interface NodeReflectionVariant {
	material: OracleMaterial;
	source: 'capture' | 'cubeTexture';
	/**
	 * package: applyLocalCubemap; plain: the probe's texture as envMap; threeParallax:
	 * getParallaxCorrectNormal; implicitLevel (Basic, Lambert, Phong): the package's corrected
	 * direction at the GPU's own mip level, without the mirror level.
	 */
	correction: 'package' | 'plain' | 'threeParallax' | 'implicitLevel';
	oriented: boolean;
	/** The plain three.js material of the kind (WebGPURenderer converts it) instead of the node material. */
	converted?: boolean;
}

declare global {
	interface Window { runNodeReflectionOracle: ( variant: NodeReflectionVariant ) => Promise<OracleResult> }
}

const renderer = createNodeOracleRenderer( WIDTH, HEIGHT );

/** The WebGL page's mirrors, as node materials (or as the plain materials, which WebGPURenderer converts). */
function createMirror( kind: OracleMaterial, converted: boolean ): LocalCubemapNodeMaterial {

	if ( converted ) switch ( kind ) {

		case 'basic': return new MeshBasicMaterial( { color: 0xffffff } );
		case 'standard': return new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness: 0 } );
		default: throw new Error( `no converted ${kind} case` );

	}

	switch ( kind ) {

		case 'basic': return new MeshBasicNodeMaterial( { color: 0xffffff } );
		case 'lambert': return new MeshLambertNodeMaterial( { color: 0xffffff, combine: MixOperation, reflectivity: 1 } );
		case 'phong': return new MeshPhongNodeMaterial( { color: 0xffffff, combine: MixOperation, reflectivity: 1, specular: 0x000000 } );
		case 'standard': return new MeshStandardNodeMaterial( { color: 0xffffff, metalness: 1, roughness: 0 } );
		case 'physical': return new MeshPhysicalNodeMaterial( { color: 0xffffff, metalness: 1, roughness: 0 } );

	}

}

interface Stage {
	scene: Scene;
	probe: LocalCubemap;
	room: ReturnType<typeof oracleRoom>[ 'room' ];
	matrix: ReturnType<typeof oracleRoom>[ 'matrix' ];
	sphereWorld: Vector3;
	box: ReturnType<typeof oracleProbeBox>[ 'box' ];
}

const stages = new Map<string, Stage>();

/** The room of a variant with its probe, captured (or painted) once: every variant of it renders its own mirror in it. */
function stageOf( variant: NodeReflectionVariant ): Stage {

	const key = `${variant.source} ${variant.oriented}`;
	let stage = stages.get( key );
	if ( stage ) return stage;

	const { matrix, room, probeWorld, sphereWorld } = oracleRoom( variant.oriented );
	const scene = new Scene();
	scene.add( ...buildWalls( room ) );
	const { box, boxMatrix } = oracleProbeBox( variant.oriented, matrix );
	const painted = variant.source === 'cubeTexture' ? paintCubeTexture( room, probeWorld, 128 ) : undefined;
	const probe = new LocalCubemap( { position: probeWorld, box, boxMatrix, resolution: 256, texture: painted } );
	if ( variant.source === 'capture' ) probe.capture( renderer, scene );
	stage = { scene, probe, room, matrix, sphereWorld, box };
	stages.set( key, stage );
	return stage;

}

window.runNodeReflectionOracle = async ( variant ) => {

	const { scene, probe, room, matrix, sphereWorld, box } = stageOf( variant );
	const material = createMirror( variant.material, variant.converted === true );
	const pbr = variant.material === 'standard' || variant.material === 'physical';
	const environment = pbr ? probe.environmentTexture : probe.texture;
	if ( ! environment ) throw new Error( 'the probe has no environment to sample' );
	const holder = material as unknown as { envMap: unknown; envNode: Node | null };
	if ( variant.correction === 'package' ) applyLocalCubemap( material, probe );
	else if ( variant.correction === 'plain' ) holder.envMap = environment;
	else if ( variant.correction === 'implicitLevel' ) {

		if ( pbr ) throw new Error( 'PBR materials read the PMREM, which the mirror level does not touch' );
		holder.envNode = probe.textureNode.sample( correctDirectionNode( probe.nodes, positionWorld, reflectVector ) ) as unknown as Node;

	} else {

		if ( variant.oriented ) throw new Error( 'getParallaxCorrectNormal takes an axis-aligned box only' );
		const size = uniform( box.getSize( new Vector3() ) );
		const centre = uniform( box.getCenter( new Vector3() ) );
		const direction = getParallaxCorrectNormal( reflectVector, size, centre );
		holder.envNode = ( pbr ? pmremTexture( environment, direction )
			: cubeTexture( environment as CubeTexture, direction ) ) as unknown as Node;

	}

	const sphere = new Mesh( new SphereGeometry( SPHERE_RADIUS, 128, 64 ), material );
	sphere.position.copy( sphereWorld );
	scene.add( sphere );
	const camera = oracleCamera( matrix, sphereWorld );

	// Into an 8-bit target (linear, no tone mapping, as the WebGL page's canvas), read back bottom row first.
	const target = new RenderTarget( WIDTH, HEIGHT, { type: UnsignedByteType } );
	renderer.setRenderTarget( target );
	renderer.render( scene, camera );
	renderer.setRenderTarget( null );
	const pixels = new Uint8Array( await renderer.readRenderTargetPixelsAsync( target, 0, 0, WIDTH, HEIGHT ) as Uint8Array );
	const result = scoreReflection( pixels, camera, room );

	scene.remove( sphere );
	sphere.geometry.dispose();
	if ( variant.correction === 'package' ) removeLocalCubemap( material );
	material.dispose();
	target.dispose();
	return result;

};

await renderer.init();
document.title = 'ready';
