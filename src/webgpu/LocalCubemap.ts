import {
	CubeRenderTarget, type CubeTexture, type Layers, type Node, type Object3D, type Texture, type WebGPURenderer,
} from 'three/webgpu';
import { cubeTexture, float, uniform } from 'three/tsl';
import { LocalCubemapBase, type ProbeRenderTargets } from '../core/probe/LocalCubemapBase.js';
import { describeValue, fail } from '../core/utils/validation.js';
import { NodeProbeCapture } from './capture.js';
import { localCubemapProbeNodes, type LocalCubemapProbeNodes } from './probeNodes.js';
import { NodeCoverageCapture } from './shadow/coverageCapture.js';
import { assertWebGPURevision } from './revision.js';
import type { CaptureOptions, LocalCubemapEventMap, ProbeOptions, ProgressiveCaptureOptions } from '../core/probe/probeOptions.js';
import type { BakeSteps } from '../core/probe/bakeSteps.js';

export type { CaptureOptions, LocalCubemapEventMap, ProgressiveCaptureOptions };

/** The probe's options (shared by both entries: `ProbeOptions`). */
export type LocalCubemapOptions = ProbeOptions<CubeTexture | CubeRenderTarget>;



const WHERE = 'LocalCubemap (WebGPU)';

/** WebGPURenderer's cube render targets, as the probe base asks for them. */
const RENDER_TARGETS: ProbeRenderTargets<CubeRenderTarget> = {
	name: 'CubeRenderTarget',
	described: 'CubeRenderTarget (three/webgpu)',
	is: ( value ): value is CubeRenderTarget => !! value && ( value as { isCubeRenderTarget?: boolean } ).isCubeRenderTarget === true,
	foreign: ( value ) => !! value && ( value as { isWebGLCubeRenderTarget?: boolean } ).isWebGLCubeRenderTarget === true
		? 'texture is a WebGLCubeRenderTarget, which WebGPURenderer cannot render into; use a CubeRenderTarget from three/webgpu'
		: null,
	create: ( resolution, options ) => new CubeRenderTarget( resolution, options ),
};

/**
 * The WebGPURenderer twin of the main entry's LocalCubemap: a cubemap baked at C plus a proxy
 * box, the same options, validation and events (one implementation: LocalCubemapBase). Its state
 * reaches node materials as TSL uniform nodes (`nodes`), its cubemap as one shared texture node
 * (`textureNode`): mutate position, box or boxMatrix and call update(), and bound materials follow
 * without a rebuild (but one, when the box turns from world-aligned to oriented or back: an aligned
 * box's lookup has no transform). capture() takes a WebGPURenderer after `await renderer.init()`.
 */
export class LocalCubemap extends LocalCubemapBase<CubeRenderTarget, WebGPURenderer> {

	/** Tells the probes of the two entries apart (the WebGL applyLocalCubemap refuses this one). */
	readonly isNodeLocalCubemap = true;

	/** The uniforms as TSL nodes, shared by every bound material. */
	readonly nodes: LocalCubemapProbeNodes;
	/**
	 * The cubemap as a TSL cube-texture node; materials sample it through `textureNode.sample( dir )`
	 * (a sample follows this node's value, so the capture can swap in a stand-in for all of them).
	 */
	readonly textureNode: ReturnType<typeof cubeTexture>;

	/** distanceRoughness as a uniform node, shared by the bound PBR materials. */
	readonly distanceRoughnessNode = uniform( 0 );

	/**
	 * What soft shadows sample, as a TSL cube-texture node: alpha = coverage seen from C, mipmapped.
	 * The coverage cube capture() bakes, or the alpha of a cubemap made elsewhere when the probe has
	 * nothing to render into.
	 */
	readonly shadowTextureNode: ReturnType<typeof cubeTexture>;
	/** The last mip level of the shadow texture (the visibility's level is clamped to it). */
	readonly shadowMaxLevelNode: Node<'float'>;

	private readonly coverage: NodeCoverageCapture | null;
	private capturePipeline: NodeProbeCapture | null = null;

	constructor( options: LocalCubemapOptions ) {

		assertWebGPURevision( WHERE );
		super( WHERE, options, RENDER_TARGETS );

		this.nodes = localCubemapProbeNodes( this.uniform.value );
		this.textureNode = cubeTexture( this.texture );
		this.coverage = this.renderTarget ? new NodeCoverageCapture( this.renderTarget.width ) : null;
		const shadowTexture = this.coverage ? this.coverage.target.texture : this.texture;
		this.shadowTextureNode = cubeTexture( shadowTexture );
		// A loaded cube's face size may come later: then no clamp but the GPU's own (to the last level).
		const faces = shadowTexture.image as Array<{ width?: number }> | undefined;
		const faceSize = this.renderTarget ? this.renderTarget.width : faces?.[ 0 ]?.width;
		this.shadowMaxLevelNode = float( faceSize ? Math.log2( faceSize ) : 16 ) as Node<'float'>;

	}

	protected get distanceRoughnessValue(): { value: number } {

		return this.distanceRoughnessNode as { value: number };

	}

	protected assertCaptureRenderer( renderer: WebGPURenderer ): void {

		if ( ! renderer || ( renderer as { isWebGPURenderer?: boolean } ).isWebGPURenderer !== true ) {

			const webgl = !! renderer && ( renderer as { isWebGLRenderer?: boolean } ).isWebGLRenderer === true;
			fail( WHERE, webgl ? 'capture() needs a WebGPURenderer (three/webgpu); for WebGLRenderer use the main entry, three-local-cubemap' : `capture() needs a WebGPURenderer, got ${describeValue( renderer )}` );

		}

		if ( ! renderer.hasInitialized() ) fail( WHERE, 'capture(): the WebGPURenderer is not initialised yet; await renderer.init() first' );

	}

	protected bakeSteps( renderer: WebGPURenderer, scene: Object3D, layers: Layers | undefined, target: CubeRenderTarget,
		progressive: boolean ): BakeSteps {

		return ( this.capturePipeline ??= new NodeProbeCapture( target, this, this.coverage ) ).bakeSteps( renderer, scene, layers, progressive );

	}

	protected prefiltered(): Texture | null {

		return this.capturePipeline ? this.capturePipeline.prefiltered() : null;

	}

	protected release(): void {

		this.capturePipeline?.dispose();
		this.capturePipeline = null;
		this.coverage?.dispose();

	}

}
