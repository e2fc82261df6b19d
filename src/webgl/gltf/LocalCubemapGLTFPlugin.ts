import { WebGLCubeRenderTarget, type Material, type Object3D, type WebGLRenderer } from 'three';
import type { GLTF, GLTFLoaderPlugin, GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { LocalCubemap } from '../probe/LocalCubemap.js';
import { LocalCubemapGroup, type LocalCubemapGroupOptions } from '../probe/LocalCubemapGroup.js';
import { applyLocalCubemap, type LocalCubemapMaterial, type LocalCubemapMaterialOptions } from '../material/applyLocalCubemap.js';
import { checkGLTFPluginOptions, gltfBindTargets, makeGLTFLocalCubemaps, type GLTFLocalCubemaps as Found } from '../../core/gltf/gltfLocalCubemaps.js';
import { loadEmbeddedBake } from '../../core/gltf/embeddedBake.js';

const WHERE = 'LocalCubemapGLTFPlugin';

export interface LocalCubemapGLTFPluginOptions {
	/** Needed for MX_reflection_probes (their equirectangular images become cubes); the probes' PMREM comes from it too. */
	renderer?: WebGLRenderer;
	/** The face size of every probe to capture, instead of the file's (e.g. smaller on a phone). */
	resolution?: number;
	/** Two or more probes become one LocalCubemapGroup (default true); false keeps them apart. */
	group?: boolean;
	/** The group's options; the fallback defaults to the scene's MX_reflection_probes environment. */
	groupOptions?: LocalCubemapGroupOptions;
}

/** What the plugin puts at `gltf.userData.localCubemaps`. */
export type GLTFLocalCubemaps = Found<LocalCubemap, LocalCubemapGroup, WebGLRenderer>;

/**
 * A GLTFLoader plugin that reads the probes of a glTF file (the `extras.localCubemap` convention and
 * MX_reflection_probes, see docs/gltf.md) into LocalCubemaps (a LocalCubemapGroup for two or more),
 * put at `gltf.userData.localCubemaps`; a probe with an embedded bake (EXT_local_cubemap_bake) is loaded, not captured:
 * `loader.register( ( parser ) => new LocalCubemapGLTFPlugin( parser, { renderer } ) )`.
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
		result.userData.localCubemaps = await makeGLTFLocalCubemaps<LocalCubemap, LocalCubemapGroup, WebGLCubeRenderTarget, WebGLRenderer>(
			this.parser as never, result.scene, {
				where: WHERE, renderer, resolution,
				makeProbe: ( options ) => new LocalCubemap( options ),
				makeGroup: ( probes, fallback ) => new LocalCubemapGroup( probes, { fallback, ...groupOptions } ),
				fromEquirect: ( r, equirect, size ) => new WebGLCubeRenderTarget( size ).fromEquirectangularTexture( r, equirect ),
				loadBaked: ( parser, probe ) => loadEmbeddedBake( WHERE, parser, probe,
					( where, parsed ) => LocalCubemap.fromParsed( where, parsed.faces[ 0 ], parsed, { renderer } ) ),
			}, this.options.group !== false );

	}

}

/**
 * Binds the probes of a loaded glTF file (`gltf.userData.localCubemaps`: the group, or the one probe)
 * to the materials under `root` (Basic, Lambert, Phong, Standard, Physical; `filter` picks), with
 * applyLocalCubemap's options. Returns the materials bound.
 */
export function applyGLTFLocalCubemaps( root: Object3D, localCubemaps: GLTFLocalCubemaps, options: LocalCubemapMaterialOptions & {
	filter?: ( material: Material, mesh: Object3D ) => boolean; } = {} ): Material[] {

	const { filter, ...materialOptions } = options ?? {};
	const { source, materials } = gltfBindTargets( 'applyGLTFLocalCubemaps', root, localCubemaps, filter );
	for ( const material of materials ) applyLocalCubemap( material as LocalCubemapMaterial, source!, materialOptions );
	return materials;

}
