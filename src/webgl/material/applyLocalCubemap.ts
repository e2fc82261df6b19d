import type { Material, Texture, WebGLProgramParametersWithUniforms, WebGLRenderer } from 'three';
import type { LocalCubemap } from '../probe/LocalCubemap.js';
import type { LocalCubemapGroup } from '../probe/LocalCubemapGroup.js';
import type { LocalCubemapMaterialOptions } from '../../core/material/materialOptions.js';
import { MaterialUniforms } from './materialUniforms.js';
import { bindToProbe, unbindFromProbe } from './probeBindings.js';
import { reportUnbound } from '../../core/probe/disposeWarning.js';
import { takeOverTransmission } from '../../core/material/physicalTransmission.js';
import type { GroupSlots } from '../../core/probe/groupSlots.js';
import { AXIS_ALIGNED_DEFINE, DISTANCE_ROUGHNESS_DEFINE, isAxisAligned, planBinding, type BindingPlan } from './bindingPlan.js';
import { patchShader } from './patchShader.js';
import type { LocalCubemapMaterial } from '../../core/material/bindingSource.js';
import { materialLabel, warnOnce, warnUntilCaptured } from '../../core/warnings.js';

export type { LocalCubemapMaterialOptions } from '../../core/material/materialOptions.js';
export type { LocalCubemapMaterial } from '../../core/material/bindingSource.js';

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
	/** The envMap the binding set last: one found in its place was set by hand meanwhile. */
	installedEnvMap: Texture | null;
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
/** Each material's uniforms, kept across bindings (see MaterialUniforms). */
const materialUniforms = new WeakMap<Material, MaterialUniforms>();

/** Switches a define of a bound material (one recompile, or a program three still has), when its condition changed. */
function setDefine( material: Material, name: string, on: boolean ): void {

	const defines = ( material as unknown as EnvMapped ).defines;
	if ( ! defines || on === ( name in defines ) ) return;
	if ( on ) defines[ name ] = '';
	else delete defines[ name ];
	material.needsUpdate = true;

}

/** Switches the box fast path of a bound material (one recompile), when a box turned oriented or back. */
function setAxisAligned( material: Material, axisAligned: boolean ): void {

	setDefine( material, AXIS_ALIGNED_DEFINE, axisAligned );

}

/**
 * Gives a built-in material parallax-corrected reflections of the probe (and the other effects
 * the options turn on). Works on MeshBasic, MeshLambert, MeshPhong, MeshStandard and
 * MeshPhysical materials. Chains the material's own onBeforeCompile and customProgramCacheKey;
 * materials with the same type and options share one program. Applying again rebinds; a refused
 * call (a clear error) leaves the material as it was, still bound to its probe.
 */
export function applyLocalCubemap<T extends LocalCubemapMaterial>( material: T, source: LocalCubemap | LocalCubemapGroup,
	options: LocalCubemapMaterialOptions = {} ): T {

	const plan = planBinding( material, source, options );
	if ( bindings.has( material ) ) removeLocalCubemap( material );
	const binding = saveMaterial( material, plan );
	installMaterial( material, plan, binding );
	bindings.set( material, binding );
	if ( plan.group && plan.slots ) binding.group = bindGroup( material, plan.group, plan.slots );
	else bindToProbe( plan.probe, material, probeEvents );
	material.addEventListener( 'dispose', binding.onDispose );
	material.needsUpdate = true;
	return material;

}

/** What the material has of its own, before the binding replaces it. */
function saveMaterial( material: Material, plan: BindingPlan ): Binding {

	const target = material as unknown as EnvMapped;
	const own = ( name: string ) => Object.prototype.hasOwnProperty.call( material, name );
	const probe = plan.probe;
	return {
		probe,
		group: null,
		setsEnvMap: plan.setsEnvMap,
		envMap: target.envMap,
		installedEnvMap: null,
		defines: target.defines,
		ownOnBeforeCompile: own( 'onBeforeCompile' ),
		onBeforeCompile: material.onBeforeCompile,
		ownCustomProgramCacheKey: own( 'customProgramCacheKey' ),
		customProgramCacheKey: material.customProgramCacheKey,
		ownOnBeforeRender: own( 'onBeforeRender' ),
		onBeforeRender: material.onBeforeRender,
		ownListeners: own( '_listeners' ),
		onDispose: () => {

			if ( plan.group ) removeLocalCubemap( material );
			else unbindFromProbe( probe, material );

		},
		restoreTransmission: null,
	};

}

/** The plan's defines, envMap and uniforms, and the hooks that patch, key and refresh the material's program. */
function installMaterial( material: Material, plan: BindingPlan, binding: Binding ): void {

	const target = material as unknown as EnvMapped;
	binding.restoreTransmission = plan.refraction ? takeOverTransmission( material, plan.refraction ) : null;
	target.defines = { ...( binding.defines ?? {} ), ...plan.defines };
	// Refraction samples the probe through the envMap too.
	if ( plan.setsEnvMap ) {

		target.envMap = binding.installedEnvMap = plan.probe.envMapFor( material );
		if ( target.envMap === null ) warnUntilCaptured( WHERE, plan.group ?? plan.probe, material, 'envMap',
			() => bindings.get( material ) === binding && binding.installedEnvMap === null, plan.group ? 'group' : 'probe' );

	}

	const uniforms = materialUniforms.get( material ) ?? new MaterialUniforms();
	uniforms.bind( plan.probe, plan.shadowUniforms, plan.refraction, plan.slots );
	materialUniforms.set( material, uniforms );

	const previousOnBeforeCompile = binding.onBeforeCompile;
	material.onBeforeCompile = function ( this: Material, shader: WebGLProgramParametersWithUniforms, renderer: WebGLRenderer ) {

		previousOnBeforeCompile.call( this, shader, renderer );
		patchShader( shader, material, plan );
		// All entries, whatever this binding uses: a later binding may reuse this compile's uniforms.
		Object.assign( shader.uniforms, uniforms.entries );

	};

	const previousCacheKey = binding.customProgramCacheKey;
	material.customProgramCacheKey = function ( this: Material ) {

		return `${previousCacheKey.call( this )}|${plan.programKey}`;

	};

	material.onBeforeRender = onBeforeRenderFor( material, binding, uniforms, plan );

}

/**
 * The material's own onBeforeRender, then the binding's distance-roughness define, uniform table and
 * group slots made current for this draw.
 */
function onBeforeRenderFor( material: Material, binding: Binding, uniforms: MaterialUniforms, plan: BindingPlan ): Material[ 'onBeforeRender' ] {

	const previous = binding.onBeforeRender;
	const slots = plan.slots;
	const reflections = plan.options.reflections;
	return function ( this: Material, renderer, scene, camera, geometry, object, renderGroup ) {

		previous.call( this, renderer, scene, camera, geometry, object, renderGroup );
		// A setter cannot reach every material (a group's front probe changes): checked here, it costs a compare per draw.
		if ( reflections ) setDefine( material, DISTANCE_ROUGHNESS_DEFINE, binding.probe.distanceRoughness > 0 );
		// three keeps one uniform table per material, the one of its last compile, and goes back to a
		// program it compiled earlier without calling onBeforeCompile: after an unbound draw (a
		// rebind, a toggle) that table lacks the entries, and the program would keep the old probe.
		const table = ( renderer.properties.get( material ) as { uniforms?: Record<string, unknown> } ).uniforms;
		if ( table && table.localCubemap !== uniforms.entries.localCubemap ) Object.assign( table, uniforms.entries );
		slots?.beforeRender( renderer, scene );

	};

}

/**
 * A group binding: the slots are refreshed before each draw (in the binding's onBeforeRender),
 * the envMap follows the front probe of the selection (three then defines the envmap code the
 * blend sits in, and PBR irradiance comes from that probe), and the group's events keep both
 * current.
 */
function bindGroup( material: Material, group: LocalCubemapGroup, slots: GroupSlots<LocalCubemap> ): GroupBinding {

	const onUpdate = () => {

		const binding = bindings.get( material );
		if ( ! binding ) return;
		setAxisAligned( material, isAxisAligned( binding.probe, group ) );
		slots.refresh( null, null );
		const front = slots.selection[ 0 ];
		if ( front ) {

			binding.probe = front;
			materialUniforms.get( material )?.setProbe( front );

		}

		refreshEnvMap( material, binding );

	};

	const bound: GroupBinding = {
		group, slots, onUpdate,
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

/** The envMap of the binding's (front) probe as it is now: a PBR material bound before the first capture had none. */
function refreshEnvMap( material: Material, binding: Binding ): void {

	if ( ! binding.setsEnvMap ) return; // shadows only: the material keeps its own envMap
	const target = material as unknown as EnvMapped;
	const envMap = binding.probe.envMapFor( material );
	if ( target.envMap !== binding.installedEnvMap ) warnOnce( material, 'envMap', WHERE, `the ${materialLabel( material )}'s envMap ` +
		'was set by hand while the material is bound to a probe; the probe\'s lookup replaces it (call removeLocalCubemap( material ) ' +
		'first to give it an envMap of your own)' );
	binding.installedEnvMap = envMap;
	if ( target.envMap !== envMap ) target.envMap = envMap;

}

/** Undoes applyLocalCubemap(): the material is as it was before, down to its own properties. */
export function removeLocalCubemap<T extends Material>( material: T ): T {

	const binding = bindings.get( material );
	if ( ! binding ) return material;
	restoreMaterial( material, binding );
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

/** Puts back what saveMaterial() kept: hooks, transmission, envMap, defines and listeners. */
function restoreMaterial( material: Material, binding: Binding ): void {

	const properties = material as unknown as Record<string, unknown>;
	const restore = ( name: 'onBeforeCompile' | 'customProgramCacheKey' | 'onBeforeRender', wasOwn: boolean, value: unknown ) => {

		if ( wasOwn ) properties[ name ] = value;
		else delete properties[ name ];

	};

	restore( 'onBeforeCompile', binding.ownOnBeforeCompile, binding.onBeforeCompile );
	restore( 'customProgramCacheKey', binding.ownCustomProgramCacheKey, binding.customProgramCacheKey );
	restore( 'onBeforeRender', binding.ownOnBeforeRender, binding.onBeforeRender );
	binding.restoreTransmission?.();
	const target = material as unknown as EnvMapped;
	target.envMap = binding.envMap;
	if ( binding.defines === undefined ) delete target.defines;
	else target.defines = binding.defines;

	material.removeEventListener( 'dispose', binding.onDispose );
	const listeners = ( material as unknown as { _listeners?: Record<string, unknown[]> } )._listeners;
	if ( ! binding.ownListeners && listeners
		&& Object.values( listeners ).every( ( list ) => list.length === 0 ) ) delete properties._listeners;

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
		if ( binding ) refreshEnvMap( material, binding );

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
