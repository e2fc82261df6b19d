import type { Material, Node, Texture } from 'three/webgpu';
import { Fn, float, int, normalWorld, pmremTexture, positionWorld, reflectVector, textureSize } from 'three/tsl';
import { describeValue, fail } from '../core/utils/validation.js';
import { reportUnbound } from '../core/probe/disposeWarning.js';
import { resolveMaterialOptions, type LocalCubemapMaterialOptions } from '../core/material/materialOptions.js';
import type { LocalCubemap } from './LocalCubemap.js';
import { bindGroup, boundGroup, isNodeLocalCubemapGroup, unbindGroup } from './group/bindGroup.js';
import type { LocalCubemapGroup } from './group/LocalCubemapGroup.js';
import { localCubemapMirrorLevel } from './mirrorLevel.js';
import { correctDirectionNode } from './probeNodes.js';
import { lookupRoughnessNode } from './distanceRoughnessNodes.js';
import { NodeRefraction, pmremAtRoughness, type RefractionLookups } from './refraction/nodeRefraction.js';
import { assertWebGPURevision } from './revision.js';
import { assertShadowsFit } from '../core/material/shadowLights.js';
import { hasMipmaps } from '../core/utils/mipmaps.js';
import { installShadowHook, type NodeShadowHook } from './shadow/shadowNodes.js';

/** The main entry's material options and validation; the README's feature table says what of them the WebGPU entry has. */
export type { LocalCubemapMaterialOptions };

type Kind = 'basic' | 'lambert' | 'phong' | 'physical';

/** What applyLocalCubemap changed, to put back exactly. */
interface Binding {
	probe: LocalCubemap;
	kind: Kind;
	reflections: boolean;
	envNode: Node | null;
	ownEnvNode: boolean;
	/** The refraction's backdrop, when the options have one. */
	refraction: NodeRefraction | null;
	/** The per-light shadow hook, when the options name lights. */
	shadows: NodeShadowHook | null;
	onCapture: () => void;
	onDispose: () => void;
	onMaterialDispose: () => void;
}

type EnvNoded = Material & { envNode: Node | null };

const WHERE = 'applyLocalCubemap (WebGPU)';
const bindings = new WeakMap<Material, Binding>();

export { localCubemapMirrorLevel };

function kindOf( material: Material ): Kind | null {

	// Node materials carry the flags of the material they stand for (setDefaultValues copies them);
	// the plain materials have them of course.
	const m = material as unknown as Record<string, unknown>;
	if ( m.isMeshStandardMaterial === true ) return 'physical'; // MeshPhysicalNodeMaterial too
	if ( m.isMeshPhongMaterial === true ) return 'phong';
	if ( m.isMeshLambertMaterial === true ) return 'lambert';
	if ( m.isMeshBasicMaterial === true ) return 'basic';
	return null;

}

/**
 * The corrected radiance lookup of PBR node materials: the probe's PMREM, sampled along the
 * direction from C to where the (roughness-bent) reflection leaves the box. EnvironmentNode asks
 * this node for radiance and irradiance through its context's getUV; like the WebGL chunk
 * (radiance only), the irradiance lookup along the normal stays as three makes it.
 */
function pbrEnvironmentNode( probe: LocalCubemap, environment: Texture ): Node {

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
				return direction === normalWorld ? direction : correctDirectionNode( probe.nodes, positionWorld, direction );

			},
			getTextureLevel: ( texture: object ) => {

				const level = ( getTextureLevel ? getTextureLevel( texture ) : float( 0 ) ) as Node<'float'>;
				const direction = directions.get( texture );
				// The irradiance lookup (along the normal) keeps its level; the radiance takes HDRP's distance-based roughness.
				return ! direction || direction === normalWorld ? level : lookupRoughnessNode( probe.nodes, probe.distanceRoughnessNode, positionWorld, direction, level );

			},
		} );

	} )() as unknown as Node;

}

/** The probe's cubemap along a corrected direction, at the mirror's level. */
function mirrorLookup( probe: LocalCubemap, direction: Node<'vec3'> ): Node {

	const faceSize = float( ( textureSize( probe.textureNode, int( 0 ) ) as unknown as Node<'ivec2'> ).x );
	return probe.textureNode.sample( direction ).level( localCubemapMirrorLevel( direction, faceSize ) ) as unknown as Node;

}

/** The corrected lookup of Basic, Lambert and Phong node materials: the probe's cubemap along C → exit point, at the mirror's level. */
function basicEnvironmentNode( probe: LocalCubemap ): Node {

	return mirrorLookup( probe, correctDirectionNode( probe.nodes, positionWorld, reflectVector ) );

}

/** What a binding's refraction samples: the probe's corrected lookups (the PMREM once captured). */
function refractionLookups( binding: Binding ): RefractionLookups {

	const probe = binding.probe;
	const environment = probe.environmentTexture;
	return {
		nodes: probe.nodes,
		correct: ( origin, direction ) => correctDirectionNode( probe.nodes, origin, direction ),
		mirror: ( direction ) => ( mirrorLookup( probe, direction ) as unknown as Node<'vec4'> ).rgb as unknown as Node<'vec3'>,
		pmrem: environment ? pmremAtRoughness( environment ) : null,
		reflection: binding.reflections && binding.kind !== 'physical' ? ( basicEnvironmentNode( probe ) as unknown as Node<'vec4'> ).rgb as unknown as Node<'vec3'> : null,
	};

}

function environmentFor( binding: Binding ): Node | null {

	if ( ! binding.reflections ) return null;
	if ( binding.kind !== 'physical' ) return basicEnvironmentNode( binding.probe );
	const environment = binding.probe.environmentTexture;
	return environment ? pbrEnvironmentNode( binding.probe, environment ) : null;

}

/**
 * Gives a node material (MeshBasicNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial,
 * MeshStandardNodeMaterial, MeshPhysicalNodeMaterial) parallax-corrected reflections of a probe
 * of this entry, through `material.envNode`. The plain materials of those kinds work too:
 * WebGPURenderer converts a material at each build, copying its properties, envNode included. The probe's moves are uniforms: no rebuild. A PBR
 * material bound before the probe's first capture gets its envNode at that capture (one build).
 */
export function applyLocalCubemap<T extends Material>( material: T, probe: LocalCubemap | LocalCubemapGroup, options: LocalCubemapMaterialOptions = {} ): T {

	assertWebGPURevision( WHERE );
	if ( ! material || ( material as Material ).isMaterial !== true ) fail( WHERE, `material must be a THREE.Material, got ${describeValue( material )}` );
	const kind = kindOf( material );
	if ( kind === null ) {

		fail( WHERE, `${material.type} cannot be extended; use MeshBasicNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial, MeshStandardNodeMaterial or MeshPhysicalNodeMaterial (from three/webgpu), or the plain materials of those five kinds, which WebGPURenderer converts` );

	}

	const group = isNodeLocalCubemapGroup( probe ) ? probe : null;
	if ( ! group && ( ! probe || ( probe as LocalCubemap ).isNodeLocalCubemap !== true ) ) {

		const webgl = !! probe && ( ( probe as { isLocalCubemap?: boolean } ).isLocalCubemap === true || ( probe as { isLocalCubemapGroup?: boolean } ).isLocalCubemapGroup === true );
		fail( WHERE, webgl ? 'probe is a LocalCubemap or LocalCubemapGroup of the main entry (WebGLRenderer); make it with the one of three-local-cubemap/webgpu' : `probe must be a LocalCubemap or a LocalCubemapGroup, got ${describeValue( probe )}` );

	}

	const resolved = resolveMaterialOptions( WHERE, options );
	const reflections = resolved.reflections;
	if ( group && resolved.shadows.length > 0 ) fail( WHERE, 'option shadows: soft shadows from a group are not in the WebGPU entry yet (see the README\'s feature table); bind one probe, or use the main entry (WebGLRenderer)' );
	if ( ! group ) assertShadowsFit( WHERE, resolved.shadows, kind === 'basic', hasMipmaps( ( probe as LocalCubemap ).shadowTextureNode.value ) );

	// New optics on a refracting binding of the same probe and reflections: uniforms only, no rebuild.
	const bound = bindings.get( material );
	if ( bound && bound.probe === probe && bound.reflections === reflections && bound.refraction && resolved.refraction && ! bound.shadows && resolved.shadows.length === 0 ) {

		bound.refraction.setOptics( resolved.refraction );
		return material;

	}

	removeLocalCubemap( material );
	if ( group ) {

		if ( resolved.refraction ) fail( WHERE, 'option refraction: refraction from a group is not in the WebGPU entry yet (see the README\'s feature table); bind one probe, or use the main entry (WebGLRenderer)' );
		bindGroup( material, group, kind === 'physical', reflections );
		return material;

	}

	const target = material as unknown as EnvNoded;
	const binding: Binding = {
		probe: probe as LocalCubemap,
		kind,
		reflections,
		envNode: target.envNode,
		ownEnvNode: Object.prototype.hasOwnProperty.call( material, 'envNode' ),
		refraction: resolved.refraction ? new NodeRefraction( material, kind === 'physical', reflections, resolved.refraction ) : null,
		shadows: resolved.shadows.length > 0 ? installShadowHook( material, probe as LocalCubemap, resolved.shadows ) : null,
		// The first capture makes the PMREM a PBR material bound before it was waiting for.
		onCapture: () => {

			// Later bakes reuse the PMREM target: its nodes stay valid, no rebuild.
			if ( kind === 'physical' && binding.refraction && ! binding.refraction.applied ) binding.refraction.apply( refractionLookups( binding ) );
			if ( ! reflections || kind !== 'physical' || target.envNode !== binding.envNode ) return;
			const envNode = environmentFor( binding );
			if ( envNode ) {

				target.envNode = envNode;
				material.needsUpdate = true;

			}

		},
		onDispose: () => {

			reportUnbound( probe as LocalCubemap, material );
			removeLocalCubemap( material );

		},
		onMaterialDispose: () => removeLocalCubemap( material ),
	};

	const envNode = environmentFor( binding );
	if ( envNode ) target.envNode = envNode;
	binding.refraction?.apply( refractionLookups( binding ) );
	bindings.set( material, binding );
	probe.addEventListener( 'capture', binding.onCapture );
	probe.addEventListener( 'dispose', binding.onDispose );
	material.addEventListener( 'dispose', binding.onMaterialDispose );
	material.needsUpdate = true;
	return material;

}

/** Undoes applyLocalCubemap() (of a probe or a group): the material's envNode is what it was before. */
export function removeLocalCubemap<T extends Material>( material: T ): T {

	const binding = bindings.get( material );
	if ( ! binding ) {

		unbindGroup( material );
		return material;

	}

	const target = material as unknown as EnvNoded;
	if ( binding.ownEnvNode ) target.envNode = binding.envNode;
	else delete ( target as { envNode?: Node | null } ).envNode;
	binding.refraction?.restore();
	binding.shadows?.restore();
	binding.probe.removeEventListener( 'capture', binding.onCapture );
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
