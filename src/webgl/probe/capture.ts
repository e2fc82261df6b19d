import {
	CubeCamera, PMREMGenerator,
	type Camera, type CubeTexture, type Layers, type Material, type Object3D, type Texture, type Vector3,
	type WebGLCubeRenderTarget, type WebGLRenderer, type WebGLRenderTarget,
} from 'three';
import type { BakeStep, BakeSteps } from '../../core/probe/bakeSteps.js';
import { compileForTarget, type CompilingRenderer } from '../../core/probe/compileForTarget.js';
import { LazyPrefilter } from '../../core/probe/lazyPrefilter.js';
import { createSolidCubeTexture } from '../../core/utils/solidCubeTexture.js';
import { createRendererState, restoreRendererState, saveRendererState } from '../utils/rendererState.js';
import { CoverageCube } from './coverageCube.js';

/** What a bake reads of its probe. */
export interface CaptureSource {
	readonly position: Vector3;
	readonly near: number;
	readonly far: number;
	/** The shadow receivers' texture uniform: swapped for a transparent stand-in during the bake. */
	readonly shadowTexture: { value: Texture | null };
}

/**
 * The capture pipeline of one probe's render target: the cube camera, the feedback stand-ins,
 * the alpha pass, the coverage copy for shadows, the PMREM for roughness, and the re-bake when a
 * lost WebGL context comes back. Owns every GPU resource it makes.
 */
export class ProbeCapture {

	/** The probe's own PMREM (what PBR materials sample), once something asked for it (prefiltered()). */
	// fromCubemap's own type: @types/three 0.170 says WebGLRenderTarget, later releases WebGLCubeRenderTarget.
	pmremTarget: ReturnType<PMREMGenerator[ 'fromCubemap' ]> | null = null;
	private readonly pmrem = new LazyPrefilter<WebGLRenderer>( ( renderer ) => {

		const generator = new PMREMGenerator( renderer );
		this.pmremTarget = generator.fromCubemap( this.target.texture, this.pmremTarget );
		generator.dispose();

	} );
	/** The 8-bit copy of the captured alpha the shadow lookups sample, after the first bake. */
	private coverage: CoverageCube | null = null;
	private cubeCamera: CubeCamera | null = null;
	private feedbackPlaceholder: CubeTexture | null = null;
	private shadowPlaceholder: CubeTexture | null = null;
	private restoreCanvas: HTMLCanvasElement | OffscreenCanvas | null = null;
	private recapture: ( () => void ) | null = null;

	constructor( private readonly target: WebGLCubeRenderTarget, private readonly source: CaptureSource ) {}

	get coverageTexture(): Texture | null {

		return this.coverage ? this.coverage.texture : null;

	}

	/**
	 * One bake, as steps. rgb: the scene rendered as is (radiance). alpha: exact coverage from a
	 * second, colour-masked pass over a cleared alpha of 0; the mipmaps are rebuilt after it. Then
	 * the alpha is copied for the shadows and, once a PBR material uses it, the rgb prefiltered for
	 * roughness. `progressive`: the scene's programs are compiled asynchronously first.
	 */
	bakeSteps( renderer: WebGLRenderer, scene: Object3D, layers: Layers | undefined, progressive: boolean ): BakeSteps {

		const target = this.target;
		const camera = this.cubeCamera ??= new CubeCamera( this.source.near, this.source.far, target );
		camera.position.copy( this.source.position );
		for ( const face of camera.children ) face.layers.mask = layers ? layers.mask : 1;
		camera.updateMatrixWorld( true );

		const swap = this.swapFeedback( scene );
		const steps: BakeStep[] = [
			{ name: 'colour', run: () => camera.update( renderer, scene ) },
			{ name: 'alpha', run: () => captureAlpha( renderer, scene, camera ) },
			{ name: 'coverage', run: () => {

				( this.coverage ??= new CoverageCube( target.width ) ).copy( renderer, target.texture, target.width );
				swap.restore();

			} },
			{ name: 'prefilter', run: () => {

				target.texture.needsPMREMUpdate = true;
				this.pmrem.baked( renderer );

			} },
		];
		if ( progressive ) steps.unshift( { name: 'compile', run: () => compileForTarget( compilingRenderer( renderer ), scene, camera.children[ 0 ] as Camera, target ) } );
		return { steps, abort: () => swap.restore() };

	}

	/**
	 * A material sampling the very cubemap being rendered into is a WebGL feedback loop: those get a
	 * black stand-in of the same kind (same program) until restore(). Shadow receivers sample the
	 * cubemap too: a transparent stand-in leaves them lit meanwhile.
	 */
	private swapFeedback( scene: Object3D ): { restore(): void } {

		const target = this.target;
		const placeholder = this.feedbackPlaceholder ??= createSolidCubeTexture( 255 );
		const swapped: Array<{ envMap: Texture | null }> = [];
		scene.traverse( ( object ) => {

			const material = ( object as { material?: Material | Material[] } ).material;
			if ( ! material ) return;
			for ( const m of Array.isArray( material ) ? material : [ material ] ) {

				const holder = m as unknown as { envMap?: Texture | null };
				if ( holder.envMap === target.texture ) {

					holder.envMap = placeholder;
					swapped.push( holder as { envMap: Texture | null } );

				}

			}

		} );

		const shadowTexture = this.source.shadowTexture;
		shadowTexture.value = this.shadowPlaceholder ??= createSolidCubeTexture( 0 );
		let restored = false;
		return { restore: () => {

			if ( restored ) return;
			restored = true;
			for ( const holder of swapped ) holder.envMap = target.texture;
			shadowTexture.value = this.coverage ? this.coverage.texture : target.texture;

		} };

	}

	/** The PMREM of the last bake, made now if that bake left it out (see LazyPrefilter). */
	prefiltered(): Texture | null {

		this.pmrem.request();
		return this.pmremTarget ? this.pmremTarget.texture : null;

	}

	/** A lost WebGL context takes the cubemap's texels with it: `recapture` bakes again when it comes back. */
	watchContextRestore( renderer: WebGLRenderer, recapture: () => void ): void {

		this.recapture = recapture;
		const canvas = renderer.domElement;
		if ( this.restoreCanvas === canvas ) return;
		this.restoreCanvas?.removeEventListener( 'webglcontextrestored', this.onContextRestored );
		this.restoreCanvas = canvas;
		// three.js listens since the renderer was made, so it has rebuilt its state when this runs.
		canvas.addEventListener( 'webglcontextrestored', this.onContextRestored );

	}

	private readonly onContextRestored = (): void => {

		this.recapture?.();

	};

	/** Frees everything the pipeline made (not the probe's render target). */
	dispose(): void {

		this.restoreCanvas?.removeEventListener( 'webglcontextrestored', this.onContextRestored );
		this.restoreCanvas = null;
		this.recapture = null;
		this.pmremTarget?.dispose();
		this.pmremTarget = null;
		this.pmrem.reset();
		this.feedbackPlaceholder?.dispose();
		this.feedbackPlaceholder = null;
		this.shadowPlaceholder?.dispose();
		this.shadowPlaceholder = null;
		this.coverage?.dispose();
		this.coverage = null;
		this.cubeCamera = null;

	}

}

const _rendererState = createRendererState();


/**
 * The alpha pass: every object's own shader (so map/alphaMap alpha and alphaTest cut-outs count)
 * with only alpha written, over a background cleared to alpha 0. Three's normal blending
 * composites alpha as a + (1 - a)·dst, so stacked panes give 1 - Π(1 - opacity). Shadow maps are
 * kept from the colour pass (their own targets must not be drawn colour-masked). Restores every
 * piece of renderer and scene state it touches.
 */
function captureAlpha( renderer: WebGLRenderer, scene: Object3D, camera: CubeCamera ): void {

	const gl = renderer.getContext();
	const colorBuffer = renderer.state.buffers.color;
	const holder = scene as Object3D & { isScene?: boolean; background?: unknown };
	const background = holder.isScene === true ? holder.background : undefined;
	const state = saveRendererState( renderer, _rendererState );

	try {

		if ( holder.isScene === true ) holder.background = null;
		renderer.setClearColor( state.clearColor, 0 );
		renderer.autoClear = renderer.autoClearColor = renderer.autoClearDepth = true;
		renderer.shadowMap.autoUpdate = false;
		renderer.shadowMap.needsUpdate = false;

		// Materials set the mask to colorWrite each draw; the lock keeps it alpha-only (clears too).
		colorBuffer.setMask( true );
		gl.colorMask( false, false, false, true );
		colorBuffer.setLocked( true );

		camera.update( renderer, scene );

	} finally {

		colorBuffer.setLocked( false );
		colorBuffer.setMask( false ); // two calls: GL and three's cached mask agree again
		colorBuffer.setMask( true );
		if ( holder.isScene === true ) holder.background = background;
		restoreRendererState( renderer, state );

	}

}

/**
 * The renderer as compileForTarget() uses it: compileAsync() where the browser compiles in parallel,
 * else compile() (what compileAsync() would do first anyway, without three's warning that
 * KHR_parallel_shader_compile is missing, as on SwiftShader and some mobile browsers).
 */
function compilingRenderer( renderer: WebGLRenderer ): CompilingRenderer<WebGLRenderTarget> {

	if ( renderer.extensions.has( 'KHR_parallel_shader_compile' ) ) return renderer;
	return {
		getRenderTarget: () => renderer.getRenderTarget(),
		setRenderTarget: ( target ) => renderer.setRenderTarget( target ),
		compileAsync: async ( scene, camera ) => renderer.compile( scene, camera ),
	};

}
