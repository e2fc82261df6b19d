import {
	Box3, EventDispatcher, Vector3,
	type CubeTexture, type Object3D, type Texture, type WebGLRenderer,
} from 'three';
import { assertEnvironmentTexture, FallbackEnvironment } from './fallbackEnvironment.js';
import { resolveCaptureOptions } from './probeOptions.js';
import { LocalCubemap, resolveToFilesOptions, type CaptureOptions, type LocalCubemapLoadOptions, type ToFilesOptions } from './LocalCubemap.js';
import type { BakedFile } from './probeBake.js';
import { fetchProbeFile } from './probeFetch.js';
import { faceFileNames, parseGroupJSON, type LocalCubemapGroupJSON } from './probeFile.js';
import {
	groupShadowWeights, influenceWorldVolume, probeOrder, sharesAt, type BlendShares, type InfluenceVolume,
} from './probeWeights.js';
import { boxContains } from './boxIntersection.js';
import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';
import { createSolidCubeTexture } from '../utils/solidCubeTexture.js';

export interface LocalCubemapGroupOptions {
	/**
	 * What gets the share the probes leave (outside every influence box, in the fade of the
	 * outermost ones): an environment texture (a CubeTexture, an equirectangular texture, a PMREM:
	 * `scene.environment`), sampled along the uncorrected direction as if infinitely far away; or
	 * null (default) for none: that share stays black. Resampled at the group's capture() and on
	 * first use; call `updateFallback( renderer )` after changing the texture's content.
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

const WHERE = 'LocalCubemapGroup';
const OPTION_KEYS = [ 'fallback', 'maxProbesPerMaterial' ] as const;
/** The compiled maximum's ceiling: reflections need one sampler per probe, of WebGL2's 16. */
export const MAX_PROBES_PER_MATERIAL = 8;

const _box = new Box3();
const _size = new Vector3();

function isProbe( value: unknown ): value is LocalCubemap {

	return !! value && ( value as LocalCubemap ).isLocalCubemap === true;

}

/** Face size of a probe's cubemap (the PMREMs of probes blended in one material must match). */
export function probeFaceSize( probe: LocalCubemap ): number {

	const image = ( probe.texture.image as Array<{ width?: number }> | undefined )?.[ 0 ];
	return image?.width ?? 0;

}

/**
 * Probes of several rooms, blended per pixel: a probe's weight fades over `blendDistance` inside
 * its influence box; probes are ordered by priority, then smaller influence volume, then group
 * order; front to back each takes min( weight, what is left ), the fallback the rest (see
 * src/probe/probeWeights.ts). Bind with applyLocalCubemap( material, group ).
 */
export class LocalCubemapGroup extends EventDispatcher<LocalCubemapGroupEventMap> {

	readonly isLocalCubemapGroup = true;

	/** The probes, in group order. Change them with add() and remove(). */
	readonly probes: readonly LocalCubemap[];
	readonly fallback: Texture | null;
	readonly maxProbesPerMaterial: number;

	private readonly list: LocalCubemap[] = [];
	private readonly volumes = new Map<LocalCubemap, InfluenceVolume>();
	private blendOrder: LocalCubemap[] = [];
	private disposed = false;
	private placeholder: CubeTexture | null = null;
	/** The bounces of the group's last capture() (each probe records one bounce of its own per round). */
	private lastBounces: number | null = null;
	private readonly fallbackEnvironment: FallbackEnvironment | null;

	constructor( probes: readonly LocalCubemap[], options: LocalCubemapGroupOptions = {} ) {

		super();

		if ( ! Array.isArray( probes ) ) fail( WHERE, `probes must be an array of LocalCubemap, got ${describeValue( probes )}` );
		if ( ! options || typeof options !== 'object' ) fail( WHERE, `options must be an object { fallback, maxProbesPerMaterial }, got ${describeValue( options )}` );
		assertKnownKeys( WHERE, 'options', options, OPTION_KEYS );

		const fallback = options.fallback ?? null;
		if ( fallback !== null ) assertEnvironmentTexture( fallback );
		this.fallback = fallback;
		this.fallbackEnvironment = fallback ? new FallbackEnvironment( fallback ) : null;

		const max = options.maxProbesPerMaterial ?? 4;
		if ( ! Number.isInteger( max ) || max < 1 || max > MAX_PROBES_PER_MATERIAL ) {

			fail( WHERE, `option maxProbesPerMaterial must be an integer from 1 to ${MAX_PROBES_PER_MATERIAL}, got ${describeValue( max )}` );

		}

		this.maxProbesPerMaterial = max;
		this.probes = this.list;
		for ( const probe of probes ) this.add( probe, false );
		this.refresh();

	}

	/** Adds a probe (its influence, blendDistance and priority place it in the blend order). */
	add( probe: LocalCubemap, notify = true ): this {

		this.assertUsable( 'add()' );
		if ( ! isProbe( probe ) ) fail( WHERE, `add(): probe must be a LocalCubemap, got ${describeValue( probe )}` );
		if ( this.list.includes( probe ) ) fail( WHERE, 'add(): this probe is already in the group' );
		const first = this.list[ 0 ];
		if ( first && probeFaceSize( first ) !== probeFaceSize( probe ) ) {

			fail( WHERE, `add(): every probe of a group needs the same cubemap size (their PMREMs share one mip layout in a material), got ${probeFaceSize( probe )} after ${probeFaceSize( first )}` );

		}

		this.list.push( probe );
		probe.addEventListener( 'update', this.onProbeUpdate );
		probe.addEventListener( 'capture', this.onProbeCapture );
		probe.addEventListener( 'dispose', this.onProbeDispose );
		if ( notify ) this.refresh();
		return this;

	}

	/** Removes a probe (without disposing of it). */
	remove( probe: LocalCubemap ): this {

		const index = this.list.indexOf( probe );
		if ( index < 0 ) return this;
		this.list.splice( index, 1 );
		this.volumes.delete( probe );
		this.unlisten( probe );
		this.refresh();
		return this;

	}

	/** The probes in blend order (front first). */
	get order(): readonly LocalCubemap[] {

		return this.blendOrder;

	}

	/** The influence volume of a probe of the group, as the shaders read it (kept up to date). */
	influenceOf( probe: LocalCubemap ): InfluenceVolume {

		const volume = this.volumes.get( probe );
		if ( ! volume ) fail( WHERE, 'influenceOf(): the probe is not in this group' );
		return volume;

	}

	/**
	 * The probes a material drawing objects within `worldBounds` blends: the first
	 * maxProbesPerMaterial in blend order whose influence box (its world bounds) meets them. null
	 * bounds: the first ones in blend order.
	 */
	select( worldBounds: Box3 | null, target: LocalCubemap[] = [] ): LocalCubemap[] {

		target.length = 0;
		for ( const probe of this.blendOrder ) {

			if ( target.length === this.maxProbesPerMaterial ) break;
			if ( worldBounds && ! worldBounds.isEmpty() && ! this.influenceWorldBounds( probe, _box ).intersectsBox( worldBounds ) ) continue;
			target.push( probe );

		}

		return target;

	}

	/** The world-space bounds of a probe's influence box. */
	influenceWorldBounds( probe: LocalCubemap, target = new Box3() ): Box3 {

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
	 * Bakes every probe, in blend order, `bounces` times round: in the second round each probe sees
	 * the others' (and its own) first bake on the reflective surfaces bound to the group.
	 */
	capture( renderer: WebGLRenderer, scene: Object3D, options: CaptureOptions = {} ): this {

		this.assertUsable( 'capture()' );
		const { layers, bounces } = resolveCaptureOptions( WHERE, options );

		// The fallback first: the probes' bakes then see it on surfaces bound to the group.
		this.updateFallback( renderer );
		for ( let bounce = 0; bounce < bounces; bounce ++ ) {

			for ( const probe of this.blendOrder ) probe.capture( renderer, scene, layers ? { layers } : {} );

		}

		this.lastBounces = bounces;
		return this;

	}

	/** Resamples the fallback texture (after its content changed); nothing without a fallback. */
	updateFallback( renderer: WebGLRenderer ): this {

		this.assertUsable( 'updateFallback()' );
		const first = this.list[ 0 ];
		if ( this.fallbackEnvironment && first ) this.fallbackEnvironment.prepare( renderer, probeFaceSize( first ) );
		return this;

	}

	/**
	 * @internal The fallback's radiance cube (`pbr`: its PMREM) for a material's lookups,
	 * resampled on first use; null without a fallback.
	 */
	fallbackMap( renderer: WebGLRenderer, pbr: boolean ): Texture | null {

		const environment = this.fallbackEnvironment;
		const first = this.list[ 0 ];
		if ( ! environment || ! first ) return null;
		if ( ! environment.isReady( probeFaceSize( first ) ) ) environment.prepare( renderer, probeFaceSize( first ) );
		return pbr ? environment.environment : environment.radiance;

	}

	/**
	 * The group as a group file's JSON: maxProbesPerMaterial and every probe's entry (its
	 * toJSON()), in group order, the faces named probe<i>-px.png … beside the file. Versioned.
	 */
	toJSON(): LocalCubemapGroupJSON {

		return {
			format: 'three-local-cubemap/group', version: 1,
			maxProbesPerMaterial: this.maxProbesPerMaterial,
			probes: this.list.map( ( probe, i ) => {

				const json = probe.toJSON( faceFileNames( `probe${i}-` ) );
				if ( json.captured && this.lastBounces !== null ) json.captured.bounces = this.lastBounces;
				return json;

			} ),
		};

	}

	/**
	 * Bakes every (captured) probe to files: `group.json` and each probe's cube, six PNG faces
	 * (probe<i>-px.png …) or one KTX2 cube (probe<i>-cube.ktx2), chosen per probe as
	 * probe.toFiles() does (`format`, default 'auto'). LocalCubemapGroup.load( '…/group.json' )
	 * restores the group.
	 */
	async toFiles( renderer: WebGLRenderer, options: Omit<ToFilesOptions, 'prefix'> = {} ): Promise<BakedFile[]> {

		this.assertUsable( 'toFiles()' );
		if ( options && typeof options === 'object' && 'prefix' in options ) fail( WHERE, 'toFiles(): a group names its probes\' files itself (probe<i>-…); prefix is not an option here' );
		const { format, zlib, mantissaBits } = resolveToFilesOptions( WHERE, options );
		const json = this.toJSON();
		const files: BakedFile[] = [];
		for ( let i = 0; i < this.list.length; i ++ ) {

			const [ probeFile, ...faces ] = await this.list[ i ].toFiles( renderer, { prefix: `probe${i}-`, format, zlib, mantissaBits } );
			// The group file holds the probe entries (with what the bake learnt of the radiance).
			json.probes[ i ] = JSON.parse( await probeFile.data.text() );
			files.push( ...faces );

		}

		return [ { name: 'group.json', data: new Blob( [ JSON.stringify( json, null, '\t' ) ], { type: 'application/json' } ) }, ...files ];

	}

	/**
	 * Restores a baked group (what toFiles() wrote): every probe loaded as LocalCubemap.load()
	 * does, in group order. Pass `{ renderer }` when Standard or Physical materials are bound to
	 * the group (their blend samples each probe's PMREM, made at load), and `{ fallback }` as for
	 * the constructor (a texture is not in the file). Rejects with an Error
	 * naming the problem and the probe.
	 */
	static async load( url: string, options: LocalCubemapLoadOptions & { fallback?: Texture | null } = {} ): Promise<LocalCubemapGroup> {

		const where = `LocalCubemapGroup.load(${url})`;
		if ( ! options || typeof options !== 'object' ) fail( where, `options must be an object { renderer, fallback }, got ${describeValue( options )}` );
		assertKnownKeys( where, 'options', options, [ 'renderer', 'fallback' ] );
		const file = await fetchProbeFile( where, url );
		const parsed = parseGroupJSON( where, file.json );
		const probeOptions = { renderer: options.renderer };
		const settled = await Promise.allSettled( parsed.probes.map( ( probe, i ) => LocalCubemap.fromParsed( `${where} probes[${i}]`, file.url, probe, probeOptions ) ) );
		const failure = settled.find( ( result ) => result.status === 'rejected' );
		if ( failure ) {

			for ( const result of settled ) if ( result.status === 'fulfilled' ) result.value.dispose();
			throw ( failure as PromiseRejectedResult ).reason;

		}

		const probes = settled.map( ( result ) => ( result as PromiseFulfilledResult<LocalCubemap> ).value );
		try {

			// The fallback is a texture of the app's (scene.environment): not in the file, given here.
			return new LocalCubemapGroup( probes, { maxProbesPerMaterial: parsed.maxProbesPerMaterial, fallback: options.fallback ?? null } );

		} catch ( error ) {

			probes.forEach( ( probe ) => probe.dispose() );
			fail( where, ( error as Error ).message.replace( /^three-local-cubemap: /, '' ) );

		}

	}

	/**
	 * @internal A black cube the group owns: what a material samples in place of a probe's cubemap
	 * while that cubemap is being rendered into (no WebGL feedback loop).
	 */
	get feedbackPlaceholder(): CubeTexture {

		return this.placeholder ??= createSolidCubeTexture( 255 );

	}

	/** Frees every probe of the group (and the group's listeners); bound materials are unbound. */
	dispose(): void {

		if ( this.disposed ) return;
		this.dispatchEvent( { type: 'dispose' } );
		this.disposed = true;
		for ( const probe of [ ...this.list ] ) {

			this.unlisten( probe );
			probe.dispose();

		}

		this.list.length = 0;
		this.volumes.clear();
		this.blendOrder = [];
		this.placeholder?.dispose();
		this.placeholder = null;
		this.fallbackEnvironment?.dispose();

	}

	private unlisten( probe: LocalCubemap ): void {

		probe.removeEventListener( 'update', this.onProbeUpdate );
		probe.removeEventListener( 'capture', this.onProbeCapture );
		probe.removeEventListener( 'dispose', this.onProbeDispose );

	}

	private assertUsable( what: string ): void {

		if ( this.disposed ) fail( WHERE, `${what}: the group was disposed` );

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

		const keys = this.list.map( ( probe, index ) => ( { priority: probe.priority, volume: influenceWorldVolume( this.volumes.get( probe )! ), index } ) );
		this.blendOrder = probeOrder( keys ).map( ( i ) => this.list[ i ] );
		this.dispatchEvent( { type: 'update' } );

	}

	private readonly onProbeUpdate = (): void => {

		this.refresh();

	};

	private readonly onProbeCapture = (): void => {

		this.dispatchEvent( { type: 'capture' } );

	};

	/** A probe disposed on its own leaves the group. */
	private readonly onProbeDispose = ( event: { target: unknown } ): void => {

		if ( ! this.disposed ) this.remove( event.target as LocalCubemap );

	};

}
