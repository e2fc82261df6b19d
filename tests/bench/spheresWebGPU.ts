// The spheres scene of spheres.ts on WebGPURenderer: the same room, probe, spheres and camera, the
// spheres node materials (MeshStandardNodeMaterial) with three's plain envMap or bound with
// three-local-cubemap/webgpu.
import { Mesh, Scene, SphereGeometry, type PerspectiveCamera } from 'three';
import { MeshStandardNodeMaterial, type WebGPURenderer } from 'three/webgpu';
import { LocalCubemap, applyLocalCubemap, getLocalCubemap } from 'three-local-cubemap/webgpu';
import { PROBE_POSITION, ROOM, SPHERE_LAYER, checkerTexture, createRoom, sphereLayout, spheresCamera } from './spheres.js';

export type SpheresWebGPUTechnique = 'plain' | 'package';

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

	if ( technique !== 'plain' && technique !== 'package' ) throw new Error( `bench: the WebGPU spheres have no technique ${technique}` );
	const scene = new Scene();
	const textures = Array.from( { length: 6 }, ( _, i ) => checkerTexture( i ) );
	scene.add( createRoom( textures ) );

	const probe = new LocalCubemap( { position: PROBE_POSITION, box: ROOM, resolution } );
	probe.capture( renderer, scene );

	const geometry = new SphereGeometry( 0.55, 48, 24 );
	const materials: MeshStandardNodeMaterial[] = [];
	for ( const { roughness, position } of sphereLayout() ) {

		const material = new MeshStandardNodeMaterial( { color: 0xffffff, metalness: 1, roughness } );
		if ( technique === 'plain' ) material.envMap = probe.environmentTexture;
		else applyLocalCubemap( material, probe );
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
			const plain = material.envMap === probe.environmentTexture && getLocalCubemap( material ) === null;
			if ( technique === 'package' ? ! bound
				: ! plain ) throw new Error( `WebGPU spheres ${technique}: a sphere is not bound as the variant says (bound ${bound}, plain envMap ` +
					`${plain})` );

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
