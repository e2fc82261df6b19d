import type { Vector3 } from 'three';
import { describeValue, fail } from '../utils/validation.js';

/**
 * The TypeScript twin of `localCubemapLookupRoughness` (shaders/localcubemap_distance_roughness_pars_fragment.glsl):
 * distance-based roughness as Unity HDRP has it (after Frostbite's "Moving Frostbite to PBR").
 * A rough surface reflects what it touches sharply and what lies far away blurrily: the
 * roughness shrinks by how near the reflected hit is to the surface compared with the probe.
 * `amount` 0 gives `roughness` back exactly.
 */
export function distanceBasedRoughness( hit: Vector3, surface: Vector3, probe: Vector3, roughness: number, amount: number ): number {

	if ( amount <= 0 ) return roughness;
	const toProbe = hit.distanceTo( probe );
	const near = toProbe > 1e-6 ? Math.min( Math.max( hit.distanceTo( surface ) / toProbe * roughness, 0 ), roughness ) : roughness;
	const lerp = ( a: number, b: number, t: number ) => a * ( 1 - t ) + b * t;
	return lerp( roughness, lerp( near, roughness, roughness ), amount );

}

/** A probe's distanceRoughness setter (both entries): a number from 0 to 1, else a clear Error. */
export function assertDistanceRoughness( where: string, value: unknown ): asserts value is number {

	if ( typeof value !== 'number' || ! ( value >= 0 && value <= 1 ) ) fail( where,
		`distanceRoughness must be a number from 0 to 1, got ${describeValue( value )}` );

}
