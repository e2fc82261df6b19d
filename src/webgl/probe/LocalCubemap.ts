import {
	EventDispatcher, HalfFloatType, LinearMipmapLinearFilter, WebGLCubeRenderTarget,
	type Box3, type CubeTexture, type Matrix4, type Material, type Object3D, type Texture,
	type Vector3, type WebGLRenderer,
} from 'three';
import { LocalCubemapUniforms } from '../../core/probe/LocalCubemapUniforms.js';
import { BAKE_FORMATS, bakeCube, type BakedFile, type BakeFormat } from './probeBake.js';
import { fetchProbeFile, loadCubeFaces, loadCubeKTX2, prefilter } from './probeFetch.js';
import { faceFileNames, parseProbeJSON, probeJSON, type LocalCubemapJSON, type ParsedProbe } from '../../core/files/probeFile.js';
import { ProbeCapture } from './capture.js';
import { GROUP_MEMBER_OPTION_KEYS, PROBE_OPTION_KEYS, checkCaptureMemory, checkGroupMember, resolveCaptureOptions, resolveGroupMember, resolveProbeShape, resolveResolution, updateProbeShape } from '../../core/probe/probeOptions.js';
import { assertDistanceRoughness } from '../../core/math/distanceRoughness.js';
import { cubeFlipX } from '../../core/utils/cubeFlipX.js';
import { maxMipLevel } from '../../core/utils/mipmaps.js';
import { assertKnownKeys, describeValue, fail } from '../../core/utils/validation.js';
import { reasonOf } from '../../core/errors.js';
import type { LocalCubemapShadowUniforms } from '../../core/material/shadowLights.js';
import type { CaptureOptions, LocalCubemapEventMap, ProbeOptions } from '../../core/probe/probeOptions.js';

export type { CaptureOptions, LocalCubemapEventMap };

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
	 * Makes the probe's PMREM at once, as capture() does (what Standard and Physical materials
	 * sample, and what a group's PBR blend needs). Without it a probe bound alone hands three the
	 * loaded CubeTexture, which three prefilters on first use.
	 */
	renderer?: WebGLRenderer;
}

/**
 * The probe's events (three's EventDispatcher): `capture` after each bake (each bounce), once the
 * cubemap and its PMREM are new; `update` after update() refreshed the uniforms; `dispose` when
 * dispose() is about to free the GPU memory. Whatever samples the probe listens to these.
 */

export type { LocalCubemapShadowUniforms } from '../../core/material/shadowLights.js';

const WHERE = 'LocalCubemap';
const OPTION_KEYS = [ ...PROBE_OPTION_KEYS, ...GROUP_MEMBER_OPTION_KEYS ] as const;

/** toFiles()' options checked (a string is the prefix). */
export function resolveToFilesOptions( where: string, options: ToFilesOptions | string ): ToFilesOptions {

	const resolved = typeof options === 'string' ? { prefix: options } : options;
	if ( ! resolved || typeof resolved !== 'object' ) fail( where, `toFiles() options must be an object { prefix, format, zlib, mantissaBits }, got ${describeValue( options )}` );
	assertKnownKeys( where, 'toFiles() options', resolved, [ 'prefix', 'format', 'zlib', 'mantissaBits' ] );
	if ( resolved.prefix !== undefined && typeof resolved.prefix !== 'string' ) fail( where, `toFiles(): prefix must be a string, got ${describeValue( resolved.prefix )}` );
	if ( resolved.format !== undefined && ! BAKE_FORMATS.includes( resolved.format ) ) fail( where, `toFiles(): format must be 'auto', 'png' or 'ktx2', got ${describeValue( resolved.format )}` );
	if ( resolved.zlib !== undefined && typeof resolved.zlib !== 'boolean' ) fail( where, `toFiles(): zlib must be a boolean, got ${describeValue( resolved.zlib )}` );
	const bits = resolved.mantissaBits;
	if ( bits !== undefined && ! ( Number.isInteger( bits ) && bits >= 1 && bits <= 10 ) ) fail( where, `toFiles(): mantissaBits must be an integer from 1 to 10 (a half float has 10), got ${describeValue( bits )}` );
	return resolved;

}

function isCubeRenderTarget( value: unknown ): value is WebGLCubeRenderTarget {

	// Read structurally: @types/three 0.170 does not declare the flag (three sets it in every release).
	return !! value && ( value as { isWebGLCubeRenderTarget?: boolean } ).isWebGLCubeRenderTarget === true;

}

/**
 * A cubemap baked at a known point C plus a proxy box around the scene: the data every
 * local-cubemap effect reads. Mutate `position`, `box` or `boxMatrix`, then call `update()`:
 * bound materials follow through uniforms, without recompiling.
 */
export class LocalCubemap extends EventDispatcher<LocalCubemapEventMap> {

	readonly isLocalCubemap = true;

	readonly position: Vector3;
	readonly box: Box3;
	readonly boxMatrix: Matrix4;
	/** In a group: where the probe applies (same space as box), or null for the box itself. Call update() after changing it. */
	influence: Box3 | null;
	/** In a group: the width of the fade inside the influence box. Call update() after changing it. */
	blendDistance: number;
	/** In a group: the blend order (higher first). Call update() after changing it. */
	priority: number;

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

		assertDistanceRoughness( WHERE, value );
		this.distanceRoughnessAmount = value;

	}

	/**
	 * The uniform shadow receivers sample (`localCubemapShadowMap`), alpha = coverage, mipmapped:
	 * after a capture an 8-bit copy of the cubemap's alpha (cheaper to filter than the half-float
	 * cubemap), else the cubemap itself. Shared by every shadowed material; capture() swaps its value for a
	 * transparent stand-in meanwhile (no feedback loop). A ShaderMaterial should use it too.
	 */
	readonly shadowTexture: { value: Texture | null } = { value: null };

	/** The shadow uniforms, ready for a ShaderMaterial (see LocalCubemapShadowUniforms). */
	readonly shadowUniforms: LocalCubemapShadowUniforms;

	private readonly renderTarget: WebGLCubeRenderTarget | null;
	private readonly ownsRenderTarget: boolean;
	private readonly externalTexture: CubeTexture | null;
	private capturePipeline: ProbeCapture | null = null;
	private memoryChecked = false;
	/** What load() made for the probe (its cube of images and PMREM): the probe's to free. */
	private loaded: { texture: CubeTexture; pmrem: ReturnType<typeof prefilter> | null } | null = null;
	/** The settings of the last capture(), written by toJSON(). */
	private lastCapture: { layers: number; bounces: number } | null = null;

	constructor( options: LocalCubemapOptions ) {

		super();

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

			const resolution = resolveResolution( WHERE, options.resolution );
			const type = options.type ?? HalfFloatType;
			checkCaptureMemory( WHERE, resolution, type );
			this.memoryChecked = true;
			this.renderTarget = new WebGLCubeRenderTarget( resolution, {
				type,
				generateMipmaps: true,
				minFilter: LinearMipmapLinearFilter,
			} );
			this.renderTarget.texture.name = 'LocalCubemap';
			this.ownsRenderTarget = true;
			this.externalTexture = null;

		}

		this.uniform = { value: new LocalCubemapUniforms() };
		this.shadowTexture.value = this.texture;
		// eslint-disable-next-line @typescript-eslint/no-this-alias
		const probe = this;
		this.shadowUniforms = {
			localCubemapShadowMap: this.shadowTexture,
			localCubemapShadowMaxLevel: { get value() { return maxMipLevel( probe.texture ); } },
			localCubemapShadowFlipX: { get value() { return cubeFlipX( probe.texture ); } },
		};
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

		const pmrem = this.capturePipeline?.pmremTarget ?? this.loaded?.pmrem;
		if ( pmrem ) return pmrem.texture;
		if ( this.externalTexture ) return this.externalTexture;
		return this.renderTarget && ! this.ownsRenderTarget ? this.renderTarget.texture : null;

	}

	/**
	 * The envMap a material of this type should carry: the PMREM (environmentTexture) for
	 * MeshStandardMaterial and MeshPhysicalMaterial, which prefilter by roughness, else the cubemap.
	 */
	envMapFor( material: Material ): Texture | null {

		const pbr = ( material as { isMeshStandardMaterial?: boolean } ).isMeshStandardMaterial === true;
		return pbr ? this.environmentTexture : this.texture;

	}

	/** Validates the probe's state and refreshes the uniforms. Call after changing position, box or boxMatrix. */
	update(): this {

		checkGroupMember( WHERE, this );
		updateProbeShape( WHERE, this );
		// Bound materials follow through the shared uniforms; a box turned from world-aligned to
		// oriented (or back) also switches their shader path (they listen: one recompile).
		this.dispatchEvent( { type: 'update' } );
		return this;

	}

	/**
	 * Bakes the cubemap from C (see ProbeCapture.bake): rgb = radiance, alpha = exact coverage,
	 * then the coverage copy and the PMREM. Dispatches `capture` after each bake.
	 */
	capture( renderer: WebGLRenderer, scene: Object3D, options: CaptureOptions = {} ): this {

		const { layers, bounces } = resolveCaptureOptions( WHERE, options );

		const target = this.renderTarget;
		if ( ! target ) fail( WHERE, 'capture(): this probe wraps a CubeTexture made elsewhere and has nothing to render into; give it a resolution or a WebGLCubeRenderTarget instead' );
		if ( ! renderer || ( renderer as unknown as { isWebGLRenderer?: boolean } ).isWebGLRenderer !== true ) fail( WHERE, `capture() needs a THREE.WebGLRenderer, got ${describeValue( renderer )}` );
		if ( ! scene || ( scene as Object3D ).isObject3D !== true ) fail( WHERE, `capture() needs a scene (Object3D), got ${describeValue( scene )}` );
		const maxSize = renderer.capabilities.maxCubemapSize;
		if ( target.width > maxSize ) fail( WHERE, `resolution ${target.width} exceeds this GPU's maxCubemapSize ${maxSize}` );
		if ( ! this.memoryChecked ) {

			checkCaptureMemory( WHERE, target.width, target.texture.type );
			this.memoryChecked = true;

		}

		this.update();

		const pipeline = this.capturePipeline ??= new ProbeCapture( target, this );
		for ( let bounce = 0; bounce < bounces; bounce ++ ) {

			pipeline.bake( renderer, scene, layers );
			// PBR materials bound before the first capture had no PMREM to sample yet; a second
			// bounce must see the first one's reflections.
			this.dispatchEvent( { type: 'capture' } );

		}

		pipeline.watchContextRestore( renderer, () => this.capture( renderer, scene, options ) );
		this.lastCapture = { layers: layers ? layers.mask : 1, bounces };
		return this;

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
		if ( ! renderer || ( renderer as unknown as { isWebGLRenderer?: boolean } ).isWebGLRenderer !== true ) fail( WHERE, `toFiles() needs the THREE.WebGLRenderer that captured the probe, got ${describeValue( renderer )}` );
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
		const file = await fetchProbeFile( where, url );
		return LocalCubemap.fromParsed( where, file.url, parseProbeJSON( where, file.json ), options );

	}

	/** @internal A probe from a parsed probe file, its faces resolved against `baseUrl` (LocalCubemapGroup.load uses it). */
	static async fromParsed( where: string, baseUrl: string, parsed: ParsedProbe, options: LocalCubemapLoadOptions ): Promise<LocalCubemap> {

		const renderer = options.renderer;
		if ( renderer !== undefined && ( renderer as unknown as { isWebGLRenderer?: boolean } ).isWebGLRenderer !== true ) fail( where, `options.renderer must be a THREE.WebGLRenderer, got ${describeValue( renderer )}` );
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

		probe.loaded = { texture, pmrem: renderer ? prefilter( renderer, texture ) : null };
		return probe;

	}

	/**
	 * Frees the GPU memory the probe owns (not a cubemap made elsewhere). Dispatches `dispose`
	 * first: materials still bound are unbound then (see applyLocalCubemap).
	 */
	dispose(): void {

		this.dispatchEvent( { type: 'dispose' } );

		if ( this.ownsRenderTarget ) this.renderTarget?.dispose();
		this.capturePipeline?.dispose();
		this.capturePipeline = null;
		this.loaded?.pmrem?.dispose();
		this.loaded?.texture.dispose();
		this.loaded = null;
		this.shadowTexture.value = this.texture;

	}

}
