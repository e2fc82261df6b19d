import { Color } from 'three';
import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';

export interface LocalCubemapRefractionOptions {
	/** Index of refraction of the object (> 1); outside is air. Required. */
	ior: number;
	/**
	 * World units. 0 (default): one interface, the ray goes on inside the medium to the box (water
	 * filling a pool whose walls are the box). > 0: two interfaces, as through a solid sphere of this
	 * diameter (exact for a sphere with thickness = 2·radius).
	 */
	thickness?: number;
	/** Spread of the ior over red, green and blue (three lookups): 20 / Abbe number, as MeshPhysicalMaterial.dispersion. Default 0. */
	dispersion?: number;
	/** The tint white light takes over one world unit inside (Beer–Lambert). Default white: no absorption. */
	absorption?: Color;
}

/** The GLSL `LocalCubemapRefraction` struct, as three.js struct-uniform values. */
export interface RefractionUniform {
	ior: number;
	thickness: number;
	dispersion: number;
	absorption: Color;
	/**
	 * How much of the diffuse term the refraction replaces: 1, or a MeshPhysicalMaterial's own
	 * transmission, which the refraction takes over from three's transmission pass.
	 */
	weight: number;
}

const KNOWN = [ 'ior', 'thickness', 'dispersion', 'absorption' ] as const;

/** Validates `options.refraction`; a clear Error names the bad value. */
export function resolveRefraction( where: string, options: unknown ): Required<LocalCubemapRefractionOptions> {

	if ( options === null || typeof options !== 'object' ) fail( where, `option refraction must be an object with at least ior, got ${describeValue( options )}` );
	assertKnownKeys( where, 'option refraction', options, KNOWN );

	const o = options as LocalCubemapRefractionOptions;
	if ( typeof o.ior !== 'number' || ! Number.isFinite( o.ior ) || o.ior <= 1 ) {

		fail( where, `refraction.ior must be a finite number above 1 (outside is air; water 1.33, glass 1.5), got ${describeValue( o.ior )}` );

	}

	const thickness = o.thickness ?? 0;
	if ( typeof thickness !== 'number' || ! Number.isFinite( thickness ) || thickness < 0 ) {

		fail( where, `refraction.thickness must be a finite number ≥ 0 (world units; 0 = one interface), got ${describeValue( thickness )}` );

	}

	const dispersion = o.dispersion ?? 0;
	if ( typeof dispersion !== 'number' || ! Number.isFinite( dispersion ) || dispersion < 0 ) {

		fail( where, `refraction.dispersion must be a finite number ≥ 0, got ${describeValue( dispersion )}` );

	}

	const absorption = o.absorption ?? new Color( 1, 1, 1 );
	if ( ! absorption || ( absorption as Color ).isColor !== true ) fail( where, `refraction.absorption must be a THREE.Color, got ${describeValue( absorption )}` );
	for ( const channel of [ absorption.r, absorption.g, absorption.b ] ) {

		if ( ! Number.isFinite( channel ) || channel < 0 || channel > 1 ) fail( where, `refraction.absorption channels must lie in 0..1 (what is left after one world unit), got (${absorption.r}, ${absorption.g}, ${absorption.b})` );

	}

	return { ior: o.ior, thickness, dispersion, absorption: absorption.clone() };

}

/** The uniform values of a resolved refraction; `weight` as RefractionUniform says. */
export function createRefractionUniform( resolved: Required<LocalCubemapRefractionOptions>, weight = 1 ): RefractionUniform {

	return { ior: resolved.ior, thickness: resolved.thickness, dispersion: resolved.dispersion,
		absorption: resolved.absorption.clone(), weight };

}

/** The stand-in a material's uniform table reads when its binding has no refraction. */
export const NO_REFRACTION: Readonly<RefractionUniform> = Object.freeze( { ior: 1.5, thickness: 0, dispersion: 0,
	absorption: new Color( 1, 1, 1 ), weight: 0 } );
