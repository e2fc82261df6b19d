import type { Object3D, Texture, WebGPURenderer } from 'three/webgpu';
import { assertEnvironmentTexture } from '../../core/probe/environmentTexture.js';
import { ProbeGroup } from '../../core/probe/probeGroup.js';
import { resolveCaptureOptions } from '../../core/probe/probeOptions.js';
import type { CaptureOptions, LocalCubemap } from '../LocalCubemap.js';
import { assertWebGPURevision } from '../revision.js';

export interface LocalCubemapGroupOptions {
	/**
	 * What gets the share the probes leave (outside every influence box, in the fade of the
	 * outermost ones): an environment texture (a CubeTexture, an equirectangular texture, a PMREM:
	 * `scene.environment`), sampled along the uncorrected direction as if infinitely far away; or
	 * null (default) for none: that share stays black.
	 */
	fallback?: Texture | null;
	/**
	 * The most probes a material blends per pixel (the compiled maximum, 1 to 8). The group may
	 * hold more; each material takes the first ones, in blend order, whose influence boxes reach its
	 * objects. Default 4.
	 */
	maxProbesPerMaterial?: number;
}

const WHERE = 'LocalCubemapGroup (WebGPU)';

function isNodeProbe( value: unknown ): value is LocalCubemap {

	return !! value && ( value as LocalCubemap ).isNodeLocalCubemap === true;

}

/**
 * The WebGPURenderer twin of the main entry's LocalCubemapGroup: the same options, blend rule
 * (src/core/math/probeWeights.ts), blend order and per-material selection (one shared implementation,
 * src/core/probe/probeGroup.ts), for probes of three-local-cubemap/webgpu. Bind with
 * applyLocalCubemap( material, group ): node materials blend the selected probes' corrected
 * lookups per pixel in TSL (src/webgpu/group/groupNodes.ts).
 */
export class LocalCubemapGroup extends ProbeGroup<LocalCubemap> {

	/** Tells the groups of the two entries apart (each entry's applyLocalCubemap takes its own). */
	readonly isNodeLocalCubemapGroup = true;
	readonly fallback: Texture | null;

	constructor( probes: readonly LocalCubemap[], options: LocalCubemapGroupOptions = {} ) {

		assertWebGPURevision( WHERE );
		super( WHERE, probes, options, isNodeProbe );
		const fallback = options.fallback ?? null;
		if ( fallback !== null ) assertEnvironmentTexture( fallback );
		this.fallback = fallback;

	}

	/**
	 * Bakes every probe, in blend order, `bounces` times round (after `await renderer.init()`): in
	 * the second round each probe sees the others' first bake on the surfaces bound to the group.
	 */
	capture( renderer: WebGPURenderer, scene: Object3D, options: CaptureOptions = {} ): this {

		this.assertUsable( 'capture()' );
		const { layers, bounces } = resolveCaptureOptions( this.where, options );
		for ( let bounce = 0; bounce < bounces; bounce ++ ) {

			for ( const probe of this.order ) probe.capture( renderer, scene, layers ? { layers } : {} );

		}

		return this;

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
