import {
	CubeRenderTarget, EventDispatcher, HalfFloatType, LinearMipmapLinearFilter,
	type Box3, type CubeTexture, type Matrix4, type Node, type Object3D, type Texture,
	type Vector3, type WebGPURenderer,
} from 'three/webgpu';
import { cubeTexture, float, uniform } from 'three/tsl';
import { assertDistanceRoughness } from '../core/math/distanceRoughness.js';
import { LocalCubemapUniforms } from '../core/probe/LocalCubemapUniforms.js';
import {
	GROUP_MEMBER_OPTION_KEYS, PROBE_OPTION_KEYS, checkCaptureMemory, checkGroupMember, resolveCaptureOptions, resolveGroupMember, resolveProbeShape,
	resolveResolution, updateProbeShape,
} from '../core/probe/probeOptions.js';
import { describeValue, fail } from '../core/utils/validation.js';
import { NodeProbeCapture } from './capture.js';
import { localCubemapProbeNodes, type LocalCubemapProbeNodes } from './probeNodes.js';
import { NodeCoverageCapture } from './shadow/coverageCapture.js';
import { assertWebGPURevision } from './revision.js';
import type { CaptureOptions, LocalCubemapEventMap, ProbeOptions } from '../core/probe/probeOptions.js';

export type { CaptureOptions, LocalCubemapEventMap };

/** The probe's options (shared by both entries: `ProbeOptions`). */
export type LocalCubemapOptions = ProbeOptions<CubeTexture | CubeRenderTarget>;



const WHERE = 'LocalCubemap (WebGPU)';
const OPTION_KEYS = [ ...PROBE_OPTION_KEYS, ...GROUP_MEMBER_OPTION_KEYS ] as const;

function isCubeRenderTarget( value: unknown ): value is CubeRenderTarget {

	return !! value && ( value as { isCubeRenderTarget?: boolean } ).isCubeRenderTarget === true;

}

/**
 * The WebGPURenderer twin of the main entry's LocalCubemap: a cubemap baked at C plus a proxy
 * box, the same options, validation and events. Its state reaches node materials as TSL uniform
 * nodes (`nodes`), its cubemap as one shared texture node (`textureNode`): mutate position, box
 * or boxMatrix and call update(), and bound materials follow without a rebuild.
 */
export class LocalCubemap extends EventDispatcher<LocalCubemapEventMap> {

	readonly isLocalCubemap = true;
	/** Tells the probes of the two entries apart (the WebGL applyLocalCubemap refuses this one). */
	readonly isNodeLocalCubemap = true;

	readonly position: Vector3;
	readonly box: Box3;
	readonly boxMatrix: Matrix4;
	readonly near: number;
	readonly far: number;
	/** In a group: where the probe applies (same space as box), or null for the box itself. Call update() after changing it. */
	influence: Box3 | null;
	/** In a group: the width of the fade inside the influence box. Call update() after changing it. */
	blendDistance: number;
	/** In a group: the blend order (higher first). Call update() after changing it. */
	priority: number;

	/** The probe's uniforms (the same class the WebGL entry's shaders read). */
	readonly uniform: { value: LocalCubemapUniforms };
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

	private readonly renderTarget: CubeRenderTarget | null;
	private readonly coverage: NodeCoverageCapture | null;
	private readonly ownsRenderTarget: boolean;
	private readonly externalTexture: CubeTexture | null;
	private capturePipeline: NodeProbeCapture | null = null;
	private memoryChecked = false;

	constructor( options: LocalCubemapOptions ) {

		super();

		assertWebGPURevision( WHERE );
		const shape = resolveProbeShape( WHERE, options, OPTION_KEYS );
		this.position = shape.position;
		this.box = shape.box;
		this.boxMatrix = shape.boxMatrix;
		this.near = shape.near;
		this.far = shape.far;
		const member = resolveGroupMember( WHERE, options );
		this.influence = member.influence;
		this.blendDistance = member.blendDistance;
		this.priority = member.priority;

		const texture = options.texture;
		if ( texture !== undefined ) {

			if ( isCubeRenderTarget( texture ) ) {

				this.renderTarget = texture;
				this.externalTexture = null;

			} else if ( texture && ( texture as CubeTexture ).isCubeTexture === true ) {

				this.renderTarget = null;
				this.externalTexture = texture as CubeTexture;

			} else {

				const webgl = !! texture && ( texture as { isWebGLCubeRenderTarget?: boolean } ).isWebGLCubeRenderTarget === true;
				fail( WHERE, webgl
					? 'texture is a WebGLCubeRenderTarget, which WebGPURenderer cannot render into; use a CubeRenderTarget from three/webgpu'
					: `texture must be a CubeTexture or a CubeRenderTarget (three/webgpu), got ${describeValue( texture )} (an equirectangular or 2D texture is not a cubemap)` );

			}

			this.ownsRenderTarget = false;

		} else {

			const resolution = resolveResolution( WHERE, options.resolution );
			const type = options.type ?? HalfFloatType;
			checkCaptureMemory( WHERE, resolution, type );
			this.memoryChecked = true;
			this.renderTarget = new CubeRenderTarget( resolution, { type, generateMipmaps: true, minFilter: LinearMipmapLinearFilter } );
			this.renderTarget.texture.name = 'LocalCubemap';
			this.ownsRenderTarget = true;
			this.externalTexture = null;

		}

		this.uniform = { value: new LocalCubemapUniforms() };
		this.nodes = localCubemapProbeNodes( this.uniform.value );
		this.textureNode = cubeTexture( this.texture );
		this.coverage = this.renderTarget ? new NodeCoverageCapture( this.renderTarget.width ) : null;
		const shadowTexture = this.coverage ? this.coverage.target.texture : this.texture;
		this.shadowTextureNode = cubeTexture( shadowTexture );
		// A loaded cube's face size may come later: then no clamp but the GPU's own (to the last level).
		const faceSize = this.renderTarget ? this.renderTarget.width : ( shadowTexture.image as Array<{ width?: number }> | undefined )?.[ 0 ]?.width;
		this.shadowMaxLevelNode = float( faceSize ? Math.log2( faceSize ) : 16 ) as unknown as Node<'float'>;
		this.update();

	}

	/**
	 * Distance-based roughness of PBR reflections (Unity HDRP's, after Frostbite), as the main
	 * entry's: 0 (default) keeps the material's roughness; 1 sharpens a rough reflection where it
	 * touches what it reflects. A uniform: changing it rebuilds nothing.
	 */
	get distanceRoughness(): number {

		return this.distanceRoughnessNode.value as number;

	}

	set distanceRoughness( value: number ) {

		assertDistanceRoughness( WHERE, value );
		this.distanceRoughnessNode.value = value;

	}

	/** The cubemap: rgb = radiance. */
	get texture(): CubeTexture {

		return this.externalTexture ?? ( this.renderTarget as CubeRenderTarget ).texture;

	}

	/**
	 * What PBR node materials sample: the probe's own PMREM once captured, a cubemap made
	 * elsewhere as is (three prefilters it), or null before the first capture.
	 */
	get environmentTexture(): Texture | null {

		const pmrem = this.capturePipeline?.pmremTarget;
		if ( pmrem ) return pmrem.texture;
		if ( this.externalTexture ) return this.externalTexture;
		return this.renderTarget && ! this.ownsRenderTarget ? this.renderTarget.texture : null;

	}

	/** Validates the probe's state and refreshes the uniforms. Call after changing position, box, boxMatrix or the group options. */
	update(): this {

		checkGroupMember( WHERE, this );
		updateProbeShape( WHERE, this );
		this.dispatchEvent( { type: 'update' } );
		return this;

	}

	/** Bakes the cubemap from C with a WebGPURenderer (after `await renderer.init()`), then its PMREM. Dispatches `capture` after each bake. */
	capture( renderer: WebGPURenderer, scene: Object3D, options: CaptureOptions = {} ): this {

		const { layers, bounces } = resolveCaptureOptions( WHERE, options );
		const target = this.renderTarget;
		if ( ! target ) fail( WHERE, 'capture(): this probe wraps a CubeTexture made elsewhere and has nothing to render into; give it a resolution or a CubeRenderTarget instead' );
		if ( ! renderer || ( renderer as unknown as { isWebGPURenderer?: boolean } ).isWebGPURenderer !== true ) {

			const webgl = !! renderer && ( renderer as unknown as { isWebGLRenderer?: boolean } ).isWebGLRenderer === true;
			fail( WHERE, webgl ? 'capture() needs a WebGPURenderer (three/webgpu); for WebGLRenderer use the main entry, three-local-cubemap' : `capture() needs a WebGPURenderer, got ${describeValue( renderer )}` );

		}

		if ( ! renderer.hasInitialized() ) fail( WHERE, 'capture(): the WebGPURenderer is not initialised yet; await renderer.init() first' );
		if ( ! scene || ( scene as Object3D ).isObject3D !== true ) fail( WHERE, `capture() needs a scene (Object3D), got ${describeValue( scene )}` );
		if ( ! this.memoryChecked ) {

			checkCaptureMemory( WHERE, target.width, target.texture.type );
			this.memoryChecked = true;

		}

		this.update();

		const pipeline = this.capturePipeline ??= new NodeProbeCapture( target, this, this.coverage );
		for ( let bounce = 0; bounce < bounces; bounce ++ ) {

			pipeline.bake( renderer, scene, layers );
			this.dispatchEvent( { type: 'capture' } );

		}

		return this;

	}

	/** Frees the GPU memory the probe owns (not a cubemap made elsewhere). Dispatches `dispose` first: bound materials are unbound then. */
	dispose(): void {

		this.dispatchEvent( { type: 'dispose' } );
		if ( this.ownsRenderTarget ) this.renderTarget?.dispose();
		this.capturePipeline?.dispose();
		this.capturePipeline = null;
		this.coverage?.dispose();

	}

}
