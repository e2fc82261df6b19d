import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';
import { resolveShadows, type LocalCubemapShadowOptions } from './shadowLights.js';
import { resolveRefraction, type LocalCubemapRefractionOptions } from './refractionOptions.js';

/** applyLocalCubemap's options, the same in both entries (the WebGPU entry's README table says what it has of them). */
export interface LocalCubemapMaterialOptions {
	/** Parallax-corrected reflections of the probe's cubemap. Default true. */
	reflections?: boolean;
	/**
	 * Lights whose direct light the cubemap's alpha attenuates (soft shadows through the box's
	 * openings). Lambert, Phong, Standard and Physical materials. Default none.
	 */
	shadows?: LocalCubemapShadowOptions[];
	/**
	 * Refraction of the room through the object, corrected against the box like the reflections
	 * (mixed with them by Fresnel when both are on). All five materials. Default none.
	 */
	refraction?: LocalCubemapRefractionOptions | null;
}

export interface ResolvedMaterialOptions {
	reflections: boolean;
	shadows: LocalCubemapShadowOptions[];
	refraction: Required<LocalCubemapRefractionOptions> | null;
}

const KNOWN_OPTIONS = [ 'reflections', 'shadows', 'refraction' ] as const;

/** Validates applyLocalCubemap's options (both entries); a clear Error names the bad value. */
export function resolveMaterialOptions( where: string, options: LocalCubemapMaterialOptions ): ResolvedMaterialOptions {

	if ( options === null || typeof options !== 'object' ) fail( where, `options must be an object, got ${describeValue( options )}` );
	assertKnownKeys( where, 'options', options, KNOWN_OPTIONS );

	const reflections = options.reflections ?? true;
	if ( typeof reflections !== 'boolean' ) fail( where, `option reflections must be a boolean, got ${describeValue( reflections )}` );
	const refraction = options.refraction === undefined || options.refraction === null ? null : resolveRefraction( where, options.refraction );
	return { reflections, shadows: resolveShadows( where, options.shadows ), refraction };

}

/** A group binding with reflections off and neither shadows nor refraction would bind nothing: both entries refuse it. */
export function assertGroupBindsSomething( where: string, options: ResolvedMaterialOptions ): void {

	if ( ! options.reflections && options.shadows.length === 0 && ! options.refraction ) {

		fail( where, 'option reflections: false with no shadows and no refraction binds nothing of the LocalCubemapGroup' );

	}

}
