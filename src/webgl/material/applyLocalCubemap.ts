import type { Material, Texture, WebGLProgramParametersWithUniforms, WebGLRenderer } from 'three';
import type { LocalCubemap } from '../probe/LocalCubemap.js';
import type { LocalCubemapGroup } from '../probe/LocalCubemapGroup.js';
import { describeValue, fail } from '../../core/utils/validation.js';
import { hasMipmaps } from '../../core/utils/mipmaps.js';
import {
	CHUNK_PREFIX, ENVMAP_CHUNK, ENVMAP_PHYSICAL_CHUNK, GROUP_ENVMAP_CHUNK, GROUP_ENVMAP_PHYSICAL_CHUNK, SHADOW_LIGHTS_CHUNK,
	registerGroupChunks, registerLocalCubemapChunks, registerShadowChunks,
} from '../shaders/registry.js';
import { replaceInclude as replaceIncludeLine } from '../shaders/patch.js';
import { assertShadowsFit, createShadowUniforms } from '../../core/material/shadowLights.js';
import { resolveMaterialOptions, type LocalCubemapMaterialOptions, type ResolvedMaterialOptions } from '../../core/material/materialOptions.js';
import { MaterialUniforms } from './materialUniforms.js';
import { bindToProbe, unbindFromProbe } from './probeBindings.js';
import { reportUnbound } from '../../core/probe/disposeWarning.js';
import { createRefractionUniform, type RefractionUniform } from '../../core/material/refractionOptions.js';
import { takeOverTransmission } from '../../core/material/physicalTransmission.js';
import { GroupSlots } from '../../core/probe/groupSlots.js';

export type { LocalCubemapMaterialOptions } from '../../core/material/materialOptions.js';

/** The parts of a binding to a LocalCubemapGroup. */
interface GroupBinding {
	group: LocalCubemapGroup;
	slots: GroupSlots<LocalCubemap>;
	onUpdate: () => void;
	onDispose: () => void;
}

/** What applyLocalCubemap changed, to put back exactly. */
interface Binding {
	/** The probe, or for a group the front probe of the material's selection. */
	probe: LocalCubemap;
	group: GroupBinding | null;
	/** Whether the binding set envMap (reflections or refraction on): only then does a capture refresh it. */
	setsEnvMap: boolean;
	envMap: Texture | null;
	defines: Record<string, unknown> | undefined;
	ownOnBeforeCompile: boolean;
	onBeforeCompile: Material[ 'onBeforeCompile' ];
	ownCustomProgramCacheKey: boolean;
	customProgramCacheKey: Material[ 'customProgramCacheKey' ];
	ownOnBeforeRender: boolean;
	onBeforeRender: Material[ 'onBeforeRender' ];
	/** EventDispatcher creates `_listeners` on first use; an exact restore removes it again. */
	ownListeners: boolean;
	onDispose: () => void;
	/** Puts back a MeshPhysicalMaterial's transmission the refraction took over. */
	restoreTransmission: ( () => void ) | null;
}

type EnvMapped = Material & { envMap: Texture | null; defines?: Record<string, unknown> };

const WHERE = 'applyLocalCubemap';
const bindings = new WeakMap<Material, Binding>();
/** Of WebGL2's 16 fragment samplers, what a group's slots may take (the material's own maps need the rest). */
const MAX_GROUP_SAMPLERS = 12;
/** Each material's uniforms, kept across bindings (see MaterialUniforms). */
const materialUniforms = new WeakMap<Material, MaterialUniforms>();

type Kind = 'basic' | 'lambert' | 'phong' | 'physical';

function kindOf( material: Material ): Kind | null {

	const m = material as unknown as Record<string, unknown>;
	if ( m.isMeshStandardMaterial === true ) return 'physical'; // MeshPhysicalMaterial too
	if ( m.isMeshPhongMaterial === true ) return 'phong';
	if ( m.isMeshLambertMaterial === true ) return 'lambert';
	if ( m.isMeshBasicMaterial === true ) return 'basic';
	return null;

}

function replaceInclude( source: string, include: string, replacement: string, stage: string, material: Material ): string {

	return replaceIncludeLine( source, include, replacement, ( line ) => fail( WHERE, `the ${stage} shader of ${material.type} has no ${line} to extend; another onBeforeCompile removed it` ) );

}

function patchShader( shader: WebGLProgramParametersWithUniforms, material: Material, kind: Kind, shadows: boolean, refraction: boolean, group: boolean, reflections: boolean ): void {

	shader.vertexShader = replaceInclude( shader.vertexShader, 'common', `#include <common>\n#include <${CHUNK_PREFIX}pars_vertex>`, 'vertex', material );
	shader.vertexShader = replaceInclude( shader.vertexShader, 'worldpos_vertex', `#include <worldpos_vertex>\n#include <${CHUNK_PREFIX}vertex>`, 'vertex', material );

	const groupPars = group ? `\n#include <${CHUNK_PREFIX}group_pars_fragment>\n#include <${CHUNK_PREFIX}group_reflection_pars_fragment>` : '';
	let fragment = replaceInclude( shader.fragmentShader, 'envmap_common_pars_fragment', `#include <${CHUNK_PREFIX}pars_fragment>\n#include <envmap_common_pars_fragment>\n#include <${CHUNK_PREFIX}mirror_pars_fragment>${groupPars}\n#include <${CHUNK_PREFIX}refraction_pars_fragment>`, 'fragment', material );
	// A group's blended lookups replace three's envMap lookup only when the group gives the reflections.
	const groupLookups = group && reflections;
	fragment = kind === 'physical'
		? replaceInclude( fragment, 'envmap_physical_pars_fragment', `#include <${groupLookups ? GROUP_ENVMAP_PHYSICAL_CHUNK : ENVMAP_PHYSICAL_CHUNK}>`, 'fragment', material )
		: replaceInclude( fragment, 'envmap_fragment', `#include <${groupLookups ? GROUP_ENVMAP_CHUNK : ENVMAP_CHUNK}>`, 'fragment', material );
	if ( refraction && kind === 'physical' ) {

		fragment = replaceInclude( fragment, 'transmission_fragment', `#include <transmission_fragment>\n#include <${CHUNK_PREFIX}refraction_physical_fragment>`, 'fragment', material );

	}

	if ( shadows ) {

		fragment = replaceInclude( fragment, 'lights_pars_begin', `#include <lights_pars_begin>\n#include <${CHUNK_PREFIX}shadow_pars_fragment>`, 'fragment', material );
		fragment = replaceInclude( fragment, 'lights_fragment_begin', `#include <${SHADOW_LIGHTS_CHUNK}>`, 'fragment', material );

	}

	shader.fragmentShader = fragment;

}

/** Set while the probe's boxMatrix is the identity: the shaders skip the box transform. The binding toggles it when the probe's update() changes that (one recompile). */
const AXIS_ALIGNED_DEFINE = 'LOCAL_CUBEMAP_AXIS_ALIGNED';

/** Whether the box fast path holds: the probe's box, or every box of the group (any may be selected), is world-aligned. */
function isAxisAligned( probe: LocalCubemap, group: LocalCubemapGroup | null ): boolean {

	return group ? group.probes.every( ( p ) => p.uniform.value.axisAligned ) : probe.uniform.value.axisAligned;

}

/** Switches the box fast path of a bound material (one recompile), when a box turned oriented or back. */
function setAxisAligned( material: Material, axisAligned: boolean ): void {

	const defines = ( material as unknown as EnvMapped ).defines;
	if ( ! defines || axisAligned === ( AXIS_ALIGNED_DEFINE in defines ) ) return;
	if ( axisAligned ) defines[ AXIS_ALIGNED_DEFINE ] = '';
	else delete defines[ AXIS_ALIGNED_DEFINE ];
	material.needsUpdate = true;

}

function definesFor( kind: Kind, options: ResolvedMaterialOptions, axisAligned: boolean, groupSlots: number, groupFallback: boolean ): Record<string, string> {

	const defines: Record<string, string> = { USE_LOCAL_CUBEMAP: '' };
	if ( axisAligned ) defines[ AXIS_ALIGNED_DEFINE ] = '';
	// The compiled maximum only: the probes in it are uniforms.
	if ( groupSlots > 0 ) defines.LOCAL_CUBEMAP_GROUP = String( groupSlots );
	if ( groupFallback ) defines.LOCAL_CUBEMAP_GROUP_FALLBACK = '';
	if ( options.reflections ) defines.LOCAL_CUBEMAP_REFLECTION = '';
	// ior, thickness, dispersion and absorption are uniforms: every refracting material of a type shares one program.
	if ( options.refraction ) defines.LOCAL_CUBEMAP_REFRACTION = '';
	if ( kind === 'basic' && ( options.reflections || options.refraction ) ) defines.LOCAL_CUBEMAP_WORLD_NORMAL = '';

	// The count only: materials shadowing the same number of lights share a program.
	if ( options.shadows.length > 0 ) defines.LOCAL_CUBEMAP_SHADOWS = String( options.shadows.length );

	return defines;

}

/**
 * Gives a built-in material parallax-corrected reflections of the probe (and the other effects
 * the options turn on). Works on MeshBasic, MeshLambert, MeshPhong, MeshStandard and
 * MeshPhysical materials. Chains the material's own onBeforeCompile and customProgramCacheKey;
 * materials with the same type and options share one program. Applying again rebinds.
 */
export function applyLocalCubemap<T extends Material>( material: T, source: LocalCubemap | LocalCubemapGroup, options: LocalCubemapMaterialOptions = {} ): T {

	if ( ! material || ( material as Material ).isMaterial !== true ) fail( WHERE, `material must be a THREE.Material, got ${describeValue( material )}` );
	const kind = kindOf( material );
	if ( kind === null ) {

		fail( WHERE, `${material.type} cannot be extended; use MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshStandardMaterial or MeshPhysicalMaterial (a ShaderMaterial can #include the chunks after registerLocalCubemapChunks())` );

	}

	const group = source && ( source as LocalCubemapGroup ).isLocalCubemapGroup === true ? source as LocalCubemapGroup : null;
	if ( ! group && ( ! source || ( source as LocalCubemap ).isLocalCubemap !== true ) ) fail( WHERE, `probe must be a LocalCubemap or a LocalCubemapGroup, got ${describeValue( source )}` );
	const resolved = resolveMaterialOptions( WHERE, options );
	if ( group ) {

		if ( ! resolved.reflections && resolved.shadows.length === 0 && ! resolved.refraction ) fail( WHERE, 'option reflections: false with no shadows and no refraction binds nothing of the LocalCubemapGroup' );
		if ( group.probes.length === 0 ) fail( WHERE, 'the LocalCubemapGroup has no probes' );
		// One sampler per slot for the cubemaps, one more for the coverage cubes; WebGL2 guarantees 16, and the material's own maps need some.
		const perProbe = ( resolved.reflections || resolved.refraction ? 1 : 0 ) + ( resolved.shadows.length > 0 ? 1 : 0 );
		const fallbackSampler = group.fallback && resolved.reflections ? 1 : 0;
		const samplers = group.maxProbesPerMaterial * perProbe + fallbackSampler;
		if ( samplers > MAX_GROUP_SAMPLERS ) {

			fail( WHERE, `the LocalCubemapGroup's maxProbesPerMaterial ${group.maxProbesPerMaterial} needs ${samplers} texture samplers with these options (one per probe for the cubemaps, one per probe for the shadows${fallbackSampler ? ', one for the fallback' : ''}), more than the ${MAX_GROUP_SAMPLERS} this package allows of WebGL2's 16 (the material's own maps need the rest); use a group with maxProbesPerMaterial <= ${Math.floor( ( MAX_GROUP_SAMPLERS - fallbackSampler ) / perProbe )}` );

		}

	}

	const slots = group ? new GroupSlots<LocalCubemap>( group, material, kind === 'physical' ) : null;
	const probe = group ? slots!.selection[ 0 ] : source as LocalCubemap;
	const shadowed = resolved.shadows.length > 0;
	const shadowProbes = group ? group.probes : [ probe ];
	assertShadowsFit( WHERE, resolved.shadows, kind === 'basic', shadowProbes.every( ( p ) => hasMipmaps( p.texture ) ), group ? 'texture of a probe of the group' : undefined );

	if ( bindings.has( material ) ) removeLocalCubemap( material );
	registerLocalCubemapChunks();
	if ( shadowed ) registerShadowChunks();
	// A group's PBR refraction samples each probe's PMREM as a cube too: on 0.170 (cube-UV) the registration refuses it by name.
	if ( group && ( resolved.reflections || ( resolved.refraction !== null && kind === 'physical' ) ) ) registerGroupChunks( kind === 'physical' );
	const shadowUniforms = shadowed ? createShadowUniforms( probe, resolved.shadows ) : null;
	const refraction: RefractionUniform | null = resolved.refraction ? createRefractionUniform( resolved.refraction ) : null;
	const refracting = refraction !== null;

	const target = material as unknown as EnvMapped;
	const own = ( name: string ) => Object.prototype.hasOwnProperty.call( material, name );
	const previousOnBeforeCompile = material.onBeforeCompile;
	const previousCacheKey = material.customProgramCacheKey;

	const binding: Binding = {
		probe,
		group: null,
		setsEnvMap: resolved.reflections || resolved.refraction !== null,
		envMap: target.envMap,
		defines: target.defines,
		ownOnBeforeCompile: own( 'onBeforeCompile' ),
		onBeforeCompile: previousOnBeforeCompile,
		ownCustomProgramCacheKey: own( 'customProgramCacheKey' ),
		customProgramCacheKey: previousCacheKey,
		ownOnBeforeRender: own( 'onBeforeRender' ),
		onBeforeRender: material.onBeforeRender,
		ownListeners: own( '_listeners' ),
		onDispose: () => {

			if ( group ) removeLocalCubemap( material );
			else unbindFromProbe( probe, material );

		},
		restoreTransmission: refraction ? takeOverTransmission( material, refraction ) : null,
	};

	const defines = definesFor( kind, resolved, isAxisAligned( probe, group ), slots ? slots.size : 0, group !== null && group.fallback !== null );
	// three's key holds the defines too; this one keeps out the box define, which the probe toggles.
	const programKey = `local-cubemap:${Object.entries( defines ).filter( ( [ k ] ) => k !== AXIS_ALIGNED_DEFINE ).map( ( [ k, v ] ) => v ? `${k}=${v}` : k ).join( ',' )}`;

	target.defines = { ...( binding.defines ?? {} ), ...defines };
	// Refraction samples the probe through the envMap too.
	if ( resolved.reflections || refracting ) target.envMap = probe.envMapFor( material );

	const uniforms = materialUniforms.get( material ) ?? new MaterialUniforms();
	uniforms.bind( probe, shadowUniforms, refraction, slots );
	materialUniforms.set( material, uniforms );

	material.onBeforeCompile = function ( this: Material, shader: WebGLProgramParametersWithUniforms, renderer: WebGLRenderer ) {

		previousOnBeforeCompile.call( this, shader, renderer );
		patchShader( shader, material, kind, shadowed, refracting, slots !== null, resolved.reflections );
		// All entries, whatever this binding uses: a later binding may reuse this compile's uniforms.
		Object.assign( shader.uniforms, uniforms.entries );

	};

	material.customProgramCacheKey = function ( this: Material ) {

		return `${previousCacheKey.call( this )}|${programKey}`;

	};

	const previousOnBeforeRender = binding.onBeforeRender;
	material.onBeforeRender = function ( this: Material, renderer, scene, camera, geometry, object, renderGroup ) {

		previousOnBeforeRender.call( this, renderer, scene, camera, geometry, object, renderGroup );
		// three keeps one uniform table per material, the one of its last compile, and goes back to a
		// program it compiled earlier without calling onBeforeCompile: after an unbound draw (a
		// rebind, a toggle) that table lacks the entries, and the program would keep the old probe.
		const table = ( renderer.properties.get( material ) as { uniforms?: Record<string, unknown> } ).uniforms;
		if ( table && table.localCubemap !== uniforms.entries.localCubemap ) Object.assign( table, uniforms.entries );
		slots?.beforeRender( renderer, scene );

	};

	bindings.set( material, binding );
	if ( group && slots ) binding.group = bindGroup( material, group, slots );
	else bindToProbe( probe, material, probeEvents );
	material.addEventListener( 'dispose', binding.onDispose );
	material.needsUpdate = true;
	return material;

}

/**
 * A group binding: the slots are refreshed before each draw (in the binding's onBeforeRender),
 * the envMap follows the front probe of the selection (three then defines the envmap code the
 * blend sits in, and PBR irradiance comes from that probe), and the group's events keep both
 * current.
 */
function bindGroup( material: Material, group: LocalCubemapGroup, slots: GroupSlots<LocalCubemap> ): GroupBinding {

	const refreshEnvMap = () => {

		const binding = bindings.get( material );
		if ( ! binding ) return;
		setAxisAligned( material, isAxisAligned( binding.probe, group ) );
		slots.refresh( null, null );
		const front = slots.selection[ 0 ];
		if ( front ) {

			binding.probe = front;
			materialUniforms.get( material )?.setProbe( front );

		}

		if ( ! binding.setsEnvMap ) return; // shadows only: the material keeps its own envMap
		const target = material as unknown as EnvMapped;
		const envMap = binding.probe.envMapFor( material );
		if ( target.envMap !== envMap ) target.envMap = envMap;

	};

	const bound: GroupBinding = {
		group, slots,
		onUpdate: refreshEnvMap,
		onDispose: () => {

			reportUnbound( group, material );
			removeLocalCubemap( material );

		},
	};

	group.addEventListener( 'update', bound.onUpdate );
	group.addEventListener( 'capture', bound.onUpdate );
	group.addEventListener( 'dispose', bound.onDispose );
	return bound;

}

/** Undoes applyLocalCubemap(): the material is as it was before, down to its own properties. */
export function removeLocalCubemap<T extends Material>( material: T ): T {

	const binding = bindings.get( material );
	if ( ! binding ) return material;

	const target = material as unknown as EnvMapped;
	const restore = ( name: 'onBeforeCompile' | 'customProgramCacheKey' | 'onBeforeRender', wasOwn: boolean, value: unknown ) => {

		if ( wasOwn ) ( material as unknown as Record<string, unknown> )[ name ] = value;
		else delete ( material as unknown as Record<string, unknown> )[ name ];

	};

	restore( 'onBeforeCompile', binding.ownOnBeforeCompile, binding.onBeforeCompile );
	restore( 'customProgramCacheKey', binding.ownCustomProgramCacheKey, binding.customProgramCacheKey );
	restore( 'onBeforeRender', binding.ownOnBeforeRender, binding.onBeforeRender );
	binding.restoreTransmission?.();
	target.envMap = binding.envMap;
	if ( binding.defines === undefined ) delete target.defines;
	else target.defines = binding.defines;

	material.removeEventListener( 'dispose', binding.onDispose );
	const listeners = ( material as unknown as { _listeners?: Record<string, unknown[]> } )._listeners;
	if ( ! binding.ownListeners && listeners && Object.values( listeners ).every( ( list ) => list.length === 0 ) ) {

		delete ( material as unknown as { _listeners?: unknown } )._listeners;

	}

	const group = binding.group;
	if ( group ) {

		group.group.removeEventListener( 'update', group.onUpdate );
		group.group.removeEventListener( 'capture', group.onUpdate );
		group.group.removeEventListener( 'dispose', group.onDispose );

	} else {

		unbindFromProbe( binding.probe, material );

	}

	bindings.delete( material );
	material.needsUpdate = true;
	return material;

}

/** The probe or group a material is bound to, or null. */
export function getLocalCubemap( material: Material ): LocalCubemap | LocalCubemapGroup | null {

	const binding = bindings.get( material );
	if ( ! binding ) return null;
	return binding.group ? binding.group.group : binding.probe;

}

/** What a bound material does on its probe's events. */
const probeEvents = {

	/** A new bake: the material samples the new PMREM (PBR materials bound before the first capture had none). */
	captured( material: Material ): void {

		const binding = bindings.get( material );
		if ( ! binding || ! binding.setsEnvMap ) return; // shadows only: the material keeps its own envMap
		const target = material as unknown as EnvMapped;
		const envMap = binding.probe.envMapFor( material );
		if ( target.envMap !== envMap ) target.envMap = envMap;

	},

	/** The probe moved: uniforms carry that, but a box turned oriented (or back) switches the shader path. */
	updated( material: Material ): void {

		const probe = bindings.get( material )?.probe;
		if ( probe ) setAxisAligned( material, isAxisAligned( probe, null ) );

	},

	/** The probe is being disposed: sampling it would render black, so the material goes back to what it was. */
	disposed( material: Material ): void {

		removeLocalCubemap( material );

	},

};
