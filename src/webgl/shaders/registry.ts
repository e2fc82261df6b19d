import { ShaderChunk } from 'three';
import { LocalCubemapError } from '../../core/errors.js';
import * as reflectionChunks from './reflectionChunks.js';
import * as shadowChunks from './shadowChunks.js';
import * as groupChunks from './groupChunks.js';
import * as refractionChunks from './refractionChunks.js';
import * as stereoReflectorChunks from './stereoReflectorChunks.js';
import { patchAtAnchor } from './patch.js';

/** Chunk names in THREE.ShaderChunk all start with this prefix. */
export const CHUNK_PREFIX = 'localcubemap_';

/** three's lights_fragment_begin with the cubemap visibility multiplied into each shadowed light. */
export const SHADOW_LIGHTS_CHUNK = `${CHUNK_PREFIX}shadow_lights_fragment_begin`;

/** three's envmap_fragment with the correction (Basic, Lambert, Phong). */
export const ENVMAP_CHUNK = `${CHUNK_PREFIX}envmap_fragment`;

/** three's envmap_physical_pars_fragment with the correction (Standard, Physical). */
export const ENVMAP_PHYSICAL_CHUNK = `${CHUNK_PREFIX}envmap_physical_pars_fragment`;

/** three's envmap_fragment with the group's blended lookup in place of its one (Basic, Lambert, Phong). */
export const GROUP_ENVMAP_CHUNK = `${CHUNK_PREFIX}group_envmap_fragment`;

/** three's envmap_physical_pars_fragment with the group's blended radiance (Standard, Physical). */
export const GROUP_ENVMAP_PHYSICAL_CHUNK = `${CHUNK_PREFIX}group_envmap_physical_pars_fragment`;

export type ChunkTable = Record<string, string>;

/** THREE.ShaderChunk as the table it is. */
function shaderChunks(): ChunkTable {

	return ShaderChunk as unknown as ChunkTable;

}

/** Anchors in three's chunks after which the correction goes, with the chunk each lives in. */
const PHYSICAL_ANCHOR = /(reflectVec\s*=\s*(?:transformDirectionByInverseViewMatrix|inverseTransformDirection)\(\s*reflectVec\s*,\s*viewMatrix\s*\)\s*;)/;
const BASIC_ANCHOR = /(\n[ \t]*#ifdef ENVMAP_TYPE_CUBE\b)/;
/** The non-PBR cubemap lookup (filtered by the footprint's shorter axis) and the blend (refraction replaces it). */
const BASIC_LOOKUP = /textureCube\(\s*envMap\s*,\s*(envMapRotation\s*\*\s*(?:reflectVec|vec3\(\s*flipEnvMap\s*\*\s*reflectVec\.x\s*,\s*reflectVec\.yz\s*\)))\s*\)/;
const BASIC_BLEND = /(\n[ \t]*#ifdef ENVMAP_BLENDING_MULTIPLY\b[\s\S]*?#endif)/;
/** The PBR radiance lookup's level: the distance-based roughness picks it. */
const PHYSICAL_LOOKUP = /(textureLod\(\s*envMap\s*,\s*envMapRotation\s*\*\s*reflectVec\s*,\s*roughnessToMip\(\s*|textureCubeUV\(\s*envMap\s*,\s*envMapRotation\s*\*\s*reflectVec\s*,\s*)roughness\b/; // r187 | 0.170
/** The lookups as applyLocalCubemap leaves them, which a group replaces with its blend. */
const PATCHED_BASIC_LOOKUP = /localCubemapSampleMirror\(\s*envMapRotation\s*\*\s*(?:reflectVec|vec3\(\s*flipEnvMap\s*\*\s*reflectVec\.x\s*,\s*reflectVec\.yz\s*\))\s*\)/; // r187 | 0.170 (a group's slots carry their own flips)
const PATCHED_PHYSICAL_LOOKUP = /vec4\s+envMapColor\s*=\s*textureLod\(\s*envMap\s*,\s*envMapRotation\s*\*\s*reflectVec\s*,\s*roughnessToMip\(\s*localCubemapRoughness\s*\)\s*\)\s*;/;

/**
 * Right after three fetched a light into `directLight` (and before its shadow map and RE_Direct),
 * the loop light's view-space uniforms identify it among the shadowed ones.
 */
const LIGHT_HOOKS: Array<{ anchor: RegExp; call: string }> = [
	{ anchor: /getPointLightInfo\(\s*pointLight\s*,\s*geometryPosition\s*,\s*directLight\s*\)\s*;/, call: 'localCubemapPointLightVisibility( pointLight.position )' },
	{ anchor: /getSpotLightInfo\(\s*spotLight\s*,\s*geometryPosition\s*,\s*directLight\s*\)\s*;/, call: 'localCubemapSpotLightVisibility( spotLight.position, spotLight.direction )' },
	{ anchor: /getDirectionalLightInfo\(\s*directionalLight\s*,\s*directLight\s*\)\s*;/, call: 'localCubemapDirectionalLightVisibility( directionalLight.direction )' },
];

/**
 * A patch of one of three's own chunks (`source`: its text so far, by default as three ships it);
 * the unsupported-version error names the chunk and the line.
 */
function patchThreeChunk( name: string, anchor: RegExp, insert: ( match: string,
	...groups: string[] ) => string, what: string, source: string = shaderChunks()[ name ] ): string {

	const missing = ( line: string ): never => {

		throw new LocalCubemapError( 'registerLocalCubemapChunks', `THREE.ShaderChunk.${name} lacks the line ${what} onto (${line}); this three.js version is not supported` );

	};

	if ( typeof source !== 'string' ) missing( String( anchor ) );
	return patchAtAnchor( source, anchor, insert, missing );

}

/** Copies chunk strings into THREE.ShaderChunk under their own names. */
function registerTable( chunks: ChunkTable ): void {

	Object.assign( shaderChunks(), chunks );

}

/**
 * Chunks that the reflections' text includes inside branches a binding without shadows or
 * refraction leaves off (three resolves every `#include`, taken or not): empty until the capability
 * registers its text, so that a bundle without that capability need not carry it.
 */
const INCLUDED_BY_REFLECTIONS = [ 'shadow_light_pars', 'refraction_pars_fragment', 'refraction_fragment', 'refraction_physical_fragment' ];

let reflectionsRegistered = false;
let shadowsRegistered = false;
let refractionRegistered = false;
let groupBlendRegistered = false;
let stereoReflectorRegistered = false;
let allRegistered = false;
/** The Basic/Lambert/Phong and the Standard/Physical group envmap chunks. */
const groupsRegistered = [ false, false ];

/**
 * Registers every chunk in THREE.ShaderChunk as `localcubemap_*` (and `stereoreflector_*`), once,
 * on first use — not at import, so the package stays free of side effects. Call it yourself before
 * compiling a ShaderMaterial that `#include`s them. (The package's own bindings register only what
 * they use: registerReflectionChunks and the capability's register function.)
 */
export function registerLocalCubemapChunks(): void {

	if ( allRegistered ) return;
	registerReflectionChunks();
	registerTable( shadowChunks );
	registerTable( groupChunks );
	registerTable( refractionChunks );
	registerTable( stereoReflectorChunks );
	allRegistered = true;

}

/**
 * Registers the reflections' chunks and three's envmap chunks with the correction spliced in, once:
 * what every applyLocalCubemap binding needs (the capabilities' chunks are registered by their own
 * functions).
 */
export function registerReflectionChunks(): void {

	if ( reflectionsRegistered ) return;

	const table = shaderChunks();
	registerTable( reflectionChunks );
	for ( const name of INCLUDED_BY_REFLECTIONS ) table[ `${CHUNK_PREFIX}${name}` ] ??= '';

	// three's own chunks with the correction spliced in, for applyLocalCubemap().
	let envmap = patchThreeChunk( 'envmap_fragment', BASIC_ANCHOR,
		( m ) => `\n#include <${CHUNK_PREFIX}reflection_fragment>${m}`, 'the correction hooks' );
	envmap = patchThreeChunk( 'envmap_fragment', BASIC_LOOKUP, ( _, direction: string ) => `localCubemapSampleMirror( ${direction} )`, 'the mirror lookup replaces', envmap );
	// 0.170 flips loaded cubes with a uniform; later releases fold the flip into envMapRotation.
	const flip = /flipEnvMap/.test( table.envmap_fragment );
	table[ `${CHUNK_PREFIX}mirror_pars_fragment` ] = `#define LOCAL_CUBEMAP_ENVMAP_DIRECTION( d ) ( envMapRotation * ${flip ? 'vec3( flipEnvMap * ( d ).x, ( d ).yz )' : '( d )'} )\n${reflectionChunks.localcubemap_mirror_pars_fragment}`;
	table[ ENVMAP_CHUNK ] = patchThreeChunk( 'envmap_fragment', BASIC_BLEND,
		( m ) => `\n#ifdef LOCAL_CUBEMAP_REFRACTION\n#include <${CHUNK_PREFIX}refraction_fragment>\n#else${m}\n#endif`, 'the refraction replaces', envmap );
	const physical = patchThreeChunk( 'envmap_physical_pars_fragment', PHYSICAL_ANCHOR,
		( m ) => `${m}\n#include <${CHUNK_PREFIX}distance_roughness_fragment>\n#include <${CHUNK_PREFIX}physical_reflection_fragment>`, 'the correction hooks' );
	table[ ENVMAP_PHYSICAL_CHUNK ] = `#include <${CHUNK_PREFIX}distance_roughness_pars_fragment>\n` + patchThreeChunk( 'envmap_physical_pars_fragment', PHYSICAL_LOOKUP,
		( _, before: string ) => `${before}localCubemapRoughness`, 'the distance-based roughness picks the level of', physical );

	reflectionsRegistered = true;

}

/** Registers the refraction chunks (and the reflections'), once; only refracting materials need them. */
export function registerRefractionChunks(): void {

	if ( refractionRegistered ) return;
	registerReflectionChunks();
	registerTable( refractionChunks );
	refractionRegistered = true;

}

/**
 * Registers a group's blend chunks (and the reflections'), once: what every material bound to a
 * LocalCubemapGroup includes, whatever it takes from the group.
 */
export function registerGroupBlendChunks(): void {

	if ( groupBlendRegistered ) return;
	registerReflectionChunks();
	registerTable( groupChunks );
	groupBlendRegistered = true;

}

/** Registers StereoReflector's chunks and the ones its shaders include (reflections, group blend), once. */
export function registerStereoReflectorChunks(): void {

	if ( stereoReflectorRegistered ) return;
	registerGroupBlendChunks();
	registerTable( stereoReflectorChunks );
	stereoReflectorRegistered = true;

}

/** Registers the shadow chunks and the patched light loop (and the reflections'), once; only shadowed materials need them. */
export function registerShadowChunks(): void {

	if ( shadowsRegistered ) return;
	registerReflectionChunks();
	registerTable( shadowChunks );

	const table = shaderChunks();
	let source = table.lights_fragment_begin;
	for ( const { anchor, call } of LIGHT_HOOKS ) {

		source = patchThreeChunk( 'lights_fragment_begin', anchor,
			( m ) => `${m}\n\t\t#ifdef LOCAL_CUBEMAP_SHADOWS\n\t\tdirectLight.color *= ${call};\n\t\t#endif`, 'the shadows hook', source );

	}

	// Each shadowed light's visibility, once per fragment, before three's light loops pick it up.
	table[ SHADOW_LIGHTS_CHUNK ] = `#ifdef LOCAL_CUBEMAP_SHADOWS\n\tlocalCubemapShadowsBegin();\n#endif\n${source}`;
	shadowsRegistered = true;

}

/**
 * Registers the group variant of the patched envmap chunk a group's reflections need, once: the
 * Basic/Lambert/Phong blend (`physical` false) or the Standard/Physical one. Only materials taking
 * their reflections from a LocalCubemapGroup need them (a group's shadows and refraction do not).
 * The PBR blend samples each probe's PMREM as a mipmapped cube (three r171 and later): on 0.170
 * the anchors are missing and the error says so.
 */
export function registerGroupChunks( physical: boolean ): void {

	if ( groupsRegistered[ physical ? 1 : 0 ] ) return;
	registerGroupBlendChunks();

	const table = shaderChunks();
	if ( physical ) {

		table[ GROUP_ENVMAP_PHYSICAL_CHUNK ] = patchThreeChunk( 'envmap_physical_pars_fragment', PATCHED_PHYSICAL_LOOKUP,
			// The distance-based roughness is the front probe's (localCubemap is the material's front probe).
			() => 'vec4 envMapColor = localCubemapGroupRadiance( vLocalCubemapWorldPosition, reflectVec, roughnessToMip( localCubemapRoughness ) );', 'the group blend replaces', table[ ENVMAP_PHYSICAL_CHUNK ] );

	} else {

		table[ GROUP_ENVMAP_CHUNK ] = patchThreeChunk( 'envmap_fragment', PATCHED_BASIC_LOOKUP,
			() => 'localCubemapGroupColor( vLocalCubemapWorldPosition, reflectVec )', 'the group blend replaces', table[ ENVMAP_CHUNK ] );

	}

	groupsRegistered[ physical ? 1 : 0 ] = true;

}
