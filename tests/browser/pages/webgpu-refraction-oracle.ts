// The refraction oracles on WebGPURenderer (WebGL2 backend): the scene, CPU trace and judge of the
// WebGL page (refractionOracleScene.ts), node materials bound with three-local-cubemap/webgpu.
// Also distance-based roughness: the WebGL page's rough floor, judged the same way.
import { Box3, Mesh, Scene, UnsignedByteType, type Material } from 'three';
import {
	MeshBasicNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial, MeshPhysicalNodeMaterial, MeshStandardNodeMaterial,
	RenderTarget, type Node,
} from 'three/webgpu';
import { Fn, cubeTexture, normalWorld, pmremTexture, positionWorld, reflectVector, refractVector } from 'three/tsl';
import { LocalCubemap, applyLocalCubemap, correctDirectionNode, removeLocalCubemap, type LocalCubemapNodeMaterial } from 'three-local-cubemap/webgpu';
import { buildWalls } from './checkerRoomWalls.js';
import {
	HEIGHT, OBJECT_LAYER, ROOM, SPHERE_RADIUS, WIDTH, scoreFresnel, scoreRefraction, stageLayout, toOptions,
	type FresnelResult, type RefractionMaterial, type RefractionResult, type RefractionVariant,
} from './refractionOracleScene.js';
import {
	DISTANCE_ROUGHNESS_PROBE, DISTANCE_ROUGHNESS_ROOM, diffDistanceRoughness, distanceRoughnessCamera, distanceRoughnessFloor,
	scoreDistanceRoughness,
	type DistanceRoughnessResult,
} from './distanceRoughnessScene.js';
import { createNodeOracleRenderer } from './webgpu-oracleRenderer.js';

export interface NodeDistanceRoughnessVariant {
	roughness: number;
	distanceRoughness: number;
	/** Test-injected: the PBR lookup without distance roughness (today's image). */
	legacy?: boolean;
	/** Drawn first with the probe at this distanceRoughness, then switched: the kept image is the draw after the switch. */
	switchedFrom?: number;
	/** The probe's box turned about y by this angle for the kept image (then world-aligned again). */
	turnBox?: number;
	/** With turnBox: drawn first with the world-aligned box, turned, drawn (kept), turned back and drawn (kept as `${label}-back`). */
	turnAfterDraw?: boolean;
	label: string;
}

declare global {
	interface Window {
		runNodeRefractionOracle: ( variant: RefractionVariant ) => Promise<RefractionResult>;
		runNodeFresnelOracle: () => Promise<FresnelResult>;
		runNodeDistanceRoughness: ( variant: NodeDistanceRoughnessVariant ) => Promise<DistanceRoughnessResult>;
		diffNodeRenders: ( a: string, b: string ) => { all: number; far: number };
	}
}

const renderer = createNodeOracleRenderer( WIDTH, HEIGHT );

/** The WebGL page's materials, as node materials. */
function createMaterial( kind: RefractionMaterial ): LocalCubemapNodeMaterial {

	switch ( kind ) {

		case 'basic': return new MeshBasicNodeMaterial( { color: 0xffffff } );
		case 'lambert': return new MeshLambertNodeMaterial( { color: 0xffffff } );
		case 'phong': return new MeshPhongNodeMaterial( { color: 0xffffff, specular: 0x000000 } );
		case 'standard': return new MeshStandardNodeMaterial( { color: 0xffffff, metalness: 0, roughness: 0 } );
		case 'physical': return new MeshPhysicalNodeMaterial( { color: 0xffffff, metalness: 0, roughness: 0, transmission: 1 } );

	}

}

// One room, one probe, one capture for the whole page: the water, the sphere and the rough floor
// are out of the capture (their layer), one shown at a time. The probe sits where the WebGL
// distance-roughness page has it (that judge depends on C); the refraction judges do not depend on
// C at all (the correction makes the lookup C-independent), so the WebGL pages' per-scene probes
// are not needed here.
const scene = new Scene();
scene.add( ...buildWalls( DISTANCE_ROUGHNESS_ROOM ) );
const water = stageLayout( 'water' );
const sphere = stageLayout( 'sphere' );
const objects = {
	water: new Mesh( water.geometry ),
	sphere: new Mesh( sphere.geometry ),
	floor: distanceRoughnessFloor(),
};
for ( const object of Object.values( objects ) ) {

	object.layers.set( OBJECT_LAYER );
	scene.add( object );

}

// 256 as the WebGL pages: at 128 the mirror itself is too blurred for the distance-roughness band to tell sharp from rough.
const probe = new LocalCubemap( { position: DISTANCE_ROUGHNESS_PROBE.clone(), box: new Box3( ROOM.min.clone(), ROOM.max.clone() ),
	resolution: 256 } );
const cameras = { water: water.camera, sphere: sphere.camera, floor: distanceRoughnessCamera( WIDTH / HEIGHT ) };
let captured = false;

const target = new RenderTarget( WIDTH, HEIGHT, { type: UnsignedByteType } );

/**
 * `material` on one of the objects, into an 8-bit target (linear, no tone mapping, as the WebGL pages' canvas), read back bottom row first.
 */
async function render( shown: keyof typeof objects, material: Material ): Promise<Uint8Array> {

	if ( ! captured ) {

		probe.capture( renderer, scene );
		captured = true;

	}

	for ( const [ name, object ] of Object.entries( objects ) ) object.visible = name === shown;
	objects[ shown ].material = material;
	renderer.setRenderTarget( target );
	renderer.render( scene, cameras[ shown ] );
	renderer.setRenderTarget( null );
	return new Uint8Array( await renderer.readRenderTargetPixelsAsync( target, 0, 0, WIDTH, HEIGHT ) as Uint8Array );

}

/** Renders kept by what was drawn: the judges that hold one image to several truths render it once. */
const renders = new Map<string, Uint8Array>();
const bound = new Map<string, LocalCubemapNodeMaterial>();

async function renderRefraction( shown: 'water' | 'sphere', kind: RefractionMaterial, refraction: RefractionVariant[ 'refraction' ],
	reflections: boolean, ior: number ): Promise<Uint8Array> {

	const options = refraction === 'plain' ? 'plain' : toOptions( refraction );
	const key = JSON.stringify( [ shown, kind, reflections,
		options === 'plain' ? `plain ${ior}` : [ options.ior, options.thickness, options.dispersion, options.absorption?.toArray() ] ] );
	const kept = renders.get( key );
	if ( kept ) return kept;

	let material: LocalCubemapNodeMaterial;
	if ( options === 'plain' ) {

		// three's own refraction of the probe's cubemap (refractVector, ratio 1 / ior): the negative control.
		material = createMaterial( kind );
		Object.assign( material, { refractionRatio: 1 / ior } );
		( material as unknown as { envNode: Node } ).envNode = cubeTexture( probe.texture, refractVector ) as unknown as Node;

	} else {

		// One material per kind and reflections, rebound: new optics are uniform values (no rebuild).
		const name = `${kind} ${reflections}`;
		material = bound.get( name ) ?? createMaterial( kind );
		bound.set( name, material );
		applyLocalCubemap( material, probe, { reflections, refraction: options } );

	}

	const pixels = await render( shown, material );
	if ( options === 'plain' ) material.dispose();
	renders.set( key, pixels );
	return pixels;

}

window.runNodeRefractionOracle = async ( variant ) => {

	const pixels = await renderRefraction( variant.scene, variant.material, variant.refraction, false, variant.truth.ior );
	return scoreRefraction( pixels, cameras[ variant.scene ], variant );

};

window.runNodeFresnelOracle = async () => {

	const IOR = 1.5;
	const refraction = { ior: IOR, thickness: 2 * SPHERE_RADIUS };
	const combined = await renderRefraction( 'sphere', 'basic', refraction, true, IOR );
	const reflectedMaterial = new MeshBasicNodeMaterial( { color: 0xffffff } );
	applyLocalCubemap( reflectedMaterial, probe, { reflections: true } );
	const reflected = await render( 'sphere', reflectedMaterial );
	removeLocalCubemap( reflectedMaterial );
	reflectedMaterial.dispose();
	const refracted = await renderRefraction( 'sphere', 'basic', refraction, false, IOR );
	return scoreFresnel( combined, reflected, refracted, cameras.sphere, IOR );

};

const kept = new Map<string, Uint8Array>();

/**
 * Test-injected: the package's PBR lookup as it was before distance roughness (the corrected
 * direction, three's own level), the "0 = today's image" control as the WebGL page's legacy chunk.
 */
function legacyEnvironmentNode(): Node {

	const environment = probe.environmentTexture;
	if ( ! environment ) throw new Error( 'the probe has no PMREM yet' );
	return Fn( ( builder ) => {

		const getUV = ( builder.context as { getUV?: ( texture: unknown, builder: unknown ) => Node<'vec3'> } ).getUV;
		return pmremTexture( environment ).context( {
			getUV: ( texture: unknown, b: unknown ) => {

				const direction = getUV ? getUV( texture, b ) : reflectVector;
				return direction === normalWorld ? direction : correctDirectionNode( probe.nodes, positionWorld, direction );

			},
		} );

	} )() as unknown as Node;

}

/** The probe's box turned about y (0: world-aligned again). */
function turnBox( angle: number ): void {

	probe.boxMatrix.makeRotationY( angle );
	probe.update();

}

window.runNodeDistanceRoughness = async ( variant ) => {

	const material = new MeshStandardNodeMaterial( { color: 0xffffff, metalness: 1, roughness: variant.roughness } );
	if ( variant.legacy ) material.envNode = legacyEnvironmentNode();
	else applyLocalCubemap( material, probe );
	if ( variant.switchedFrom !== undefined || variant.turnAfterDraw ) {

		probe.distanceRoughness = variant.switchedFrom ?? variant.distanceRoughness;
		await render( 'floor', material );

	}

	probe.distanceRoughness = variant.distanceRoughness;
	if ( variant.turnBox !== undefined ) turnBox( variant.turnBox );
	const pixels = await render( 'floor', material );
	kept.set( variant.label, pixels );
	if ( variant.turnBox !== undefined ) {

		turnBox( 0 );
		if ( variant.turnAfterDraw ) kept.set( `${variant.label}-back`, await render( 'floor', material ) );

	}

	if ( ! variant.legacy ) removeLocalCubemap( material );
	material.dispose();
	return scoreDistanceRoughness( pixels, cameras.floor );

};

window.diffNodeRenders = ( a, b ) => diffDistanceRoughness( kept.get( a ) as Uint8Array, kept.get( b ) as Uint8Array, cameras.floor );


await renderer.init();
document.title = 'ready';
