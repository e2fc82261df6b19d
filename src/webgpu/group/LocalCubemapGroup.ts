import type { Material, Texture, WebGPURenderer } from 'three/webgpu';
import { ProbeGroup, type ProbeGroupOptions } from '../../core/probe/probeGroup.js';
import type { LocalCubemap } from '../LocalCubemap.js';
import { assertWebGPURevision } from '../revision.js';
import { assertGroupBindable, bindGroup } from './bindGroup.js';
import type { ResolvedMaterialOptions } from '../../core/material/materialOptions.js';

/** The group's options (shared by both entries: `ProbeGroupOptions`). */
export type LocalCubemapGroupOptions = ProbeGroupOptions;

const WHERE = 'LocalCubemapGroup (WebGPU)';

function isNodeProbe( value: unknown ): value is LocalCubemap {

	return !! value && ( value as LocalCubemap ).isNodeLocalCubemap === true;

}

/**
 * The WebGPURenderer twin of the main entry's LocalCubemapGroup: the same options, blend rule
 * (src/core/math/probeWeights.ts), blend order and per-material selection (one shared implementation,
 * src/core/probe/probeGroup.ts), for probes of three-local-cubemap/webgpu. Bind with
 * applyLocalCubemap( material, group ): node materials blend the selected probes' corrected
 * lookups per pixel in TSL (src/webgpu/group/groupNodes.ts). capture() takes a WebGPURenderer
 * after `await renderer.init()`.
 */
export class LocalCubemapGroup extends ProbeGroup<LocalCubemap, WebGPURenderer> {

	/** Tells the groups of the two entries apart (each entry's applyLocalCubemap takes its own). */
	readonly isNodeLocalCubemapGroup = true;

	constructor( probes: readonly LocalCubemap[], options: LocalCubemapGroupOptions = {} ) {

		assertWebGPURevision( WHERE );
		super( WHERE, probes, options, isNodeProbe );

	}

	/** @internal What applyLocalCubemap( material, group, options ) refuses of a group (see assertGroupBindable), checked while planning. */
	assertBindable( options: ResolvedMaterialOptions ): void {

		assertGroupBindable( this, options );

	}

	/**
	 * @internal applyLocalCubemap( material, group ) once planned (see bindGroup): here rather than
	 * in the binding, so that a bundle carries the group's blend nodes only with the group.
	 */
	bindMaterial( material: Material, pbr: boolean, reflections: boolean ): void {

		bindGroup( material, this, pbr, reflections );

	}

	/** @internal The fallback as it is: node materials sample it through three's own PMREM node. */
	fallbackMap(): Texture | null {

		return this.fallback;

	}

	/**
	 * @internal Unused in this entry (the slots' cube nodes follow each probe's textureNode, which
	 * its capture swaps for a stand-in); the front probe's cubemap, to satisfy the slots' contract.
	 */
	get feedbackPlaceholder(): Texture {

		return this.order[ 0 ]?.texture as Texture;

	}

}
