import {
	EventDispatcher, HalfFloatType, LinearMipmapLinearFilter,
	type Box3, type CubeTexture, type Layers, type Matrix4, type MinificationTextureFilter,
	type Object3D, type Texture, type TextureDataType, type Vector3,
} from 'three';
import { assertDistanceRoughness } from '../math/distanceRoughness.js';
import { LocalCubemapUniforms } from './LocalCubemapUniforms.js';
import { dispatchDispose } from './disposeWarning.js';
import {
	GROUP_MEMBER_OPTION_KEYS, PROBE_OPTION_KEYS, checkCaptureMemory, checkGroupMember, resolveCaptureOptions, resolveGroupMember,
	resolveProbeShape, resolveProgressiveCaptureOptions, resolveResolution, updateProbeShape,
	type CaptureOptions, type LocalCubemapEventMap, type ProbeOptions, type ProgressiveCaptureOptions,
} from './probeOptions.js';
import { runBakeSteps, yieldToPage, type BakeSteps } from './bakeSteps.js';
import { describeValue, fail } from '../utils/validation.js';
import { warnOnce } from '../warnings.js';

/**
 * capture( …, { layers } ) with layers no drawn object of the scene is on bakes an empty cubemap
 * (transparent black: black reflections, no shadow): it warns, once per probe and mask.
 */
function warnIfNothingOn( probe: object, where: string, scene: Object3D, layers: Layers ): void {

	let found = false;
	scene.traverseVisible( ( object ) => {

		if ( ! found && ( object as { material?: unknown } ).material !== undefined && object.layers.test( layers ) ) found = true;

	} );
	if ( found ) return;
	const on = [ ...Array( 32 ).keys() ].filter( ( layer ) => ( layers.mask >>> layer ) & 1 );
	const background = ( scene as { background?: unknown } ).background;
	warnOnce( probe, `layers ${layers.mask}`, where, 'capture(): no visible object of the scene is on the capture\'s layers (mask ' +
		`${layers.mask}: ${on.length === 0 ? 'no layer' : `layer${on.length > 1 ? 's' : ''} ${on.join( ', ' )}`}); the cubemap ` +
		`${background ? 'holds the background only' : 'is empty (transparent black: black reflections, no shadow)'}. Enable those ` +
		'layers on the objects to capture ( object.layers.enable( n ) ), or capture without the layers option' );

}

/** A renderer's cube render target, as far as the probe uses it. */
export interface ProbeRenderTarget {
	readonly width: number;
	readonly texture: CubeTexture;
	dispose(): void;
}

/** How a probe that makes its own cubemap asks for its render target. */
export interface ProbeRenderTargetOptions {
	type: TextureDataType;
	generateMipmaps: boolean;
	minFilter: MinificationTextureFilter;
}

/** What a front-end tells the probe base of its renderer's cube render targets. */
export interface ProbeRenderTargets<Target extends ProbeRenderTarget> {
	/** The class a capture renders into, as the messages name it (`… or a CubeRenderTarget instead`). */
	readonly name: string;
	/** The same, with where it comes from, as the texture option's message names it. */
	readonly described: string;
	/** Whether a texture option is this renderer's cube render target. */
	is( value: unknown ): value is Target;
	/** Why a cube render target of the other renderer is refused, or null when `value` is none. */
	foreign( value: unknown ): string | null;
	create( resolution: number, options: ProbeRenderTargetOptions ): Target;
}

/** The options every probe knows: its shape, its texture, its place in a group. */
const OPTION_KEYS = [ ...PROBE_OPTION_KEYS, ...GROUP_MEMBER_OPTION_KEYS ] as const;

interface ProbeTexture<Target> {
	renderTarget: Target | null;
	externalTexture: CubeTexture | null;
	ownsRenderTarget: boolean;
}

/**
 * The probe's cubemap from its options: a cubemap made elsewhere (a CubeTexture, or a render target
 * of this renderer capture() renders into), or a render target of its own, refused before it is
 * made when its capture would need too much GPU memory.
 */
function resolveTexture<Target extends ProbeRenderTarget>( where: string, options: ProbeOptions<unknown>,
	targets: ProbeRenderTargets<Target> ): ProbeTexture<Target> {

	const texture = options.texture;
	if ( texture === undefined ) {

		const resolution = resolveResolution( where, options.resolution );
		const type = options.type ?? HalfFloatType;
		checkCaptureMemory( where, resolution, type );
		const renderTarget = targets.create( resolution, { type, generateMipmaps: true, minFilter: LinearMipmapLinearFilter } );
		renderTarget.texture.name = 'LocalCubemap';
		return { renderTarget, externalTexture: null, ownsRenderTarget: true };

	}

	if ( targets.is( texture ) ) return { renderTarget: texture, externalTexture: null, ownsRenderTarget: false };
	if ( texture && ( texture as CubeTexture ).isCubeTexture === true ) return { renderTarget: null,
		externalTexture: texture as CubeTexture, ownsRenderTarget: false };
	fail( where, targets.foreign( texture )
		?? `texture must be a CubeTexture or a ${targets.described}, got ${describeValue( texture )} (an equirectangular or 2D texture is not a cubemap)` );

}

/**
 * What the probes of both entries share (the main entry's LocalCubemap and the one of
 * three-local-cubemap/webgpu): the options and their validation, the cubemap (one of its own or one
 * made elsewhere), the uniforms, update(), capture()'s checks and bounce loop, the events and
 * dispose(). A front-end supplies its renderer's check, the bake of one pass, the render target,
 * and what its materials sample (uniforms or nodes).
 *
 * Disposing a probe with materials still bound unbinds them and warns once for the probe (see
 * src/core/probe/disposeWarning.ts).
 */
export abstract class LocalCubemapBase<Target extends ProbeRenderTarget, Renderer> extends EventDispatcher<LocalCubemapEventMap> {

	readonly isLocalCubemap = true;

	/** C: where the cubemap is baked, world space. Call update() after changing it. */
	readonly position: Vector3;
	/** The proxy box, world space or the space of boxMatrix. Call update() after changing it. */
	readonly box: Box3;
	/** Box space → world. Call update() after changing it. */
	readonly boxMatrix: Matrix4;
	/** The capture camera's clip planes. */
	readonly near: number;
	readonly far: number;
	/** In a group: where the probe applies (same space as box), or null for the box itself. Call update() after changing it. */
	influence: Box3 | null;
	/** In a group: the width of the fade inside the influence box. Call update() after changing it. */
	blendDistance: number;
	/** In a group: the blend order (higher first). Call update() after changing it. */
	priority: number;

	/** The struct both entries' shaders read, as a uniform shared by every bound material. */
	readonly uniform: { value: LocalCubemapUniforms };

	/** The class and entry the probe's errors name (`LocalCubemap`, `LocalCubemap (WebGPU)`). */
	protected readonly where: string;
	protected readonly renderTarget: Target | null;
	protected readonly ownsRenderTarget: boolean;
	protected readonly externalTexture: CubeTexture | null;
	/** The settings of the last capture() (a probe file records them). */
	protected lastCapture: { layers: number; bounces: number } | null = null;
	/** Where distanceRoughness is kept: wherever the front-end's materials read it. */
	protected abstract readonly distanceRoughnessValue: { value: number };
	private readonly targetName: string;
	/** A probe given a render target checks the capture's memory at its first capture(). */
	private memoryChecked: boolean;
	/** The captureAsync() in flight (a token), or null: dispose() clears it, which stops that capture. */
	private progressiveRun: object | null = null;

	protected constructor( where: string, options: ProbeOptions<unknown>, targets: ProbeRenderTargets<Target> ) {

		super();

		this.where = where;
		const shape = resolveProbeShape( where, options, OPTION_KEYS );
		this.position = shape.position;
		this.box = shape.box;
		this.boxMatrix = shape.boxMatrix;
		this.near = shape.near;
		this.far = shape.far;
		const member = resolveGroupMember( where, options );
		this.influence = member.influence;
		this.blendDistance = member.blendDistance;
		this.priority = member.priority;

		const texture = resolveTexture( where, options, targets );
		this.renderTarget = texture.renderTarget;
		this.externalTexture = texture.externalTexture;
		this.ownsRenderTarget = texture.ownsRenderTarget;
		this.memoryChecked = texture.ownsRenderTarget;
		this.targetName = targets.name;

		this.uniform = { value: new LocalCubemapUniforms() };
		this.update();

	}

	/**
	 * Distance-based roughness of PBR reflections (Unity HDRP's, after Frostbite): 0 (default) keeps
	 * the material's roughness; 1 sharpens a rough reflection where it touches what it reflects
	 * (contact), the full roughness far away. A uniform: changing it recompiles nothing, except
	 * turning it on from 0 (or back to 0), which recompiles (WebGL) or rebuilds (WebGPU) the bound
	 * materials once: at 0 they leave its work out. That switch dispatches `update`.
	 */
	get distanceRoughness(): number {

		return this.distanceRoughnessValue.value;

	}

	set distanceRoughness( value: number ) {

		assertDistanceRoughness( this.where, value );
		const switched = ( value > 0 ) !== ( this.distanceRoughnessValue.value > 0 );
		this.distanceRoughnessValue.value = value;
		if ( switched ) this.dispatchEvent( { type: 'update' } );

	}

	/** The cubemap: rgb = radiance (the main entry's capture: alpha = transparency seen from C). */
	get texture(): CubeTexture {

		return this.externalTexture ?? ( this.renderTarget as Target ).texture;

	}

	/**
	 * What PBR materials sample: the probe's own PMREM once captured (roughness picks its mip; made
	 * on the first read after a bake that left it out), a cubemap made elsewhere as is (three.js
	 * prefilters it), or null before the first capture.
	 */
	get environmentTexture(): Texture | null {

		const prefiltered = this.prefiltered();
		if ( prefiltered ) return prefiltered;
		if ( this.externalTexture ) return this.externalTexture;
		return this.renderTarget && ! this.ownsRenderTarget ? this.renderTarget.texture : null;

	}

	/** Validates the probe's state and refreshes the uniforms. Call after changing position, box, boxMatrix or the group options. */
	update(): this {

		checkGroupMember( this.where, this );
		updateProbeShape( this.where, this );
		// Bound materials follow through the shared uniforms; a box turned from world-aligned to
		// oriented (or back) also switches their shader path (they listen: one rebuild).
		this.dispatchEvent( { type: 'update' } );
		return this;

	}

	/**
	 * Bakes the cubemap from C, `bounces` times (each bake sees the last one on the PBR surfaces
	 * bound to the probe). Dispatches `capture` after each bake.
	 */
	capture( renderer: Renderer, scene: Object3D, options: CaptureOptions = {} ): this {

		const { layers, bounces } = resolveCaptureOptions( this.where, options );
		const target = this.checkCapture( 'capture()', renderer, scene );
		if ( layers ) warnIfNothingOn( this, this.where, scene, layers );
		this.update();
		for ( let bounce = 0; bounce < bounces; bounce ++ ) {

			runBakeSteps( this.bakeSteps( renderer, scene, layers, target, false ) );
			// PBR materials bound before the first capture had no PMREM to sample yet; a second
			// bounce must see the first one's reflections.
			this.dispatchEvent( { type: 'capture' } );

		}

		this.lastCapture = { layers: layers ? layers.mask : 1, bounces };
		return this;

	}

	/**
	 * capture() spread over the page's tasks: the scene's shaders compiled asynchronously first
	 * (where the browser compiles in parallel), then each pass of the bake a task apart, so the page
	 * keeps drawing (a loading bar: `onProgress( fraction, step )`). Resolves to the probe once
	 * the last bounce is baked; `capture` is dispatched after each bounce as capture() does.
	 * Aborting `signal`, or disposing the probe, stops it between two steps: it rejects (the
	 * signal's reason, an AbortError by default) and the probe keeps the cubemap it had.
	 */
	async captureAsync( renderer: Renderer, scene: Object3D, options: ProgressiveCaptureOptions = {} ): Promise<this> {

		const { layers, bounces, onProgress, signal } = resolveProgressiveCaptureOptions( this.where, options );
		const target = this.checkCapture( 'captureAsync()', renderer, scene );
		if ( layers ) warnIfNothingOn( this, this.where, scene, layers );
		this.update();
		const run = this.progressiveRun = {};
		try {

			for ( let bounce = 0; bounce < bounces; bounce ++ ) {

				await this.runStepsApart( this.bakeSteps( renderer, scene, layers, target, true ), run, signal, ( done, step ) =>
					onProgress?.( ( bounce + done ) / bounces, step ) );
				this.dispatchEvent( { type: 'capture' } );

			}

		} finally {

			if ( this.progressiveRun === run ) this.progressiveRun = null;

		}

		this.lastCapture = { layers: layers ? layers.mask : 1, bounces };
		return this;

	}

	/** True while a captureAsync() of this probe runs (its 'capture' event comes when it is done). */
	get capturing(): boolean {

		return this.progressiveRun !== null;

	}

	/** One bake's steps a task apart; stops (putting back what the steps swapped) when aborted or disposed. */
	private async runStepsApart( bake: BakeSteps, run: object, signal: AbortSignal | null,
		progress: ( done: number, step: string ) => void ): Promise<void> {

		try {

			for ( const [ index, step ] of bake.steps.entries() ) {

				signal?.throwIfAborted();
				if ( this.progressiveRun !== run ) fail( this.where, 'captureAsync(): the probe was disposed during the capture' );
				await step.run();
				progress( ( index + 1 ) / bake.steps.length, step.name );
				await yieldToPage();

			}

		} catch ( error ) {

			bake.abort();
			throw error;

		}

	}

	/** What capture() and captureAsync() check before touching anything: the target, the renderer, the scene, the memory. */
	private checkCapture( method: string, renderer: Renderer, scene: Object3D ): Target {

		if ( this.progressiveRun ) fail( this.where, `${method}: a captureAsync() of this probe is still running; await it (or abort its signal) first` );
		const target = this.renderTarget;
		if ( ! target ) fail( this.where, `capture(): this probe wraps a CubeTexture made elsewhere and has nothing to render into; give it a resolution or a ${this.targetName} instead` );
		this.assertCaptureRenderer( renderer, target );
		if ( ! scene || ( scene as Object3D ).isObject3D !== true ) fail( this.where, `capture() needs a scene (Object3D), got ${describeValue( scene )}` );
		if ( ! this.memoryChecked ) {

			checkCaptureMemory( this.where, target.width, target.texture.type );
			this.memoryChecked = true;

		}

		return target;

	}

	/**
	 * Frees the GPU memory the probe owns (not a cubemap made elsewhere). Dispatches `dispose`
	 * first: materials still bound are unbound then, with one warning for the probe.
	 */
	dispose(): void {

		dispatchDispose( this, this.where, 'probe' );
		this.progressiveRun = null; // a running captureAsync() stops at its next step
		if ( this.ownsRenderTarget ) this.renderTarget?.dispose();
		this.release();

	}

	/** Refuses a renderer capture() cannot use (another renderer's, one not ready, a cubemap too big for it). */
	protected abstract assertCaptureRenderer( renderer: Renderer, target: Target ): void;

	/**
	 * One bake into `target`, as steps: the six faces from C, and what the front-end derives from them
	 * (coverage, its PMREM). `progressive`: captureAsync() runs them a task apart, with an async compile first.
	 */
	protected abstract bakeSteps( renderer: Renderer, scene: Object3D, layers: Layers | undefined, target: Target,
		progressive: boolean ): BakeSteps;

	/** The probe's own prefiltered cubemap (its PMREM), or null before there is one. */
	protected abstract prefiltered(): Texture | null;

	/** Frees what the front-end made for the probe (its capture pipeline, loaded textures). */
	protected abstract release(): void;

}
