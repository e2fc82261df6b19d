import {
	Box3, Color, CubeCamera, CubeTexture, HalfFloatType, Layers, LinearMipmapLinearFilter, Matrix4,
	PMREMGenerator, Vector3, WebGLCubeRenderTarget,
	type Material, type Object3D, type Texture, type TextureDataType, type WebGLRenderer,
} from 'three';
import { LocalCubemapUniforms } from './LocalCubemapUniforms.js';
import { createSolidCubeTexture } from '../utils/solidCubeTexture.js';
import { boxContains } from './boxIntersection.js';
import { CoverageCube } from '../shadow/coverageCube.js';
import { assertFiniteVector, assertInvertibleMatrix, assertValidBox, describeValue, fail } from '../utils/validation.js';

export interface LocalCubemapOptions {
	/** C: where the cubemap is (or was) baked, in world space. Must lie inside the box. */
	position: Vector3;
	/** The proxy box: world space, or the space of `boxMatrix` when given. */
	box: Box3;
	/** Box space → world, for an oriented (rotated, moved) box. */
	boxMatrix?: Matrix4;
	/** Face size of the cubemap `capture()` renders. Default 256. */
	resolution?: number;
	/** Texel type of the captured cubemap. Default HalfFloatType (HDR radiance). */
	type?: TextureDataType;
	/** A cubemap made elsewhere: a loaded CubeTexture, or a cube render target (capture() renders into it). */
	texture?: CubeTexture | WebGLCubeRenderTarget;
	/** Capture camera clip planes. Defaults 0.05 and 1000. */
	near?: number;
	far?: number;
}

export interface CaptureOptions {
	/** Which layers the capture sees (e.g. static geometry only). Default: the capture camera's default layer 0. */
	layers?: Layers;
	/**
	 * Bakes this many times in a row, so that PBR surfaces bound to the probe carry the previous
	 * bake's reflections into the next (a second bounce). Default 1.
	 */
	bounces?: number;
}

const WHERE = 'LocalCubemap';

function isCubeRenderTarget( value: unknown ): value is WebGLCubeRenderTarget {

	return !! value && ( value as WebGLCubeRenderTarget ).isWebGLCubeRenderTarget === true;

}

function usesPMREM( material: Material ): boolean {

	return ( material as { isMeshStandardMaterial?: boolean } ).isMeshStandardMaterial === true;

}

/**
 * A cubemap baked at a known point C plus a proxy box around the scene: the data every
 * local-cubemap effect reads. Mutate `position`, `box` or `boxMatrix`, then call `update()`:
 * bound materials follow through uniforms, without recompiling.
 */
export class LocalCubemap {

	readonly isLocalCubemap = true;

	readonly position: Vector3;
	readonly box: Box3;
	readonly boxMatrix: Matrix4;

	/** The struct the shaders read, as a three.js uniform shared by every bound material. */
	readonly uniform: { value: LocalCubemapUniforms };

	readonly near: number;
	readonly far: number;

	private distanceRoughnessAmount = 0;

	/**
	 * Distance-based roughness of PBR reflections (Unity HDRP's, after Frostbite): 0 (default) keeps
	 * the material's roughness; 1 sharpens a rough reflection where it touches what it reflects
	 * (contact), the full roughness far away. A uniform: changing it recompiles nothing.
	 */
	get distanceRoughness(): number {

		return this.distanceRoughnessAmount;

	}

	set distanceRoughness( value: number ) {

		if ( typeof value !== 'number' || ! ( value >= 0 && value <= 1 ) ) fail( WHERE, `distanceRoughness must be a number from 0 to 1, got ${describeValue( value )}` );
		this.distanceRoughnessAmount = value;

	}

	/** @internal Materials bound by applyLocalCubemap(); the probe refreshes their envMap after a capture. */
	readonly materials = new Set<Material>();

	/**
	 * The uniform shadow receivers sample (`localCubemapShadowMap`), alpha = coverage, mipmapped:
	 * after a capture an 8-bit copy of the cubemap's alpha (cheaper to filter than the half-float
	 * cubemap), else the cubemap itself. Shared by every shadowed material; capture() swaps its value for a
	 * transparent stand-in meanwhile (no feedback loop). A ShaderMaterial should use it too.
	 */
	readonly shadowTexture: { value: Texture | null } = { value: null };

	private readonly renderTarget: WebGLCubeRenderTarget | null;
	private readonly ownsRenderTarget: boolean;
	private readonly externalTexture: CubeTexture | null;
	private pmremTarget: WebGLCubeRenderTarget | null = null;
	private cubeCamera: CubeCamera | null = null;
	private lastCapture: { renderer: WebGLRenderer; scene: Object3D; options: CaptureOptions } | null = null;
	private restoreCanvas: HTMLCanvasElement | OffscreenCanvas | null = null;
	private feedbackPlaceholder: CubeTexture | null = null;
	private shadowPlaceholder: CubeTexture | null = null;
	/** The 8-bit copy of the captured alpha that shadowTexture holds after a capture. */
	private coverage: CoverageCube | null = null;

	constructor( options: LocalCubemapOptions ) {

		if ( ! options || typeof options !== 'object' ) fail( WHERE, `options must be an object with position and box, got ${describeValue( options )}` );

		assertFiniteVector( WHERE, 'position', options.position );
		assertValidBox( WHERE, options.box );
		if ( options.boxMatrix !== undefined ) assertInvertibleMatrix( WHERE, 'boxMatrix', options.boxMatrix );

		this.position = options.position.clone();
		this.box = options.box.clone();
		this.boxMatrix = options.boxMatrix ? options.boxMatrix.clone() : new Matrix4();

		this.near = options.near ?? 0.05;
		this.far = options.far ?? 1000;
		if ( ! ( this.near > 0 ) || ! ( this.far > this.near ) || ! Number.isFinite( this.far ) ) {

			fail( WHERE, `near and far must satisfy 0 < near < far < Infinity, got near ${this.near}, far ${this.far}` );

		}

		const texture = options.texture;
		if ( texture !== undefined ) {

			if ( isCubeRenderTarget( texture ) ) {

				this.renderTarget = texture;
				this.ownsRenderTarget = false;
				this.externalTexture = null;

			} else if ( texture && ( texture as CubeTexture ).isCubeTexture === true ) {

				this.renderTarget = null;
				this.ownsRenderTarget = false;
				this.externalTexture = texture as CubeTexture;

			} else {

				fail( WHERE, `texture must be a CubeTexture or a WebGLCubeRenderTarget, got ${describeValue( texture )} (an equirectangular or 2D texture is not a cubemap)` );

			}

		} else {

			const resolution = options.resolution ?? 256;
			if ( ! Number.isInteger( resolution ) || resolution < 1 ) fail( WHERE, `resolution must be a positive integer, got ${resolution}` );
			this.renderTarget = new WebGLCubeRenderTarget( resolution, {
				type: options.type ?? HalfFloatType,
				generateMipmaps: true,
				minFilter: LinearMipmapLinearFilter,
			} );
			this.renderTarget.texture.name = 'LocalCubemap';
			this.ownsRenderTarget = true;
			this.externalTexture = null;

		}

		this.uniform = { value: new LocalCubemapUniforms() };
		this.shadowTexture.value = this.texture;
		this.update();

	}

	/** The cubemap: rgb = radiance, alpha = transparency seen from C. */
	get texture(): CubeTexture {

		return this.externalTexture ?? ( this.renderTarget as WebGLCubeRenderTarget ).texture;

	}

	/**
	 * What PBR materials sample: the probe's own PMREM once captured (roughness picks its mip),
	 * a CubeTexture made elsewhere as is (three.js prefilters it), or null before the first capture.
	 */
	get environmentTexture(): Texture | null {

		if ( this.pmremTarget ) return this.pmremTarget.texture;
		if ( this.externalTexture ) return this.externalTexture;
		return this.renderTarget && ! this.ownsRenderTarget ? this.renderTarget.texture : null;

	}

	/** The envMap a material of this type should carry. */
	envMapFor( material: Material ): Texture | null {

		return usesPMREM( material ) ? this.environmentTexture : this.texture;

	}

	/** Validates the probe's state and refreshes the uniforms. Call after changing position, box or boxMatrix. */
	update(): this {

		assertFiniteVector( WHERE, 'position', this.position );
		assertValidBox( WHERE, this.box );
		assertInvertibleMatrix( WHERE, 'boxMatrix', this.boxMatrix );

		const uniforms = this.uniform.value.updateFrom( this );
		if ( ! boxContains( uniforms, this.position ) ) {

			const p = this.position;
			fail( WHERE, `position (${p.x}, ${p.y}, ${p.z}) lies outside the box: the cubemap must be baked inside it` );

		}

		return this;

	}

	/**
	 * Bakes the cubemap from C. rgb: the scene rendered as is (radiance). alpha: exact coverage from
	 * a second, colour-masked pass over a cleared alpha of 0 (background 0, opaque 1, transparent
	 * objects their opacity, composited "over"); the mipmaps are rebuilt after it. Then the rgb is
	 * prefiltered for PBR roughness.
	 */
	capture( renderer: WebGLRenderer, scene: Object3D, options: CaptureOptions = {} ): this {

		const bounces = options.bounces ?? 1;
		if ( ! Number.isInteger( bounces ) || bounces < 1 || bounces > 8 ) fail( WHERE, `capture(): bounces must be an integer from 1 to 8, got ${describeValue( bounces )}` );
		for ( let bounce = 0; bounce < bounces; bounce ++ ) this.bake( renderer, scene, options );
		this.watchContextRestore( renderer, scene, options );
		return this;

	}

	private bake( renderer: WebGLRenderer, scene: Object3D, options: CaptureOptions ): void {

		const target = this.renderTarget;
		if ( ! target ) fail( WHERE, 'capture(): this probe wraps a CubeTexture made elsewhere and has nothing to render into; give it a resolution or a WebGLCubeRenderTarget instead' );
		if ( ! renderer || ( renderer as unknown as { isWebGLRenderer?: boolean } ).isWebGLRenderer !== true ) fail( WHERE, `capture() needs a THREE.WebGLRenderer, got ${describeValue( renderer )}` );
		if ( ! scene || ( scene as Object3D ).isObject3D !== true ) fail( WHERE, `capture() needs a scene (Object3D), got ${describeValue( scene )}` );
		const maxSize = renderer.capabilities.maxCubemapSize;
		if ( target.width > maxSize ) fail( WHERE, `resolution ${target.width} exceeds this GPU's maxCubemapSize ${maxSize}` );
		this.update();

		const camera = this.cubeCamera ??= new CubeCamera( this.near, this.far, target );
		camera.position.copy( this.position );
		for ( const face of camera.children ) face.layers.mask = options.layers ? options.layers.mask : 1;
		camera.updateMatrixWorld( true );

		// A material sampling the very cubemap being rendered into is a WebGL feedback loop;
		// give those a black stand-in of the same kind (same program) for the capture.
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

		// Shadow receivers sample the cubemap too: a transparent stand-in leaves them lit meanwhile.
		this.shadowTexture.value = this.shadowPlaceholder ??= createSolidCubeTexture( 0 );

		try {

			camera.update( renderer, scene );
			captureAlpha( renderer, scene, camera );
			( this.coverage ??= new CoverageCube( target.width ) ).copy( renderer, target.texture, target.width );

		} finally {

			for ( const holder of swapped ) holder.envMap = target.texture;
			this.shadowTexture.value = this.coverage ? this.coverage.texture : this.texture;

		}

		target.texture.needsPMREMUpdate = true;

		const generator = new PMREMGenerator( renderer );
		this.pmremTarget = generator.fromCubemap( target.texture, this.pmremTarget );
		generator.dispose();

		// PBR materials bound before the first capture had no PMREM to sample yet.
		for ( const material of this.materials ) this.refreshEnvMap( material );

	}

	/** A lost WebGL context takes the cubemap's texels with it: bake again, as last time, when it comes back. */
	private watchContextRestore( renderer: WebGLRenderer, scene: Object3D, options: CaptureOptions ): void {

		this.lastCapture = { renderer, scene, options };
		const canvas = renderer.domElement;
		if ( this.restoreCanvas === canvas ) return;
		this.restoreCanvas?.removeEventListener( 'webglcontextrestored', this.onContextRestored );
		this.restoreCanvas = canvas;
		// three.js listens since the renderer was made, so it has rebuilt its state when this runs.
		canvas.addEventListener( 'webglcontextrestored', this.onContextRestored );

	}

	private readonly onContextRestored = (): void => {

		const last = this.lastCapture;
		if ( last ) this.capture( last.renderer, last.scene, last.options );

	};

	/** @internal Gives a bound material the texture it should sample now. */
	refreshEnvMap( material: Material ): void {

		// A material bound with { reflections: false } and no refraction (shadows only) keeps its own envMap.
		const defines = ( material as unknown as { defines?: Record<string, unknown> } ).defines;
		if ( ! defines || ! ( 'LOCAL_CUBEMAP_REFLECTION' in defines || 'LOCAL_CUBEMAP_REFRACTION' in defines ) ) return;

		const holder = material as unknown as { envMap: Texture | null };
		const envMap = this.envMapFor( material );
		if ( holder.envMap !== envMap ) holder.envMap = envMap;

	}

	/** Frees the GPU memory the probe owns (not a cubemap made elsewhere). */
	dispose(): void {

		this.restoreCanvas?.removeEventListener( 'webglcontextrestored', this.onContextRestored );
		this.restoreCanvas = null;
		this.lastCapture = null;

		if ( this.ownsRenderTarget ) this.renderTarget?.dispose();
		this.pmremTarget?.dispose();
		this.pmremTarget = null;
		this.feedbackPlaceholder?.dispose();
		this.feedbackPlaceholder = null;
		this.shadowPlaceholder?.dispose();
		this.shadowPlaceholder = null;
		this.coverage?.dispose();
		this.coverage = null;
		this.shadowTexture.value = this.texture;
		this.cubeCamera = null;

	}

}

const _clearColor = new Color();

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
	const clearAlpha = renderer.getClearAlpha();
	renderer.getClearColor( _clearColor );
	const { autoClear, autoClearColor, autoClearDepth } = renderer;
	const { autoUpdate: shadowAutoUpdate, needsUpdate: shadowNeedsUpdate } = renderer.shadowMap;

	try {

		if ( holder.isScene === true ) holder.background = null;
		renderer.setClearColor( _clearColor, 0 );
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
		renderer.setClearColor( _clearColor, clearAlpha );
		renderer.autoClear = autoClear;
		renderer.autoClearColor = autoClearColor;
		renderer.autoClearDepth = autoClearDepth;
		renderer.shadowMap.autoUpdate = shadowAutoUpdate;
		renderer.shadowMap.needsUpdate = shadowNeedsUpdate;

	}

}
