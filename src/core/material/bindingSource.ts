import type { Material } from 'three';
import { describeValue, fail } from '../utils/validation.js';

/** The built-in material families a binding extends: Standard and Physical are 'physical' (PBR). */
export type MaterialKind = 'basic' | 'lambert' | 'phong' | 'physical';

/**
 * The family of a material both entries extend, or null. Node materials carry the flags of the
 * material they stand for (setDefaultValues copies them); the plain materials have them of course.
 */
export function materialKindOf( material: Material ): MaterialKind | null {

	const flags = material as unknown as Record<string, unknown>;
	if ( flags.isMeshStandardMaterial === true ) return 'physical'; // MeshPhysicalMaterial too
	if ( flags.isMeshPhongMaterial === true ) return 'phong';
	if ( flags.isMeshLambertMaterial === true ) return 'lambert';
	if ( flags.isMeshBasicMaterial === true ) return 'basic';
	return null;

}

/**
 * The materials the main entry extends, told by three's flags (a MeshNormalMaterial, a
 * ShaderMaterial or a node material is refused at compile time as at run time).
 */
export type LocalCubemapMaterial = Material & ( { readonly isMeshBasicMaterial: boolean } | { readonly isMeshLambertMaterial: boolean }
	| { readonly isMeshPhongMaterial: boolean } | { readonly isMeshStandardMaterial: boolean } );

/** The materials the WebGPU entry extends: the node materials of the five kinds, and the plain ones WebGPURenderer converts. */
export type LocalCubemapNodeMaterial = LocalCubemapMaterial | ( Material & ( { readonly isMeshBasicNodeMaterial: boolean }
	| { readonly isMeshLambertNodeMaterial: boolean } | { readonly isMeshPhongNodeMaterial: boolean }
	| { readonly isMeshStandardNodeMaterial: boolean } ) );

/** The material's family, or the refusal: `which` names the materials the entry can extend. */
export function assertMaterialKind( where: string, material: Material, which: string ): MaterialKind {

	if ( ! material || ( material as Material ).isMaterial !== true ) fail( where, `material must be a THREE.Material, got ${describeValue( material )}` );
	const kind = materialKindOf( material );
	if ( kind === null ) fail( where, `${material.type} cannot be extended; use ${which}` );
	return kind;

}

/** What a binding's probe argument is: a probe or a group, and of which entry. */
export interface BindingSource {
	/** 'webgpu' for three-local-cubemap/webgpu's LocalCubemap and LocalCubemapGroup, 'webgl' for the main entry's. */
	entry: 'webgl' | 'webgpu';
	group: boolean;
}

/**
 * Tells the probes and groups of the two entries apart: both carry isLocalCubemap or
 * isLocalCubemapGroup, the WebGPU ones also isNodeLocalCubemap or isNodeLocalCubemapGroup.
 * null for anything else.
 */
export function bindingSourceOf( value: unknown ): BindingSource | null {

	const flags = value as {
		isLocalCubemap?: boolean; isLocalCubemapGroup?: boolean; isNodeLocalCubemap?: boolean; isNodeLocalCubemapGroup?: boolean;
	} | null;
	if ( ! flags || ( typeof flags !== 'object' && typeof flags !== 'function' ) ) return null;
	const group = flags.isLocalCubemapGroup === true || flags.isNodeLocalCubemapGroup === true;
	if ( ! group && flags.isLocalCubemap !== true && flags.isNodeLocalCubemap !== true ) return null;
	return { entry: flags.isNodeLocalCubemap === true || flags.isNodeLocalCubemapGroup === true ? 'webgpu' : 'webgl', group };

}
