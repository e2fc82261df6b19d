import type { Material, Node, Texture } from 'three/webgpu';
import { Fn, float, int, normalWorld, pmremTexture, positionWorld, reflectVector, textureSize } from 'three/tsl';
import { describeValue, fail } from '../core/utils/validation.js';
import { reportUnbound } from '../core/probe/disposeWarning.js';
import { resolveMaterialOptions, type LocalCubemapMaterialOptions, type ResolvedMaterialOptions } from '../core/material/materialOptions.js';
import { assertMaterialKind, bindingSourceOf, type LocalCubemapNodeMaterial, type MaterialKind } from '../core/material/bindingSource.js';
import type { LocalCubemap } from './LocalCubemap.js';
import { boundGroup, unbindGroup } from './group/bindGroup.js';
import type { LocalCubemapGroup } from './group/LocalCubemapGroup.js';
import { localCubemapMirrorLevel } from './mirrorLevel.js';
import { correctDirectionNode } from './probeNodes.js';
import { lookupRoughnessNode } from './distanceRoughnessNodes.js';
import { NodeRefraction, pmremAtRoughness, type RefractionLookups } from './refraction/nodeRefraction.js';
import { assertWebGPURevision } from './revision.js';
import { assertShadowsFit } from '../core/material/shadowLights.js';
import { hasMipmaps } from '../core/utils/mipmaps.js';
import { installShadowHook, type NodeShadowHook } from './shadow/shadowNodes.js';
import { rgbOf, slotsOf } from './tsl.js';
import { materialLabel, warnOnce, warnUntilCaptured } from '../core/warnings.js';

/** The main entry's material options and validation; the README's feature table says what of them the WebGPU entry has. */
export type { LocalCubemapMaterialOptions, LocalCubemapNodeMaterial };

/** What applyLocalCubemap changed, to put back exactly. */
interface Binding {
	probe: LocalCubemap;
	kind: MaterialKind;
	reflections: boolean;
	envNode: Node | null;
	ownEnvNode: boolean;
	/** The envNode the binding installed (null while a PBR material waits for the first capture). */
	installed: Node | null;
	/** The refraction's backdrop, when the options have one. */
	refraction: NodeRefraction | null;
	/** The per-light shadow hook, when the options name lights. */
	shadows: NodeShadowHook | null;
	onCapture: () => void;
	/** The probe's state the build assumed (builtState): a change rebuilds. */
	built: string;
	onUpdate: () => void;
	onDispose: () => void;
	onMaterialDispose: () => void;
}

/** The slot a binding sets. */
type EnvNodeSlot = { envNode: Node | null };

const WHERE = 'applyLocalCubemap (WebGPU)';
const bindings = new WeakMap<Material, Binding>();

export { localCubemapMirrorLevel };

/**
 * The corrected radiance lookup of PBR node materials: the probe's PMREM, sampled along the
 * direction from C to where the (roughness-bent) reflection leaves the box. EnvironmentNode asks
 * this node for radiance and irradiance through its context's getUV; like the WebGL chunk
 * (radiance only), the irradiance lookup along the normal stays as three makes it. Made for the
 * probe's state now (builtState): a world-aligned box's lookup has no box transform, and distance
 * roughness at 0 is left out (a select on the uniform would still cost a software rasterizer all
 * of it); the binding makes a new node when that state changes.
 */
function pbrEnvironmentNode( probe: LocalCubemap, environment: Texture ): Node {

	const axisAligned = probe.uniform.value.axisAligned;
	const graded = probe.distanceRoughness > 0;
	return Fn( ( builder ) => {

		const outer = builder.context as { getUV?: ( texture: unknown, builder: unknown ) => Node<'vec3'>; getTextureLevel?: ( texture: unknown ) => Node };
		const getUV = outer.getUV;
		const getTextureLevel = outer.getTextureLevel;
		// The uncorrected direction of each lookup, for its distance-based roughness (PMREMNode asks for the UV first).
		const directions = new WeakMap<object, Node<'vec3'>>();
		return pmremTexture( environment ).context( {
			getUV: ( texture: object, b: unknown ) => {

				const direction = getUV ? getUV( texture, b ) : reflectVector;
				directions.set( texture, direction );
				return direction === normalWorld ? direction : correctDirectionNode( probe.nodes, positionWorld, direction, axisAligned );

			},
			getTextureLevel: ( texture: object ) => {

				const level = ( getTextureLevel ? getTextureLevel( texture ) : float( 0 ) ) as Node<'float'>;
				const direction = directions.get( texture );
				// The irradiance lookup (along the normal) keeps its level; the radiance takes HDRP's distance-based roughness.
				if ( ! direction || direction === normalWorld || ! graded ) return level;
				return lookupRoughnessNode( probe.nodes, probe.distanceRoughnessNode, positionWorld, direction, level );

			},
		} );

	} )() as Node;

}

/** What the PBR lookup and the shadow visibility are built for: a world-aligned box, distance roughness above 0. */
function builtState( probe: LocalCubemap ): string {

	return `${probe.uniform.value.axisAligned}|${probe.distanceRoughness > 0}`;

}

/** The probe's cubemap along a corrected direction, at the mirror's level. */
function mirrorLookup( probe: LocalCubemap, direction: Node<'vec3'> ): Node {

	// The cast: TextureSizeNode is typed without the node extensions (.x) every node has.
	const faceSize = float( ( textureSize( probe.textureNode, int( 0 ) ) as unknown as Node<'ivec2'> ).x );
	return probe.textureNode.sample( direction ).level( localCubemapMirrorLevel( direction, faceSize ) ) as Node;

}

/** The corrected lookup of Basic, Lambert and Phong node materials: the probe's cubemap along C → exit point, at the mirror's level. */
function basicEnvironmentNode( probe: LocalCubemap ): Node {

	return mirrorLookup( probe, correctDirectionNode( probe.nodes, positionWorld, reflectVector ) );

}

/** What a binding's refraction samples: the probe's corrected lookups (the PMREM once captured). */
function refractionLookups( binding: Binding ): RefractionLookups {

	const probe = binding.probe;
	// Only Standard and Physical refract through the PMREM: the others leave it unmade (LazyPrefilter).
	const environment = binding.kind === 'physical' ? probe.environmentTexture : null;
	return {
		nodes: probe.nodes,
		correct: ( origin, direction ) => correctDirectionNode( probe.nodes, origin, direction ),
		mirror: ( direction ) => rgbOf( mirrorLookup( probe, direction ) ),
		pmrem: environment ? pmremAtRoughness( environment ) : null,
		reflection: binding.reflections && binding.kind !== 'physical' ? rgbOf( basicEnvironmentNode( probe ) ) : null,
	};

}

function environmentFor( binding: Binding ): Node | null {

	if ( ! binding.reflections ) return null;
	if ( binding.kind !== 'physical' ) return basicEnvironmentNode( binding.probe );
	const environment = binding.probe.environmentTexture;
	return environment ? pbrEnvironmentNode( binding.probe, environment ) : null;

}

/**
 * What applyLocalCubemap installs, decided before the material is touched: every check that can
 * refuse the call runs while planning, so a refused call leaves the material as it was.
 */
interface BindingPlan {
	kind: MaterialKind;
	options: ResolvedMaterialOptions;
	/** The probe; null for a group. */
	probe: LocalCubemap | null;
	group: LocalCubemapGroup | null;
}

/** The material's family, or the refusal naming the five it can be. */
function kindOf( material: Material ): MaterialKind {

	return assertMaterialKind( WHERE, material, 'MeshBasicNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial, MeshStandardNodeMaterial or MeshPhysicalNodeMaterial (from three/webgpu), or the plain materials of those five kinds, which WebGPURenderer converts' );

}

/** This entry's probe or group; the main entry's are refused by name. */
function sourceOf( source: unknown ): Pick<BindingPlan, 'probe' | 'group'> {

	const found = bindingSourceOf( source );
	if ( found?.entry !== 'webgpu' ) {

		fail( WHERE, found ? 'probe is a LocalCubemap or LocalCubemapGroup of the main entry (WebGLRenderer); make it with the one of three-local-cubemap/webgpu' : `probe must be a LocalCubemap or a LocalCubemapGroup, got ${describeValue( source )}` );

	}

	return found.group ? { probe: null, group: source as LocalCubemapGroup } : { probe: source as LocalCubemap, group: null };

}

/** Plans applyLocalCubemap( material, source, options ), refusing what cannot be bound; the material is not touched. */
function planBinding( material: Material, source: unknown, options: LocalCubemapMaterialOptions ): BindingPlan {

	assertWebGPURevision( WHERE );
	const kind = kindOf( material );
	const { probe, group } = sourceOf( source );
	const resolved = resolveMaterialOptions( WHERE, options );
	if ( group ) group.assertBindable( resolved );
	else assertShadowsFit( WHERE, resolved.shadows, kind === 'basic', hasMipmaps( probe!.shadowTextureNode.value ) );
	return { kind, options: resolved, probe, group };

}

/** New optics on a refracting binding of the same probe and reflections: uniforms only, no rebuild. */
function isOpticsChange( bound: Binding | undefined, plan: BindingPlan ): bound is Binding & { refraction: NodeRefraction } {

	return !! bound && bound.probe === plan.probe && bound.reflections === plan.options.reflections && bound.refraction !== null &&
		plan.options.refraction !== null && ! bound.shadows && plan.options.shadows.length === 0;

}

/**
 * Gives a node material (MeshBasicNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial,
 * MeshStandardNodeMaterial, MeshPhysicalNodeMaterial) parallax-corrected reflections of a probe
 * of this entry, through `material.envNode`. The plain materials of those kinds work too:
 * WebGPURenderer converts a material at each build, copying its properties, envNode included. The
 * probe's moves are uniforms: no rebuild, but one when its box turns world-aligned or oriented, or
 * its distanceRoughness turns on from 0 or back. A PBR material bound before the probe's first
 * capture gets its envNode at that capture (one build).
 * A refused call (a clear error) leaves the material as it was, still bound to its probe.
 */
export function applyLocalCubemap<T extends LocalCubemapNodeMaterial>( material: T, probe: LocalCubemap | LocalCubemapGroup,
	options: LocalCubemapMaterialOptions = {} ): T {

	const plan = planBinding( material, probe, options );
	const bound = bindings.get( material );
	if ( isOpticsChange( bound, plan ) ) {

		bound.refraction.setOptics( plan.options.refraction! );
		return material;

	}

	removeLocalCubemap( material );
	if ( plan.group ) plan.group.bindMaterial( material, plan.kind === 'physical', plan.options.reflections );
	else bindProbe( material, plan.probe!, plan );
	return material;

}

/** Binds to one probe: the envNode, the refraction's backdrop and the shadow hook, and the listeners that keep them current. */
function bindProbe( material: Material, probe: LocalCubemap, plan: BindingPlan ): void {

	const target = slotsOf<EnvNodeSlot>( material );
	const { kind, options } = plan;
	const binding: Binding = {
		probe,
		kind,
		reflections: options.reflections,
		envNode: target.envNode,
		ownEnvNode: Object.prototype.hasOwnProperty.call( material, 'envNode' ),
		installed: null,
		refraction: options.refraction ? new NodeRefraction( material, kind === 'physical', options.reflections, options.refraction ) : null,
		shadows: options.shadows.length > 0 ? installShadowHook( material, probe, options.shadows ) : null,
		onCapture: () => onProbeCapture( material, binding ),
		built: builtState( probe ),
		onUpdate: () => onProbeUpdate( material, binding ),
		onDispose: () => {

			reportUnbound( probe as LocalCubemap, material );
			removeLocalCubemap( material );

		},
		onMaterialDispose: () => removeLocalCubemap( material ),
	};

	const envNode = environmentFor( binding );
	if ( envNode ) target.envNode = binding.installed = envNode;
	else if ( binding.reflections ) warnUntilCaptured( WHERE, probe, material, 'envNode',
		() => bindings.get( material ) === binding && binding.installed === null );
	binding.refraction?.apply( refractionLookups( binding ) );
	bindings.set( material, binding );
	probe.addEventListener( 'capture', binding.onCapture );
	probe.addEventListener( 'update', binding.onUpdate );
	probe.addEventListener( 'dispose', binding.onDispose );
	material.addEventListener( 'dispose', binding.onMaterialDispose );
	material.needsUpdate = true;

}

/**
 * The first capture makes the PMREM a PBR material bound before it was waiting for; later bakes reuse
 * its target (the nodes stay valid, no rebuild).
 */
function onProbeCapture( material: Material, binding: Binding ): void {

	const physical = binding.kind === 'physical';
	if ( physical && binding.refraction && ! binding.refraction.applied ) binding.refraction.apply( refractionLookups( binding ) );
	const target = slotsOf<EnvNodeSlot>( material );
	if ( ! binding.reflections ) return;
	const replaced = target.envNode !== ( binding.installed ?? binding.envNode );
	if ( binding.installed !== null && ! replaced ) return;
	const envNode = binding.installed ?? environmentFor( binding );
	if ( ! envNode ) return;
	// While getLocalCubemap( material ) reports the probe, the probe's lookup is what the material shows.
	if ( replaced ) warnOnce( material, 'envNode', WHERE, `the ${materialLabel( material )}'s envNode was ` +
		'set by hand while the material is bound to a probe; the probe\'s lookup replaces it at the probe\'s capture (call ' +
		'removeLocalCubemap( material ) first to give it an envNode of your own)' );
	target.envNode = binding.installed = envNode;
	material.needsUpdate = true;

}

/**
 * The probe moved (uniforms carry that), or what the build assumed of it changed: a box turned
 * oriented or back, distance roughness turned on or off. Then a new PBR lookup and a rebuild (the
 * shadow hook's key follows the box).
 */
function onProbeUpdate( material: Material, binding: Binding ): void {

	const state = builtState( binding.probe );
	if ( state === binding.built ) return;
	binding.built = state;
	const target = slotsOf<EnvNodeSlot>( material );
	// A PBR lookup of ours (not the material's own envNode kept until the first capture) is made again.
	if ( binding.reflections && binding.kind === 'physical' && target.envNode !== binding.envNode ) {

		const envNode = environmentFor( binding );
		if ( envNode ) target.envNode = envNode;

	}

	material.needsUpdate = true;

}

/** Undoes applyLocalCubemap() (of a probe or a group): the material's envNode is what it was before. */
export function removeLocalCubemap<T extends Material>( material: T ): T {

	const binding = bindings.get( material );
	if ( ! binding ) {

		unbindGroup( material );
		return material;

	}

	const target = slotsOf<EnvNodeSlot>( material );
	if ( binding.ownEnvNode ) target.envNode = binding.envNode;
	else delete ( target as { envNode?: Node | null } ).envNode;
	binding.refraction?.restore();
	binding.shadows?.restore();
	binding.probe.removeEventListener( 'capture', binding.onCapture );
	binding.probe.removeEventListener( 'update', binding.onUpdate );
	binding.probe.removeEventListener( 'dispose', binding.onDispose );
	material.removeEventListener( 'dispose', binding.onMaterialDispose );
	bindings.delete( material );
	material.needsUpdate = true;
	return material;

}

/** The probe or group a material is bound to, or null. */
export function getLocalCubemap( material: Material ): LocalCubemap | LocalCubemapGroup | null {

	return bindings.get( material )?.probe ?? boundGroup( material );

}
