import {
	Color, CubeCamera, CubeRenderTarget, PMREMGenerator, Scene,
	type Camera, type CubeTexture, type Layers, type Object3D, type Texture, type Vector3, type WebGPURenderer,
} from 'three/webgpu';
import type { BakeStep, BakeSteps } from '../core/probe/bakeSteps.js';
import { compileForTarget, type CompilingRenderer } from '../core/probe/compileForTarget.js';
import { LazyPrefilter } from '../core/probe/lazyPrefilter.js';
import type { NodeCoverageCapture } from './shadow/coverageCapture.js';

/** What a bake reads of its probe. */
export interface NodeCaptureSource {
	readonly position: Vector3;
	readonly near: number;
	readonly far: number;
	/** The cube-texture node every bound material samples through: swapped for a stand-in during the bake. */
	readonly textureNode: { value: Texture };
}

/**
 * The capture pipeline of one probe on WebGPURenderer: the cube camera, the feedback stand-in, and
 * the probe's own PMREM for PBR node materials, after the soft shadows' coverage pass (`coverage`,
 * the probe's: first, so receivers sample this bake's coverage in the colour pass). Owns what it makes
 * but the coverage cube.
 */
export class NodeProbeCapture {

	/** The probe's own PMREM (what PBR node materials sample), once something asked for it (prefiltered()). */
	pmremTarget: CubeRenderTarget | null = null;
	private readonly pmrem = new LazyPrefilter<WebGPURenderer>( ( renderer ) => {

		const generator = new PMREMGenerator( renderer );
		this.pmremTarget = generator.fromCubemap( this.target.texture, this.pmremTarget );
		generator.dispose();

	} );
	private cubeCamera: CubeCamera | null = null;
	private placeholder: CubeRenderTarget | null = null;
	private renderer: WebGPURenderer | null = null;

	constructor( private readonly target: CubeRenderTarget, private readonly source: NodeCaptureSource,
		private readonly coverage: NodeCoverageCapture | null = null ) {

		// Every bake prefilters at once here: node materials ask for the PMREM while WebGPURenderer
		// builds them, inside a render, where a prefilter of its own would break the render in progress.
		this.pmrem.request();

	}

	/** One bake, as steps: the coverage pass, the six faces (mipmaps rebuilt by the renderer after the last), the PMREM if it is in use. */
	bakeSteps( renderer: WebGPURenderer, scene: Object3D, layers: Layers | undefined, progressive: boolean ): BakeSteps {

		// Another renderer (a new one after a lost device): the stand-in was cleared by the old one.
		if ( this.renderer !== renderer ) {

			this.placeholder?.dispose();
			this.placeholder = null;
			this.renderer = renderer;

		}

		const target = this.target;
		const camera = this.cubeCamera ??= new CubeCamera( this.source.near, this.source.far, target as never );
		camera.position.copy( this.source.position );
		for ( const face of camera.children ) face.layers.mask = layers ? layers.mask : 1;
		camera.updateMatrixWorld( true );

		const steps: BakeStep[] = [
			{ name: 'colour', run: () => this.renderFaces( renderer, scene, camera ) },
			{ name: 'prefilter', run: () => this.pmrem.baked( renderer ) },
		];
		const coverage = this.coverage;
		if ( coverage ) steps.unshift( { name: 'coverage', run: () => coverage.bake( renderer, scene, this.source, layers ) } );
		// @types/three's WebGPURenderer.setRenderTarget takes a RenderTarget, which CubeRenderTarget is at run time.
		if ( progressive ) steps.unshift( { name: 'compile', run: () => compileForTarget( renderer as unknown as CompilingRenderer<CubeRenderTarget>, scene, camera.children[ 0 ] as Camera, target ) } );
		return { steps, abort: () => {} };

	}

	/**
	 * The six faces. Materials sampling the cubemap being rendered into would be a feedback loop:
	 * they sample a black stand-in meanwhile. It matches the cubemap in what the shader depends on
	 * (the render-target flag picks the x flip, type and filters are in the node's cache key), so no
	 * material is built differently for the capture.
	 */
	private renderFaces( renderer: WebGPURenderer, scene: Object3D, camera: CubeCamera ): void {

		const placeholder = this.placeholder ??= createPlaceholder( renderer, this.target.texture );
		const textureNode = this.source.textureNode;
		const sampled = textureNode.value;
		textureNode.value = placeholder.texture;

		try {

			camera.update( renderer as never, scene );

		} finally {

			textureNode.value = sampled;

		}

	}

	/** The PMREM of the last bake, made now if that bake left it out (see LazyPrefilter). */
	prefiltered(): Texture | null {

		this.pmrem.request();
		return this.pmremTarget ? this.pmremTarget.texture : null;

	}

	/** Frees everything the pipeline made (not the probe's render target). */
	dispose(): void {

		for ( const target of [ this.pmremTarget, this.placeholder ] ) target?.dispose();
		this.pmremTarget = this.placeholder = null;
		this.pmrem.reset();
		this.cubeCamera = null;
		this.renderer = null;

	}

}

/**
 * A 1×1 cube render target like `texture` (its render-target flag, type and filters), cleared to
 * opaque black once: being rendered into, three frees it on dispose() (a render-target texture
 * never rendered into is not tracked for disposal).
 */
function createPlaceholder( renderer: WebGPURenderer, texture: CubeTexture ): CubeRenderTarget {

	const placeholder = new CubeRenderTarget( 1, { type: texture.type, minFilter: texture.minFilter, magFilter: texture.magFilter,
		generateMipmaps: false, depthBuffer: false } );
	placeholder.texture.name = 'LocalCubemap capture stand-in';
	const clearColor = renderer.getClearColor( new Color() );
	const clearAlpha = renderer.getClearAlpha();
	renderer.setClearColor( 0x000000, 1 );
	try {

		new CubeCamera( 0.1, 1, placeholder as never ).update( renderer as never, new Scene() );

	} finally {

		renderer.setClearColor( clearColor, clearAlpha );

	}

	return placeholder;

}

