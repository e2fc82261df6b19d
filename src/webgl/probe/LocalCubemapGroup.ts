import type { CubeTexture, Material, Texture, WebGLRenderer } from 'three';
import { FallbackEnvironment } from './fallbackEnvironment.js';
import { LocalCubemap, type LocalCubemapLoadOptions, type ToFilesOptions } from './LocalCubemap.js';
import type { BakedFile } from './probeBake.js';
import { faceFileNames, type LocalCubemapGroupJSON } from '../../core/files/probeFile.js';
import { ProbeGroup, probeFaceSize, type ProbeGroupOptions } from '../../core/probe/probeGroup.js';
import { assertKnownKeys, describeValue, fail } from '../../core/utils/validation.js';
import { reasonOf } from '../../core/errors.js';
import { createSolidCubeTexture } from '../../core/utils/solidCubeTexture.js';
import { GroupSlots } from '../../core/probe/groupSlots.js';
import { registerGroupBlendChunks, registerGroupChunks } from '../shaders/registry.js';

export { MAX_PROBES_PER_MATERIAL, probeFaceSize, type LocalCubemapGroupEventMap } from '../../core/probe/probeGroup.js';

/** The group's options (shared by both entries: `ProbeGroupOptions`). */
export type LocalCubemapGroupOptions = ProbeGroupOptions;

const WHERE = 'LocalCubemapGroup';

function isProbe( value: unknown ): value is LocalCubemap {

	return !! value && ( value as LocalCubemap ).isLocalCubemap === true
		&& ( value as { isNodeLocalCubemap?: boolean } ).isNodeLocalCubemap !== true;

}

/**
 * Probes of several rooms, blended per pixel: a probe's weight fades over `blendDistance` inside
 * its influence box; probes are ordered by priority, then smaller influence volume, then group
 * order; front to back each takes min( weight, what is left ), the fallback the rest (see
 * src/core/math/probeWeights.ts). Bind with applyLocalCubemap( material, group ). What it shares
 * with the WebGPU entry's group (probes, blend order, selection, capture(), events) is ProbeGroup.
 */
export class LocalCubemapGroup extends ProbeGroup<LocalCubemap, WebGLRenderer> {

	private placeholder: CubeTexture | null = null;
	private readonly fallbackEnvironment: FallbackEnvironment | null;

	constructor( probes: readonly LocalCubemap[], options: LocalCubemapGroupOptions = {} ) {

		super( WHERE, probes, options, isProbe );
		this.fallbackEnvironment = this.fallback ? new FallbackEnvironment( this.fallback ) : null;

	}

	/** The fallback first: the probes' bakes then see it on surfaces bound to the group. */
	protected override beforeCapture( renderer: WebGLRenderer ): void {

		this.updateFallback( renderer );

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
	 * @internal A material's slots (applyLocalCubemap binds it to them), with the group's chunks
	 * registered: the blend's, and the patched envmap chunk of the material's family when the group
	 * gives its lookups (`lookups`). Here rather than in the binding, so that a bundle carries the
	 * group's code only with the group. The registration can refuse (a PBR blend on three 0.170).
	 */
	slotsFor( material: Material, physical: boolean, lookups: boolean ): GroupSlots<LocalCubemap> {

		registerGroupBlendChunks();
		if ( lookups ) registerGroupChunks( physical );
		return new GroupSlots<LocalCubemap>( this, material, physical );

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
		const { resolveToFilesOptions } = await import( './probeBake.js' );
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
		// The fetch and the parser come with the first load (see LocalCubemap.load).
		const [ { fetchProbeFile }, { parseGroupJSON } ] = await Promise.all( [ import( './probeFetch.js' ), import( '../../core/files/probeParse.js' ) ] );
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
			fail( where, reasonOf( error ) );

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
