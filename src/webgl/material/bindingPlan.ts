import type { Material } from 'three';
import type { LocalCubemap } from '../probe/LocalCubemap.js';
import type { LocalCubemapGroup } from '../probe/LocalCubemapGroup.js';
import { describeValue, fail } from '../../core/utils/validation.js';
import { hasMipmaps } from '../../core/utils/mipmaps.js';
import { registerReflectionChunks, registerRefractionChunks, registerShadowChunks } from '../shaders/registry.js';
import { assertShadowsFit, createShadowUniforms, type ShadowUniforms } from '../../core/material/shadowLights.js';
import {
	assertGroupBindsSomething, resolveMaterialOptions, type LocalCubemapMaterialOptions, type ResolvedMaterialOptions,
} from '../../core/material/materialOptions.js';
import { createRefractionUniform, type RefractionUniform } from '../../core/material/refractionOptions.js';
import { assertMaterialKind, bindingSourceOf, type MaterialKind } from '../../core/material/bindingSource.js';
import type { GroupSlots } from '../../core/probe/groupSlots.js';

export const WHERE = 'applyLocalCubemap';
/** Of WebGL2's 16 fragment samplers, what a group's slots may take (the material's own maps need the rest). */
const MAX_GROUP_SAMPLERS = 12;
/**
 * Set while the probe's boxMatrix is the identity: the shaders skip the box transform. The binding
 * toggles it when the probe's update() changes that (one recompile).
 */
export const AXIS_ALIGNED_DEFINE = 'LOCAL_CUBEMAP_AXIS_ALIGNED';
/**
 * Set while the probe's distanceRoughness is above 0: at 0 the shaders leave its work out (a branch
 * on the uniform would still cost a software rasterizer all of it). The binding keeps it current
 * before each draw (one recompile when it turns on or off).
 */
export const DISTANCE_ROUGHNESS_DEFINE = 'LOCAL_CUBEMAP_DISTANCE_ROUGHNESS';
/** The defines the binding toggles after planning, kept out of the program key. */
const TOGGLED_DEFINES = [ AXIS_ALIGNED_DEFINE, DISTANCE_ROUGHNESS_DEFINE ];

/**
 * Everything applyLocalCubemap installs, computed without touching the material: every check that
 * can refuse the call runs while planning, so a refused call leaves the material as it was.
 */
export interface BindingPlan {
	kind: MaterialKind;
	options: ResolvedMaterialOptions;
	group: LocalCubemapGroup | null;
	/** The group's slots for this material (their selection made), or null for one probe. */
	slots: GroupSlots<LocalCubemap> | null;
	/** The probe, or for a group the front probe of the material's selection. */
	probe: LocalCubemap;
	/** Whether the binding sets envMap (reflections or refraction on): only then does a capture refresh it. */
	setsEnvMap: boolean;
	/** The defines the binding adds to the material's own. */
	defines: Record<string, string>;
	/** What customProgramCacheKey appends to the material's own key. */
	programKey: string;
	shadowUniforms: ShadowUniforms | null;
	refraction: RefractionUniform | null;
}

/** The material's family, or the refusal naming the five it can be. */
function kindOf( material: Material ): MaterialKind {

	return assertMaterialKind( WHERE, material, 'MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshStandardMaterial or MeshPhysicalMaterial (a ShaderMaterial can #include the chunks after registerLocalCubemapChunks())' );

}

/** The group, or null for one probe; the other entry's probes and groups are refused by name. */
function groupOf( source: unknown ): LocalCubemapGroup | null {

	const found = bindingSourceOf( source );
	if ( found?.entry === 'webgpu' ) {

		fail( WHERE, 'probe is a LocalCubemap or LocalCubemapGroup of three-local-cubemap/webgpu (WebGPURenderer); make it with the one of three-local-cubemap' );

	}

	if ( ! found ) fail( WHERE, `probe must be a LocalCubemap or a LocalCubemapGroup, got ${describeValue( source )}` );
	return found.group ? source as LocalCubemapGroup : null;

}

/** One sampler per slot for the cubemaps, one more for the coverage cubes; WebGL2 guarantees 16, and the material's own maps need some. */
function assertSamplersFit( group: LocalCubemapGroup, options: ResolvedMaterialOptions ): void {

	const perProbe = ( options.reflections || options.refraction ? 1 : 0 ) + ( options.shadows.length > 0 ? 1 : 0 );
	const fallbackSampler = group.fallback && options.reflections ? 1 : 0;
	const samplers = group.maxProbesPerMaterial * perProbe + fallbackSampler;
	if ( samplers <= MAX_GROUP_SAMPLERS ) return;
	fail( WHERE, `the LocalCubemapGroup's maxProbesPerMaterial ${group.maxProbesPerMaterial} needs ${samplers} texture samplers with these options (one per probe for the cubemaps, one per probe for the shadows${fallbackSampler ? ', one for the fallback' : ''}), more than the ${MAX_GROUP_SAMPLERS} this package allows of WebGL2's 16 (the material's own maps need the rest); use a group with maxProbesPerMaterial <= ${Math.floor( ( MAX_GROUP_SAMPLERS - fallbackSampler ) / perProbe )}` );

}

function assertGroupFits( group: LocalCubemapGroup, options: ResolvedMaterialOptions ): void {

	assertGroupBindsSomething( WHERE, options );
	if ( group.probes.length === 0 ) fail( WHERE, 'the LocalCubemapGroup has no probes' );
	assertSamplersFit( group, options );

}

/**
 * Registers the chunks the plan's shaders include, each capability's only when the binding uses it
 * (a group's come with its slots, see LocalCubemapGroup.slotsFor). This changes THREE.ShaderChunk
 * only (once, idempotent), never a material, and it can refuse: a group's PBR reflections or
 * refraction sample each probe's PMREM as a cube, which three 0.170 (cube-UV) cannot, and the
 * registration says so by name.
 */
function registerChunks( options: ResolvedMaterialOptions ): void {

	registerReflectionChunks();
	if ( options.shadows.length > 0 ) registerShadowChunks();
	if ( options.refraction ) registerRefractionChunks();

}

/** Whether a group's blended lookups replace the probe's: for its reflections, and for a PBR material's refraction. */
function blendsLookups( kind: MaterialKind, options: ResolvedMaterialOptions ): boolean {

	return options.reflections || ( options.refraction !== null && kind === 'physical' );

}

/** Whether the box fast path holds: the probe's box, or every box of the group (any may be selected), is world-aligned. */
export function isAxisAligned( probe: LocalCubemap, group: LocalCubemapGroup | null ): boolean {

	return group ? group.probes.every( ( p ) => p.uniform.value.axisAligned ) : probe.uniform.value.axisAligned;

}

/** What the defines depend on besides the options: the probe's (or group's) state at planning. */
interface ProbeState {
	axisAligned: boolean;
	distanceRoughness: boolean;
	slots: GroupSlots | null;
	fallback: boolean;
}

function definesFor( kind: MaterialKind, options: ResolvedMaterialOptions, state: ProbeState ): Record<string, string> {

	const { axisAligned, distanceRoughness, slots, fallback } = state;
	const defines: Record<string, string> = { USE_LOCAL_CUBEMAP: '' };
	if ( axisAligned ) defines[ AXIS_ALIGNED_DEFINE ] = '';
	// The compiled maximum only: the probes in it are uniforms.
	if ( slots ) defines.LOCAL_CUBEMAP_GROUP = String( slots.size );
	if ( fallback ) defines.LOCAL_CUBEMAP_GROUP_FALLBACK = '';
	if ( options.reflections ) defines.LOCAL_CUBEMAP_REFLECTION = '';
	if ( options.reflections && distanceRoughness ) defines[ DISTANCE_ROUGHNESS_DEFINE ] = '';
	// ior, thickness, dispersion and absorption are uniforms: every refracting material of a type shares one program.
	if ( options.refraction ) defines.LOCAL_CUBEMAP_REFRACTION = '';
	if ( kind === 'basic' && ( options.reflections || options.refraction ) ) defines.LOCAL_CUBEMAP_WORLD_NORMAL = '';
	// The count only: materials shadowing the same number of lights share a program.
	if ( options.shadows.length > 0 ) defines.LOCAL_CUBEMAP_SHADOWS = String( options.shadows.length );
	return defines;

}

/** three's key holds the defines too; this one keeps out the defines the binding toggles with the probe's state. */
function programKeyOf( defines: Record<string, string> ): string {

	const kept = Object.entries( defines ).filter( ( [ k ] ) => ! TOGGLED_DEFINES.includes( k ) );
	return `local-cubemap:${kept.map( ( [ k, v ] ) => v ? `${k}=${v}` : k ).join( ',' )}`;

}

/** Plans applyLocalCubemap( material, source, options ), refusing what cannot be bound; the material is not touched. */
export function planBinding( material: Material, source: LocalCubemap | LocalCubemapGroup,
	options: LocalCubemapMaterialOptions ): BindingPlan {

	const kind = kindOf( material );
	const group = groupOf( source );
	const resolved = resolveMaterialOptions( WHERE, options );
	if ( group ) assertGroupFits( group, resolved );
	registerChunks( resolved );
	const slots = group ? group.slotsFor( material, kind === 'physical', blendsLookups( kind, resolved ) ) : null;
	const probe = slots ? slots.selection[ 0 ] : source as LocalCubemap;
	const shadowProbes = group ? group.probes : [ probe ];
	assertShadowsFit( WHERE, resolved.shadows, kind === 'basic', shadowProbes.every( ( p ) => hasMipmaps( p.texture ) ), group ? 'texture of a probe of the group' : undefined );

	const defines = definesFor( kind, resolved, {
		axisAligned: isAxisAligned( probe, group ), distanceRoughness: probe.distanceRoughness > 0,
		slots, fallback: group !== null && group.fallback !== null,
	} );
	return {
		kind, options: resolved, group, slots, probe, defines,
		setsEnvMap: resolved.reflections || resolved.refraction !== null,
		programKey: programKeyOf( defines ),
		shadowUniforms: resolved.shadows.length > 0 ? createShadowUniforms( probe, resolved.shadows ) : null,
		refraction: resolved.refraction ? createRefractionUniform( resolved.refraction ) : null,
	};

}
