import { Box3, EventDispatcher, Vector3, type Matrix4, type Object3D, type Texture } from 'three';
import type { LocalCubemapUniforms } from './LocalCubemapUniforms.js';
import {
	groupShadowWeights, influenceWorldVolume, probeOrder, sharesAt, type BlendShares, type InfluenceVolume,
} from '../math/probeWeights.js';
import { boxContains } from '../math/boxIntersection.js';
import {
	resolveCaptureOptions, resolveProgressiveCaptureOptions, type CaptureOptions, type GroupMember, type ProgressiveCaptureOptions,
} from './probeOptions.js';
import { assertEnvironmentTexture } from './environmentTexture.js';
import { dispatchDispose } from './disposeWarning.js';
import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';
import { warn } from '../warnings.js';

/**
 * What a group needs of its probes, in either entry (the WebGL LocalCubemap and the one of
 * three-local-cubemap/webgpu): the box and its uniforms, the group options, the cubemap's face
 * size (through its texture's images), and the probe events.
 */
export interface GroupProbe<Renderer = unknown> extends GroupMember {
	readonly isLocalCubemap: true;
	readonly box: Box3;
	readonly boxMatrix: Matrix4;
	readonly uniform: { value: LocalCubemapUniforms };
	readonly texture: { image: unknown };
	addEventListener( type: 'update' | 'capture' | 'dispose', listener: ( event: { target: unknown } ) => void ): void;
	removeEventListener( type: 'update' | 'capture' | 'dispose', listener: ( event: { target: unknown } ) => void ): void;
	capture( renderer: Renderer, scene: Object3D, options: CaptureOptions ): unknown;
	captureAsync( renderer: Renderer, scene: Object3D, options: ProgressiveCaptureOptions ): Promise<unknown>;
	dispose(): void;
}

/** A group's options, the same in both entries. */
export interface ProbeGroupOptions {
	/**
	 * What gets the share the probes leave (outside every influence box, in the fade of the
	 * outermost ones): an environment texture (a CubeTexture, an equirectangular texture, a PMREM:
	 * `scene.environment`), sampled along the uncorrected direction as if infinitely far away; or
	 * null (default) for none: that share stays black. On the main entry it is resampled at the
	 * group's capture() and on first use; call `updateFallback( renderer )` after changing the
	 * texture's content.
	 */
	fallback?: Texture | null;
	/**
	 * The most probes a material blends per pixel (the compiled maximum, 1 to 8). The group may
	 * hold more; each material takes the first ones, in blend order, whose influence boxes reach its
	 * objects. Default 4.
	 */
	maxProbesPerMaterial?: number;
}

/**
 * The group's events: `update` after probes were added, removed, moved or resized (bound
 * materials refresh their uniforms; no recompile within the compiled maximum), `capture` after
 * any probe of the group was baked (by the group's capture() or its own), `dispose` before
 * dispose() frees the probes.
 */
export interface LocalCubemapGroupEventMap {
	update: object;
	capture: object;
	dispose: object;
}

/** The options both entries' groups know. */
export const GROUP_OPTION_KEYS = [ 'fallback', 'maxProbesPerMaterial' ] as const;
/** The compiled maximum's ceiling: reflections need one sampler per probe, of WebGL2's 16. */
export const MAX_PROBES_PER_MATERIAL = 8;

const _box = new Box3();
const _size = new Vector3();

/** Face size of a probe's cubemap (the PMREMs of probes blended in one material must match). */
export function probeFaceSize( probe: GroupProbe ): number {

	const image = ( probe.texture.image as Array<{ width?: number }> | undefined )?.[ 0 ];
	return image?.width ?? 0;

}

/**
 * What both entries' LocalCubemapGroup share: the probes, their influence volumes and blend order
 * (src/core/math/probeWeights.ts), the per-material selection, capture()'s bounce loop, the events.
 * Each entry adds how its materials sample the fallback.
 */
export class ProbeGroup<P extends GroupProbe<Renderer>, Renderer = unknown> extends EventDispatcher<LocalCubemapGroupEventMap> {

	readonly isLocalCubemapGroup = true;
	/** The fallback environment (see ProbeGroupOptions), or null. */
	readonly fallback: Texture | null;

	/** The probes, in group order. Change them with add() and remove(). */
	readonly probes: readonly P[];
	readonly maxProbesPerMaterial: number;

	protected readonly list: P[] = [];
	protected disposed = false;
	/** The bounces of the group's last capture() (each probe records one bounce of its own per round). */
	protected lastBounces: number | null = null;
	/** captureAsync() calls running (the uncaptured warning waits for them). */
	private progressiveRuns = 0;
	private readonly volumes = new Map<P, InfluenceVolume>();
	private blendOrder: P[] = [];

	constructor( protected readonly where: string, probes: readonly P[], options: ProbeGroupOptions,
		private readonly isProbe: ( value: unknown ) => value is P ) {

		super();

		if ( ! Array.isArray( probes ) ) fail( where, `probes must be an array of LocalCubemap, got ${describeValue( probes )}` );
		if ( ! options || typeof options !== 'object' ) fail( where, `options must be an object { fallback, maxProbesPerMaterial }, got ${describeValue( options )}` );
		assertKnownKeys( where, 'options', options, GROUP_OPTION_KEYS );

		const max = options.maxProbesPerMaterial ?? 4;
		if ( ! Number.isInteger( max ) || max < 1 || max > MAX_PROBES_PER_MATERIAL ) {

			fail( where, `option maxProbesPerMaterial must be an integer from 1 to ${MAX_PROBES_PER_MATERIAL}, got ${describeValue( max )}` );

		}

		this.maxProbesPerMaterial = max;
		const fallback = options.fallback ?? null;
		if ( fallback !== null ) assertEnvironmentTexture( fallback );
		this.fallback = fallback;
		this.probes = this.list;
		for ( const probe of probes ) this.add( probe, false );
		this.refresh();

	}

	/** Adds a probe (its influence, blendDistance and priority place it in the blend order). */
	add( probe: P, notify = true ): this {

		this.assertUsable( 'add()' );
		if ( ! this.isProbe( probe ) ) fail( this.where, `add(): probe must be a LocalCubemap, got ${describeValue( probe )}` );
		if ( this.list.includes( probe ) ) fail( this.where, 'add(): this probe is already in the group' );
		const first = this.list[ 0 ];
		if ( first && probeFaceSize( first ) !== probeFaceSize( probe ) ) {

			fail( this.where, `add(): every probe of a group needs the same cubemap size (their PMREMs share one mip layout in a material), got ${probeFaceSize( probe )} after ${probeFaceSize( first )}` );

		}

		this.list.push( probe );
		probe.addEventListener( 'update', this.onProbeUpdate );
		probe.addEventListener( 'capture', this.onProbeCapture );
		probe.addEventListener( 'dispose', this.onProbeDispose );
		if ( notify ) this.refresh();
		return this;

	}

	/** Removes a probe (without disposing of it). */
	remove( probe: P ): this {

		const index = this.list.indexOf( probe );
		if ( index < 0 ) return this;
		this.list.splice( index, 1 );
		this.volumes.delete( probe );
		this.unlisten( probe );
		this.refresh();
		return this;

	}

	/**
	 * Bakes every probe, in blend order, `bounces` times round: in the second round each probe sees
	 * the others' (and its own) first bake on the reflective surfaces bound to the group.
	 */
	capture( renderer: Renderer, scene: Object3D, options: CaptureOptions = {} ): this {

		this.assertUsable( 'capture()' );
		const { layers, bounces } = resolveCaptureOptions( this.where, options );
		this.beforeCapture( renderer );
		for ( let bounce = 0; bounce < bounces; bounce ++ ) {

			for ( const probe of this.order ) probe.capture( renderer, scene, layers ? { layers } : {} );

		}

		this.lastBounces = bounces;
		return this;

	}

	/**
	 * capture() spread over the page's tasks: each probe's captureAsync() in turn, `onProgress`
	 * over the whole group, `signal` stopping whichever probe is baking (the others keep theirs).
	 */
	async captureAsync( renderer: Renderer, scene: Object3D, options: ProgressiveCaptureOptions = {} ): Promise<this> {

		this.assertUsable( 'captureAsync()' );
		const { layers, bounces, onProgress, signal } = resolveProgressiveCaptureOptions( this.where, options );
		this.beforeCapture( renderer );
		const total = bounces * this.order.length;
		let done = 0;
		this.progressiveRuns ++;
		try {

			for ( let bounce = 0; bounce < bounces; bounce ++ ) {

				for ( const probe of this.order ) {

					await probe.captureAsync( renderer, scene, {
						...( layers ? { layers } : {} ), ...( signal ? { signal } : {} ),
						onProgress: ( fraction, step ) => onProgress?.( ( done + fraction ) / total, step ),
					} );
					done ++;

				}

			}

		} finally {

			this.progressiveRuns --;

		}

		this.lastBounces = bounces;
		return this;

	}

	/** True while a captureAsync() of the group runs. */
	get capturing(): boolean {

		return this.progressiveRuns > 0;

	}

	/** What an entry does before the probes' bakes (the main entry resamples its fallback, which they then see). */
	protected beforeCapture( _renderer: Renderer ): void {}

	/** The probes in blend order (front first). */
	get order(): readonly P[] {

		return this.blendOrder;

	}

	/** The influence volume of a probe of the group, as the shaders read it (kept up to date). */
	influenceOf( probe: P ): InfluenceVolume {

		const volume = this.volumes.get( probe );
		if ( ! volume ) fail( this.where, 'influenceOf(): the probe is not in this group' );
		return volume;

	}

	/**
	 * The probes a material drawing objects within `worldBounds` blends: the first
	 * maxProbesPerMaterial in blend order whose influence box (its world bounds) meets them. null
	 * bounds: the first ones in blend order.
	 */
	select( worldBounds: Box3 | null, target: P[] = [] ): P[] {

		target.length = 0;
		for ( const probe of this.blendOrder ) {

			if ( target.length === this.maxProbesPerMaterial ) break;
			if ( worldBounds && ! worldBounds.isEmpty() && ! this.influenceWorldBounds( probe, _box ).intersectsBox( worldBounds ) ) continue;
			target.push( probe );

		}

		return target;

	}

	/** The world-space bounds of a probe's influence box. */
	influenceWorldBounds( probe: P, target = new Box3() ): Box3 {

		return target.copy( probe.influence ?? probe.box ).applyMatrix4( probe.boxMatrix );

	}

	/** Every probe's share at a world point, in blend order, and the fallback's (the TypeScript twin of the shader). */
	sharesAt( worldPoint: Vector3, target?: BlendShares ): BlendShares {

		return sharesAt( this.blendOrder.map( ( probe ) => this.influenceOf( probe ) ), worldPoint, target );

	}

	/**
	 * Every probe's weight in the shadows at a world point, in blend order (the TypeScript twin of
	 * the shader): its share renormalized over the probes whose projection box contains the point,
	 * 0 for the others (see groupShadowWeights).
	 */
	shadowWeightsAt( worldPoint: Vector3 ): number[] {

		const { shares } = this.sharesAt( worldPoint );
		return groupShadowWeights( shares, this.blendOrder.map( ( probe ) => boxContains( probe.uniform.value, worldPoint ) ) );

	}

	/**
	 * Frees every probe of the group (and the group's listeners); bound materials are unbound, with
	 * one warning for the group (src/core/probe/disposeWarning.ts).
	 */
	dispose(): void {

		if ( this.disposed ) return;
		dispatchDispose( this, this.where, 'group' );
		this.disposed = true;
		for ( const probe of [ ...this.list ] ) {

			this.unlisten( probe );
			probe.dispose();

		}

		this.list.length = 0;
		this.volumes.clear();
		this.blendOrder = [];

	}

	protected assertUsable( what: string ): void {

		if ( this.disposed ) fail( this.where, `${what}: the group was disposed` );

	}

	private unlisten( probe: P ): void {

		probe.removeEventListener( 'update', this.onProbeUpdate );
		probe.removeEventListener( 'capture', this.onProbeCapture );
		probe.removeEventListener( 'dispose', this.onProbeDispose );

	}

	/** Rebuilds the influence volumes and the blend order, then tells bound materials. */
	private refresh(): void {

		for ( const probe of this.list ) {

			const influence = probe.influence ?? probe.box;
			const volume = this.volumes.get( probe ) ?? {
				influenceMin: new Vector3(), influenceMax: new Vector3(),
				// The probe's own uniform: box and influence share the box space.
				worldToInfluence: probe.uniform.value.worldToBox,
				blendDistance: 0, insideTolerance: 0,
			};
			volume.influenceMin.copy( influence.min );
			volume.influenceMax.copy( influence.max );
			volume.blendDistance = probe.blendDistance;
			volume.insideTolerance = 1e-4 * influence.getSize( _size ).length();
			this.volumes.set( probe, volume );

		}

		const keys = this.list.map( ( probe, index ) => ( { priority: probe.priority,
			volume: influenceWorldVolume( this.volumes.get( probe )! ), index } ) );
		this.blendOrder = probeOrder( keys ).map( ( i ) => this.list[ i ] );
		this.dispatchEvent( { type: 'update' } );

	}

	private readonly onProbeUpdate = (): void => {

		this.refresh();

	};

	private readonly onProbeCapture = (): void => {

		this.dispatchEvent( { type: 'capture' } );

	};

	/**
	 * A probe disposed on its own leaves the group, with a warning: the group's materials lose it
	 * (group.remove( probe ) first says that was meant).
	 */
	private readonly onProbeDispose = ( event: { target: unknown } ): void => {

		if ( this.disposed ) return;
		this.remove( event.target as P );
		const left = this.list.length;
		warn( this.where, `a probe of the group was disposed while in it; it left the group (${left === 1 ? '1 probe remains' :
			`${left} probes remain`}), and the materials bound to the group no longer blend it: where only it reached they show ` +
			`${this.fallback ? 'the fallback' : 'black (the group has no fallback)'}. Call group.remove( probe ) before probe.dispose() ` +
			'to take a probe out on purpose' );

	};

}
