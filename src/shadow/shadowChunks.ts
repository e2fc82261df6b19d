import { ShaderChunk } from 'three';
import { CHUNK_PREFIX, registerLocalCubemapChunks } from '../material/chunks.js';

/** three's lights_fragment_begin with the cubemap visibility multiplied into each shadowed light. */
export const SHADOW_LIGHTS_CHUNK = `${CHUNK_PREFIX}shadow_lights_fragment_begin`;

type ChunkTable = Record<string, string>;

/**
 * Right after three fetched a light into `directLight` (and before its shadow map and RE_Direct),
 * the loop light's view-space uniforms identify it among the shadowed ones.
 */
const HOOKS: Array<{ anchor: RegExp; call: string }> = [
	{ anchor: /getPointLightInfo\(\s*pointLight\s*,\s*geometryPosition\s*,\s*directLight\s*\)\s*;/, call: 'localCubemapPointLightVisibility( pointLight.position )' },
	{ anchor: /getSpotLightInfo\(\s*spotLight\s*,\s*geometryPosition\s*,\s*directLight\s*\)\s*;/, call: 'localCubemapSpotLightVisibility( spotLight.position, spotLight.direction )' },
	{ anchor: /getDirectionalLightInfo\(\s*directionalLight\s*,\s*directLight\s*\)\s*;/, call: 'localCubemapDirectionalLightVisibility( directionalLight.direction )' },
];

let registered = false;

/** Registers the patched light loop (and, through registerLocalCubemapChunks, the shadow pars chunk), once. */
export function registerShadowChunks(): void {

	if ( registered ) return;
	registerLocalCubemapChunks();

	const table = ShaderChunk as unknown as ChunkTable;
	let source = table.lights_fragment_begin;
	for ( const { anchor, call } of HOOKS ) {

		if ( typeof source !== 'string' || ! anchor.test( source ) ) {

			throw new Error( `three-local-cubemap: THREE.ShaderChunk.lights_fragment_begin lacks the line the shadows hook onto (${anchor}); this three.js version is not supported` );

		}

		source = source.replace( anchor, ( m ) => `${m}\n\t\t#ifdef LOCAL_CUBEMAP_SHADOWS\n\t\tdirectLight.color *= ${call};\n\t\t#endif` );

	}

	// Each shadowed light's visibility, once per fragment, before three's light loops pick it up.
	table[ SHADOW_LIGHTS_CHUNK ] = `#ifdef LOCAL_CUBEMAP_SHADOWS\n\tlocalCubemapShadowsBegin();\n#endif\n${source}`;
	registered = true;

}
