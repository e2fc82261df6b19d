import { ShaderChunk } from 'three';
import * as chunks from '../shaders.js';

/** Chunk names in THREE.ShaderChunk all start with this prefix. */
export const CHUNK_PREFIX = 'localcubemap_';

type ChunkTable = Record<string, string>;

/** Anchors in three's chunks after which the correction goes, with the chunk each lives in. */
const PHYSICAL_ANCHOR = /(reflectVec\s*=\s*(?:transformDirectionByInverseViewMatrix|inverseTransformDirection)\(\s*reflectVec\s*,\s*viewMatrix\s*\)\s*;)/;
const BASIC_ANCHOR = /(\n[ \t]*#ifdef ENVMAP_TYPE_CUBE\b)/;
/** The non-PBR cubemap lookup (filtered by the footprint's shorter axis) and the blend (refraction replaces it). */
const BASIC_LOOKUP = /textureCube\(\s*envMap\s*,\s*envMapRotation\s*\*\s*reflectVec\s*\)/;
/** The PBR radiance lookup's level: the distance-based roughness picks it. */
const PHYSICAL_LOOKUP = /(textureLod\(\s*envMap\s*,\s*envMapRotation\s*\*\s*reflectVec\s*,\s*roughnessToMip\(\s*)roughness(\s*\)\s*\))/;
const BASIC_BLEND = /(\n[ \t]*#ifdef ENVMAP_BLENDING_MULTIPLY\b[\s\S]*?#endif)/;

let registered = false;

function patchChunk( name: string, anchor: RegExp, insert: ( match: string, ...groups: string[] ) => string, source = ( ShaderChunk as unknown as ChunkTable )[ name ] ): string {

	if ( typeof source !== 'string' || ! anchor.test( source ) ) {

		throw new Error( `three-local-cubemap: THREE.ShaderChunk.${name} lacks the line the correction hooks onto (${anchor}); this three.js version is not supported` );

	}

	return source.replace( anchor, insert );

}

/**
 * Registers the chunks in THREE.ShaderChunk as `localcubemap_*`, once, on first use — not at
 * import, so the package stays free of side effects. Call it yourself before compiling a
 * ShaderMaterial that `#include`s them.
 */
export function registerLocalCubemapChunks(): void {

	if ( registered ) return;

	const table = ShaderChunk as unknown as ChunkTable;
	for ( const [ name, source ] of Object.entries( chunks ) ) table[ name ] = source;

	// three's own chunks with the correction spliced in, for applyLocalCubemap().
	let envmap = patchChunk( 'envmap_fragment', BASIC_ANCHOR,
		( m ) => `\n#include <${CHUNK_PREFIX}reflection_fragment>${m}` );
	envmap = patchChunk( 'envmap_fragment', BASIC_LOOKUP, () => 'localCubemapSampleMirror( reflectVec )', envmap );
	table[ `${CHUNK_PREFIX}envmap_fragment` ] = patchChunk( 'envmap_fragment', BASIC_BLEND,
		( m ) => `\n#ifdef LOCAL_CUBEMAP_REFRACTION\n#include <${CHUNK_PREFIX}refraction_fragment>\n#else${m}\n#endif`, envmap );
	const physical = patchChunk( 'envmap_physical_pars_fragment', PHYSICAL_ANCHOR,
		( m ) => `${m}\n#include <${CHUNK_PREFIX}distance_roughness_fragment>\n#include <${CHUNK_PREFIX}physical_reflection_fragment>` );
	table[ `${CHUNK_PREFIX}envmap_physical_pars_fragment` ] = `#include <${CHUNK_PREFIX}distance_roughness_pars_fragment>\n` +
		patchChunk( 'envmap_physical_pars_fragment', PHYSICAL_LOOKUP, ( _, before: string, after: string ) => `${before}localCubemapRoughness${after}`, physical );

	registered = true;

}
