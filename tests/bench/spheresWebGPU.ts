// The spheres scene of spheres.ts on WebGPURenderer: the same room, probe, light, spheres and
// camera, the spheres node materials (MeshStandardNodeMaterial) with three's plain envMap, bound
// with three-local-cubemap/webgpu, or a minimal reference written here in TSL (the twins of
// spheres.ts's GLSL ones): the least a box correction and a cubemap shadow cost on this renderer.
import { Mesh, PointLight, Scene, SphereGeometry, type PerspectiveCamera, type Texture } from 'three';
import { MeshStandardNodeMaterial, type Node, type WebGPURenderer } from 'three/webgpu';
import { Fn, float, length, max, min, normalWorld, pmremTexture, positionWorld, reflectVector, uniform } from 'three/tsl';
import { LocalCubemap, applyLocalCubemap, getLocalCubemap } from 'three-local-cubemap/webgpu';
import { installShadowHook, type ShadowVisibility } from '../../src/webgpu/shadow/shadowNodes.js';
import { LIGHT_POSITION, PROBE_POSITION, ROOM, SOFTNESS, SPHERE_LAYER, checkerTexture, createRoom, sphereLayout, spheresCamera } from './spheres.js';

export type SpheresWebGPUTechnique = 'plain' | 'package' | 'minimal' | 'package-shadow' | 'minimal-shadow';

type V3 = Node<'vec3'>;
const boxMin = uniform( ROOM.min ) as unknown as V3;
const boxMax = uniform( ROOM.max ) as unknown as V3;
const probePosition = uniform( PROBE_POSITION ) as unknown as V3;

/** The slab exit of the world AABB, seen from C: no guard, no matrix, no fallback. */
const minimalCorrect = Fn( ( [ p, d ]: [ V3, V3 ] ) => {

	const furthest = max( boxMax.sub( p ).div( d ), boxMin.sub( p ).div( d ) ).toConst();
	return p.add( d.mul( min( min( furthest.x, furthest.y ), furthest.z ) ) ).sub( probePosition );

} );

/** three's PMREM radiance lookup along the corrected direction (the irradiance along the normal as three makes it). */
function minimalEnvironmentNode( environment: Texture ): Node {

	return Fn( ( builder ) => {

		const getUV = ( builder.context as { getUV?: ( texture: unknown, builder: unknown ) => V3 } ).getUV;
		return pmremTexture( environment ).context( {
			getUV: ( texture: unknown, b: unknown ) => {

				const direction = getUV ? getUV( texture, b ) : reflectVector;
				return direction === normalWorld ? direction : minimalCorrect( positionWorld, direction );

			},
		} );

	} )() as unknown as Node;

}

/**
 * One slab exit toward the light and one explicit-level fetch of the coverage's alpha (the twin of
 * spheres.ts's benchShadowVisibility), through the package's per-light hook, whose own shader cost
 * is the ray to the light and the multiply into the light's colour.
 */
const minimalShadowVisibility: ShadowVisibility = ( _nodes, coverage, _maxLevel, worldPosition, toLight, _positional, softness ) => {

	const visibility = Fn( () => {

		const furthest = max( boxMax.sub( worldPosition ).div( toLight ), boxMin.sub( worldPosition ).div( toLight ) ).toConst();
		const t = min( min( furthest.x, furthest.y ), furthest.z ).toConst();
		const exitPoint = worldPosition.add( toLight.mul( t ) );
		return float( 1 ).sub( coverage.sample( exitPoint.sub( probePosition ) ).level( softness.mul( t ).mul( length( toLight ) ) ).a );

	} );
	return visibility() as unknown as Node<'float'>;

};

export interface SpheresWebGPUBench {
	scene: Scene;
	camera: PerspectiveCamera;
	probe: LocalCubemap;
	/** Throws unless the spheres carry exactly this variant's technique. */
	check(): void;
	dispose(): void;
}

export function createSpheresWebGPUBench( renderer: WebGPURenderer, technique: SpheresWebGPUTechnique, width: number, height: number,
	resolution = 128 ): SpheresWebGPUBench {

	if ( ! [ 'plain', 'package', 'minimal', 'package-shadow', 'minimal-shadow' ].includes( technique ) ) throw new Error( `bench: the WebGPU spheres have no technique ${technique}` );
	const scene = new Scene();
	const textures = Array.from( { length: 6 }, ( _, i ) => checkerTexture( i ) );
	scene.add( createRoom( textures ) );

	const probe = new LocalCubemap( { position: PROBE_POSITION, box: ROOM, resolution } );
	probe.capture( renderer, scene );

	const shadowed = technique.endsWith( '-shadow' );
	const lights: PointLight[] = [];
	if ( shadowed ) {

		const light = new PointLight( 0xffffff, 60, 0, 2 );
		light.position.copy( LIGHT_POSITION );
		light.layers.enable( SPHERE_LAYER );
		scene.add( light );
		lights.push( light );

	}

	const shadows = shadowed ? [ { light: lights[ 0 ], softness: SOFTNESS } ] : [];
	const minimal = technique.startsWith( 'minimal' );

	const geometry = new SphereGeometry( 0.55, 48, 24 );
	const materials: MeshStandardNodeMaterial[] = [];
	for ( const { roughness, position } of sphereLayout() ) {

		const material = new MeshStandardNodeMaterial( { color: 0xffffff, metalness: 1, roughness } );
		if ( technique === 'plain' ) material.envMap = probe.environmentTexture;
		else if ( minimal ) {

			material.envMap = probe.environmentTexture;
			material.envNode = minimalEnvironmentNode( probe.environmentTexture! );
			if ( shadowed ) installShadowHook( material, probe, shadows, minimalShadowVisibility );

		} else applyLocalCubemap( material, probe, { shadows } );
		const sphere = new Mesh( geometry, material );
		sphere.position.copy( position );
		sphere.layers.set( SPHERE_LAYER );
		scene.add( sphere );
		materials.push( material );

	}

	const camera = spheresCamera( width, height );

	function check(): void {

		for ( const material of materials ) {

			const bound = getLocalCubemap( material ) === probe && material.envNode !== null;
			const unbound = material.envMap === probe.environmentTexture && getLocalCubemap( material ) === null;
			const ok = technique === 'plain' ? unbound && material.envNode === null : minimal ? unbound && material.envNode !== null : bound;
			const hooked = Object.prototype.hasOwnProperty.call( material, 'setupLightingModel' );
			if ( ! ok || hooked !== shadowed ) throw new Error( `WebGPU spheres ${technique}: a sphere is not bound as the variant says (bound ${bound}, envNode ${material.envNode !== null}, shadow hook ${hooked})` );

		}

	}

	function dispose(): void {

		geometry.dispose();
		for ( const t of textures ) t.dispose();
		scene.traverse( ( o ) => {

			const mesh = o as Mesh;
			if ( ! mesh.isMesh ) return;
			if ( mesh.geometry !== geometry ) mesh.geometry.dispose();
			for ( const m of Array.isArray( mesh.material ) ? mesh.material : [ mesh.material ] ) m.dispose();

		} );
		probe.dispose();

	}

	return { scene, camera, probe, check, dispose };

}
