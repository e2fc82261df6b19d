import {
	type CubeTexture, type Object3D, type Texture, type WebGLRenderer,
} from 'three';
import { assertEnvironmentTexture, FallbackEnvironment } from './fallbackEnvironment.js';
import { resolveCaptureOptions } from '../../core/probe/probeOptions.js';
import { LocalCubemap, resolveToFilesOptions, type CaptureOptions, type LocalCubemapLoadOptions, type ToFilesOptions } from './LocalCubemap.js';
import type { BakedFile } from './probeBake.js';
import { fetchProbeFile } from './probeFetch.js';
import { faceFileNames, parseGroupJSON, type LocalCubemapGroupJSON } from '../../core/files/probeFile.js';
import { ProbeGroup, probeFaceSize } from '../../core/probe/probeGroup.js';
import { assertKnownKeys, describeValue, fail } from '../../core/utils/validation.js';
import { createSolidCubeTexture } from '../../core/utils/solidCubeTexture.js';

export { MAX_PROBES_PER_MATERIAL, probeFaceSize, type LocalCubemapGroupEventMap } from '../../core/probe/probeGroup.js';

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

const WHERE = 'LocalCubemapGroup';

function isProbe( value: unknown ): value is LocalCubemap {

	return !! value && ( value as LocalCubemap ).isLocalCubemap === true && ( value as { isNodeLocalCubemap?: boolean } ).isNodeLocalCubemap !== true;

}

/**
 * Probes of several rooms, blended per pixel: a probe's weight fades over `blendDistance` inside
 * its influence box; probes are ordered by priority, then smaller influence volume, then group
 * order; front to back each takes min( weight, what is left ), the fallback the rest (see
 * src/core/math/probeWeights.ts). Bind with applyLocalCubemap( material, group ).
 */
export class LocalCubemapGroup extends ProbeGroup<LocalCubemap> {

	readonly fallback: Texture | null;

	private placeholder: CubeTexture | null = null;
	/** The bounces of the group's last capture() (each probe records one bounce of its own per round). */
	private lastBounces: number | null = null;
	private readonly fallbackEnvironment: FallbackEnvironment | null;

	constructor( probes: readonly LocalCubemap[], options: LocalCubemapGroupOptions = {} ) {

		super( WHERE, probes, options, isProbe );

		const fallback = options.fallback ?? null;
		if ( fallback !== null ) assertEnvironmentTexture( fallback );
		this.fallback = fallback;
		this.fallbackEnvironment = fallback ? new FallbackEnvironment( fallback ) : null;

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

			for ( const probe of this.order ) probe.capture( renderer, scene, layers ? { layers } : {} );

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
	override dispose(): void {

		if ( this.disposed ) return;
		super.dispose();
		this.placeholder?.dispose();
		this.placeholder = null;
		this.fallbackEnvironment?.dispose();

	}

}
