import type { Material, Object3D } from 'three';
import { CubeRenderTarget, type WebGPURenderer } from 'three/webgpu';
import type { GLTF, GLTFLoaderPlugin, GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { LocalCubemap } from '../LocalCubemap.js';
import { LocalCubemapGroup, type LocalCubemapGroupOptions } from '../group/LocalCubemapGroup.js';
import { applyLocalCubemap, type LocalCubemapMaterialOptions, type LocalCubemapNodeMaterial } from '../applyLocalCubemap.js';
import { checkGLTFPluginOptions, gltfBindTargets, makeGLTFLocalCubemaps, type GLTFLocalCubemaps as Found } from '../../core/gltf/gltfLocalCubemaps.js';

const WHERE = 'LocalCubemapGLTFPlugin (WebGPU)';

export interface LocalCubemapGLTFPluginOptions {
	/** Needed for MX_reflection_probes (their equirectangular images become cubes). */
	renderer?: WebGPURenderer;
	/** The face size of every probe to capture, instead of the file's (e.g. smaller on a phone). */
	resolution?: number;
	/** Two or more probes become one LocalCubemapGroup (default true); false keeps them apart. */
	group?: boolean;
	/** The group's options; the fallback defaults to the scene's MX_reflection_probes environment. */
	groupOptions?: LocalCubemapGroupOptions;
}

/** What the plugin puts at `gltf.userData.localCubemaps`. */
export type GLTFLocalCubemaps = Found<LocalCubemap, LocalCubemapGroup, WebGPURenderer>;

/**
 * The main entry's LocalCubemapGLTFPlugin on WebGPURenderer: reads the probes of a glTF file (the
 * `extras.localCubemap` convention and MX_reflection_probes) into this entry's LocalCubemaps (an embedded
 * bake, EXT_local_cubemap_bake, is not read: this entry has no LocalCubemap.load; those probes are captured), put at
 * `gltf.userData.localCubemaps`: `loader.register( ( parser ) => new LocalCubemapGLTFPlugin( parser, { renderer } ) )`.
 */
export class LocalCubemapGLTFPlugin implements GLTFLoaderPlugin {

	readonly name = 'three-local-cubemap';
	private readonly parser: GLTFParser;
	private readonly options: LocalCubemapGLTFPluginOptions;

	constructor( parser: GLTFParser, options: LocalCubemapGLTFPluginOptions = {} ) {

		checkGLTFPluginOptions( WHERE, options );
		this.parser = parser;
		this.options = options;

	}

	async afterRoot( result: GLTF ): Promise<void> {

		const { renderer, resolution, groupOptions } = this.options;
		result.userData.localCubemaps = await makeGLTFLocalCubemaps<LocalCubemap, LocalCubemapGroup, CubeRenderTarget, WebGPURenderer>(
			this.parser as never, result.scene, {
				where: WHERE, renderer, resolution,
				makeProbe: ( options ) => new LocalCubemap( options ),
				makeGroup: ( probes, fallback ) => new LocalCubemapGroup( probes, { fallback, ...groupOptions } ),
				fromEquirect: ( r, equirect, size ) => new CubeRenderTarget( size ).fromEquirectangularTexture( r, equirect ),
			}, this.options.group !== false );

	}

}

/**
 * Binds the probes of a loaded glTF file (`gltf.userData.localCubemaps`: the group, or the one probe)
 * to the materials under `root` (node materials and the plain ones WebGPURenderer converts; `filter`
 * picks), with applyLocalCubemap's options. Returns the materials bound.
 */
export function applyGLTFLocalCubemaps( root: Object3D, localCubemaps: GLTFLocalCubemaps, options: LocalCubemapMaterialOptions & {
	filter?: ( material: Material, mesh: Object3D ) => boolean; } = {} ): Material[] {

	const { filter, ...materialOptions } = options ?? {};
	const { source, materials } = gltfBindTargets( 'applyGLTFLocalCubemaps (WebGPU)', root, localCubemaps, filter );
	for ( const material of materials ) applyLocalCubemap( material as LocalCubemapNodeMaterial, source!, materialOptions );
	return materials;

}
