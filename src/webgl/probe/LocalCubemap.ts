import {
	PMREMGenerator, WebGLCubeRenderTarget, type CubeTexture, type Layers, type Material, type Object3D, type Texture, type WebGLRenderer,
} from 'three';
import { LocalCubemapBase, type ProbeRenderTargets } from '../../core/probe/LocalCubemapBase.js';
import type { BakedFile, BakeFormat } from './probeBake.js';
import { faceFileNames, probeJSON, type LocalCubemapJSON, type ParsedProbe } from '../../core/files/probeFile.js';
import { ProbeCapture } from './capture.js';
import type { BakeSteps } from '../../core/probe/bakeSteps.js';
import { cubeFlipX } from '../../core/utils/cubeFlipX.js';
import { maxMipLevel } from '../../core/utils/mipmaps.js';
import { assertKnownKeys, describeValue, fail } from '../../core/utils/validation.js';
import { reasonOf } from '../../core/errors.js';
import type { LocalCubemapShadowUniforms } from '../../core/material/shadowLights.js';
import type { CaptureOptions, LocalCubemapEventMap, ProbeOptions, ProgressiveCaptureOptions } from '../../core/probe/probeOptions.js';

export type { CaptureOptions, LocalCubemapEventMap, ProgressiveCaptureOptions };

/** The probe's options (shared by both entries: `ProbeOptions`). */
export type LocalCubemapOptions = ProbeOptions<CubeTexture | WebGLCubeRenderTarget>;


export interface ToFilesOptions {
	/** Starts every file name (a group's probes: probe0-…). Default ''. */
	prefix?: string;
	/**
	 * How the cube is stored: 'png' (six 8-bit sRGB faces; radiance above 1 clips), 'ktx2' (one
	 * KTX2 cube of linear half floats with the mip chain), or 'auto' (default): KTX2 when any
	 * texel's radiance is above 1, else PNG.
	 */
	format?: BakeFormat;
	/** KTX2: zlib-supercompress each mip level (lossless; the loader inflates it natively). Default true. */
	zlib?: boolean;
	/**
	 * KTX2: mantissa bits kept of the radiance, 1 to 10 (default 10: every half-float bit). 7 rounds
	 * to within 0.4 % and makes the zlib'd files about 2.8× smaller; the coverage stays exact.
	 */
	mantissaBits?: number;
}

export interface LocalCubemapLoadOptions {
	/**
	 * The renderer that makes the probe's own PMREM (what Standard and Physical materials sample, and
	 * what a group's PBR blend needs), when the first of them asks for it. Without it a probe bound alone hands three the
	 * loaded CubeTexture, which three prefilters on first use.
	 */
	renderer?: WebGLRenderer;
}

/**
 * The probe's events (three's EventDispatcher): `capture` after each bake (each bounce), once the
 * cubemap is new (and its PMREM, when anything samples it: a probe no PBR material uses leaves
 * three's GGX prefilter, most of a bake's cost, until environmentTexture is first read);
 * `update` after update() refreshed the uniforms (and when distanceRoughness turns on from 0 or
 * back); `dispose` when dispose() is about to free the GPU memory. Whatever samples the probe
 * listens to these.
 */

export type { LocalCubemapShadowUniforms } from '../../core/material/shadowLights.js';

const WHERE = 'LocalCubemap';

/** The PMREM of a loaded cube, as capture() makes one of a captured cube (what PBR materials sample). */
function prefilter( renderer: WebGLRenderer, texture: CubeTexture ): ReturnType<PMREMGenerator[ 'fromCubemap' ]> {

	const generator = new PMREMGenerator( renderer );
	try {

		return generator.fromCubemap( texture );

	} finally {

		generator.dispose();

	}

}

/** The main entry's cube render targets, as the probe base asks for them. */
const RENDER_TARGETS: ProbeRenderTargets<WebGLCubeRenderTarget> = {
	name: 'WebGLCubeRenderTarget',
	described: 'WebGLCubeRenderTarget',
	// Read structurally: @types/three 0.170 does not declare the flag (three sets it in every release).
	is: ( value ): value is WebGLCubeRenderTarget => !! value
		&& ( value as { isWebGLCubeRenderTarget?: boolean } ).isWebGLCubeRenderTarget === true,
	foreign: () => null,
	create: ( resolution, options ) => new WebGLCubeRenderTarget( resolution, options ),
};

function isWebGLRenderer( value: unknown ): value is WebGLRenderer {

	return !! value && ( value as { isWebGLRenderer?: boolean } ).isWebGLRenderer === true;

}

/**
 * A cubemap baked at a known point C plus a proxy box around the scene: the data every
 * local-cubemap effect reads. Mutate `position`, `box` or `boxMatrix`, then call `update()`:
 * bound materials follow through uniforms, without recompiling. What it shares with the WebGPU
 * entry's probe (options, update(), capture()'s checks, events, dispose()) is LocalCubemapBase.
 */
export class LocalCubemap extends LocalCubemapBase<WebGLCubeRenderTarget, WebGLRenderer> {

	/**
	 * The uniform shadow receivers sample (`localCubemapShadowMap`), alpha = coverage, mipmapped:
	 * after a capture an 8-bit copy of the cubemap's alpha (cheaper to filter than the half-float
	 * cubemap), else the cubemap itself. Shared by every shadowed material; capture() swaps its value for a
	 * transparent stand-in meanwhile (no feedback loop). A ShaderMaterial should use it too.
	 */
	readonly shadowTexture: { value: Texture | null } = { value: null };

	/** The shadow uniforms, ready for a ShaderMaterial (see LocalCubemapShadowUniforms). */
	readonly shadowUniforms: LocalCubemapShadowUniforms;

	protected readonly distanceRoughnessValue = { value: 0 };
	private capturePipeline: ProbeCapture | null = null;
	/** What load() made for the probe (its cube of images, and its PMREM once asked for): the probe's to free. */
	private loaded: { texture: CubeTexture; renderer: WebGLRenderer | null; pmrem: ReturnType<typeof prefilter> | null } | null = null;

	constructor( options: LocalCubemapOptions ) {

		super( WHERE, options, RENDER_TARGETS );

		this.shadowTexture.value = this.texture;
		// eslint-disable-next-line @typescript-eslint/no-this-alias
		const probe = this;
		this.shadowUniforms = {
			localCubemapShadowMap: this.shadowTexture,
			localCubemapShadowMaxLevel: { get value() {

				return maxMipLevel( probe.texture );

			} },
			localCubemapShadowFlipX: { get value() {

				return cubeFlipX( probe.texture );

			} },
		};

	}

	/**
	 * The envMap a material of this type should carry: the PMREM (environmentTexture) for
	 * MeshStandardMaterial and MeshPhysicalMaterial, which prefilter by roughness, else the cubemap.
	 */
	envMapFor( material: Material ): Texture | null {

		const pbr = ( material as { isMeshStandardMaterial?: boolean } ).isMeshStandardMaterial === true;
		return pbr ? this.environmentTexture : this.texture;

	}

	/**
	 * Bakes the cubemap from C (see ProbeCapture.bakeSteps): rgb = radiance, alpha = exact coverage,
	 * then the coverage copy and the PMREM (left out until a PBR material or environmentTexture asks
	 * for it). Dispatches `capture` after each bake. A lost WebGL context takes the texels with it:
	 * the probe bakes again, the same way, when it comes back.
	 */
	override capture( renderer: WebGLRenderer, scene: Object3D, options: CaptureOptions = {} ): this {

		super.capture( renderer, scene, options );
		this.capturePipeline?.watchContextRestore( renderer, () => this.capture( renderer, scene, options ) );
		return this;

	}

	/** capture() spread over the page's tasks (see LocalCubemapBase); a lost context re-bakes it at once, as capture()'s. */
	override async captureAsync( renderer: WebGLRenderer, scene: Object3D, options: ProgressiveCaptureOptions = {} ): Promise<this> {

		await super.captureAsync( renderer, scene, options );
		const { layers, bounces } = options;
		this.capturePipeline?.watchContextRestore( renderer, () => this.capture( renderer, scene, { layers, bounces } ) );
		return this;

	}

	protected assertCaptureRenderer( renderer: WebGLRenderer, target: WebGLCubeRenderTarget ): void {

		if ( ! isWebGLRenderer( renderer ) ) fail( WHERE, `capture() needs a THREE.WebGLRenderer, got ${describeValue( renderer )}` );
		const maxSize = renderer.capabilities.maxCubemapSize;
		if ( target.width > maxSize ) fail( WHERE, `resolution ${target.width} exceeds this GPU's maxCubemapSize ${maxSize}` );

	}

	protected bakeSteps( renderer: WebGLRenderer, scene: Object3D, layers: Layers | undefined, target: WebGLCubeRenderTarget,
		progressive: boolean ): BakeSteps {

		return ( this.capturePipeline ??= new ProbeCapture( target, this ) ).bakeSteps( renderer, scene, layers, progressive );

	}

	protected prefiltered(): Texture | null {

		if ( this.capturePipeline ) return this.capturePipeline.prefiltered();
		const loaded = this.loaded;
		if ( ! loaded?.renderer ) return null;
		loaded.pmrem ??= prefilter( loaded.renderer, loaded.texture );
		return loaded.pmrem.texture;

	}

	/**
	 * The probe as a probe file's JSON (see src/core/files/probeFile.ts): C, box, boxMatrix, influence,
	 * blendDistance, priority, distanceRoughness, the capture settings, and the six face files'
	 * names (`faces`, default px.png … nz.png beside the JSON). Versioned (`version: 1`).
	 * JSON.stringify( probe ) calls it with a key name, hence the array check.
	 */
	toJSON( faces?: readonly string[] | string ): LocalCubemapJSON {

		const names = Array.isArray( faces ) ? faces : faceFileNames();
		const image = ( this.texture.image as Array<{ width?: number }> | undefined )?.[ 0 ];
		return probeJSON( this, image?.width ?? 0, [ ...names ], { captured: this.lastCapture ? { ...this.lastCapture } : null } );

	}

	/**
	 * Bakes the captured probe to files: `probe.json` (toJSON()) and its cube beside it, six PNG
	 * faces (8-bit sRGB radiance, coverage in alpha) or one KTX2 cube (linear half floats, coverage
	 * in alpha, the mip chain) as `options.format` says (default 'auto': KTX2 where radiance goes
	 * above 1, which PNG would clip). Write them side by side and LocalCubemap.load( '…/probe.json' )
	 * restores the probe. A string for `options` is the prefix (as before the formats).
	 */
	async toFiles( renderer: WebGLRenderer, options: ToFilesOptions | string = {} ): Promise<BakedFile[]> {

		const target = this.renderTarget;
		if ( ! target || ! this.capturePipeline ) fail( WHERE, 'toFiles(): the probe has not been captured (call capture() first; a loaded probe is its files already)' );
		if ( ! isWebGLRenderer( renderer ) ) fail( WHERE, `toFiles() needs the THREE.WebGLRenderer that captured the probe, got ${describeValue( renderer )}` );
		// The readback and the writers come with the first bake: an app that never bakes does not carry them.
		const { bakeCube, resolveToFilesOptions } = await import( './probeBake.js' );
		const { prefix = '', format = 'auto', zlib = true, mantissaBits = 10 } = resolveToFilesOptions( WHERE, options );
		const baked = await bakeCube( renderer, target, { format, prefix, zlib, mantissaBits }, WHERE );
		const json = probeJSON( this, target.width, baked.files.map( ( f ) => f.name ), {
			imageFormat: baked.format, levels: baked.format === 'ktx2' ? baked.levels : undefined,
			captured: this.lastCapture ? { ...this.lastCapture } : null, radiance: baked.radiance,
		} );
		return [ { name: `${prefix}probe.json`, data: new Blob( [ JSON.stringify( json, null, '\t' ) ], { type: 'application/json' } ) }, ...baked.files ];

	}

	/**
	 * Restores a baked probe from its file (what toFiles() wrote): its reflections, shadows and
	 * refraction render as the captured probe's did. The probe owns the loaded cube (dispose()
	 * frees it); it cannot capture() (it has no render target). Rejects with an Error naming the
	 * problem (unreachable URL, not a probe file, a bad field, a face missing or of the wrong size).
	 */
	static async load( url: string, options: LocalCubemapLoadOptions = {} ): Promise<LocalCubemap> {

		const where = `LocalCubemap.load(${url})`;
		if ( ! options || typeof options !== 'object' ) fail( where, `options must be an object { renderer }, got ${describeValue( options )}` );
		assertKnownKeys( where, 'options', options, [ 'renderer' ] );
		// The fetch and the parser come with the first load: an app that never loads does not carry them.
		const [ { fetchProbeFile }, { parseProbeJSON } ] = await Promise.all( [ import( './probeFetch.js' ), import( '../../core/files/probeParse.js' ) ] );
		const file = await fetchProbeFile( where, url );
		return LocalCubemap.fromParsed( where, file.url, parseProbeJSON( where, file.json ), options );

	}

	/** @internal A probe from a parsed probe file, its faces resolved against `baseUrl` (LocalCubemapGroup.load uses it). */
	static async fromParsed( where: string, baseUrl: string, parsed: ParsedProbe, options: LocalCubemapLoadOptions ): Promise<LocalCubemap> {

		const renderer = options.renderer;
		if ( renderer !== undefined && ! isWebGLRenderer( renderer ) ) fail( where, `options.renderer must be a THREE.WebGLRenderer, got ${describeValue( renderer )}` );
		const { loadCubeFaces, loadCubeKTX2 } = await import( './probeFetch.js' );
		const texture = parsed.imageFormat === 'ktx2'
			? await loadCubeKTX2( where, baseUrl, parsed.faces[ 0 ], parsed.resolution, parsed.levels )
			: await loadCubeFaces( where, baseUrl, parsed.faces, parsed.resolution );
		let probe: LocalCubemap;
		try {

			probe = new LocalCubemap( {
				position: parsed.position, box: parsed.box, boxMatrix: parsed.boxMatrix, influence: parsed.influence ?? undefined,
				blendDistance: parsed.blendDistance, priority: parsed.priority, near: parsed.near, far: parsed.far, texture,
			} );
			probe.distanceRoughness = parsed.distanceRoughness;

		} catch ( error ) {

			texture.dispose();
			fail( where, reasonOf( error ) );

		}

		probe.loaded = { texture, renderer: renderer ?? null, pmrem: null };
		return probe;

	}

	protected release(): void {

		this.capturePipeline?.dispose();
		this.capturePipeline = null;
		this.loaded?.pmrem?.dispose();
		this.loaded?.texture.dispose();
		this.loaded = null;
		this.shadowTexture.value = this.texture;

	}

}
