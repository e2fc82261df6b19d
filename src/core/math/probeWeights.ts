import { Matrix4, Vector3 } from 'three';

/**
 * The blend rule of a probe group, in TypeScript: the twin of
 * `shaders/localcubemap_group_pars_fragment.glsl`, line for line, so unit tests pin down what the
 * shader computes. The rule (fixed, so that every test and renderer agree):
 *
 * - a probe's weight at X is 0 outside its influence box (bounds inclusive), else
 *   clamp( d / blendDistance, 0, 1 ) with d the distance from X to the nearest face of the box
 *   (blendDistance 0: weight 1 everywhere inside);
 * - probes are ordered by priority (higher first), ties by smaller influence volume, then by their
 *   order in the group;
 * - front to back, share_i = min( weight_i, 1 - sum of the earlier shares ); the fallback gets the rest.
 */
export interface InfluenceVolume {
	/** Influence-space minimum corner. */
	influenceMin: Vector3;
	/** Influence-space maximum corner. */
	influenceMax: Vector3;
	/** World → influence space (the probe's worldToBox, or identity for a world box). */
	worldToInfluence: Matrix4;
	/** Width of the fade inside the box, in influence-space units; 0: no fade. */
	blendDistance: number;
	/** How far outside the box (influence units) a point still counts as on its face (rounding). */
	insideTolerance: number;
}

/** What orders overlapping probes. */
export interface ProbeOrderKey {
	priority: number;
	/** World-space volume of the influence box. */
	volume: number;
	/** Position in the group. */
	index: number;
}

const _local = new Vector3();

/**
 * Distance from a world point to the nearest face of the influence box, in influence units:
 * negative outside (beyond the tolerance), at least 0 inside or on a face.
 * Mirrors `localCubemapInfluenceDistance`.
 */
export function influenceDistance( volume: InfluenceVolume, worldPoint: Vector3 ): number {

	const p = _local.copy( worldPoint ).applyMatrix4( volume.worldToInfluence );
	const lo = volume.influenceMin;
	const hi = volume.influenceMax;
	const d = Math.min( p.x - lo.x, p.y - lo.y, p.z - lo.z, hi.x - p.x, hi.y - p.y, hi.z - p.z );
	if ( d < - volume.insideTolerance ) return - 1;
	return Math.max( d, 0 );

}

/** A probe's weight at a world point. Mirrors `localCubemapInfluenceWeight`. */
export function influenceWeight( volume: InfluenceVolume, worldPoint: Vector3 ): number {

	const d = influenceDistance( volume, worldPoint );
	if ( d < 0 ) return 0;
	if ( volume.blendDistance <= 0 ) return 1;
	return Math.min( Math.max( d / volume.blendDistance, 0 ), 1 );

}

/** World-space volume of the influence box (what breaks priority ties: the smaller box wins). */
export function influenceWorldVolume( volume: InfluenceVolume ): number {

	const size = _local.copy( volume.influenceMax ).sub( volume.influenceMin );
	return size.x * size.y * size.z / Math.abs( volume.worldToInfluence.determinant() );

}

/** Sort comparator of the probe order: priority (higher first), then smaller volume, then group order. */
export function compareProbeOrder( a: ProbeOrderKey, b: ProbeOrderKey ): number {

	if ( a.priority !== b.priority ) return b.priority - a.priority;
	if ( a.volume !== b.volume ) return a.volume - b.volume;
	return a.index - b.index;

}

/** The indices of `keys` in blend order (front first). */
export function probeOrder( keys: readonly ProbeOrderKey[] ): number[] {

	return keys.map( ( _, i ) => i ).sort( ( i, j ) => compareProbeOrder( keys[ i ], keys[ j ] ) );

}

export interface BlendShares {
	/** One share per weight, in the same (blend) order. */
	shares: number[];
	/** What is left for the fallback environment: 1 - the sum of the shares. */
	fallback: number;
}

/**
 * Front-to-back shares of weights given in blend order. Mirrors the loop in
 * `localCubemapGroupShares`.
 */
export function blendShares( weights: readonly number[], target: BlendShares = { shares: [], fallback: 1 } ): BlendShares {

	let taken = 0;
	target.shares.length = weights.length;
	for ( let i = 0; i < weights.length; i ++ ) {

		const share = Math.min( weights[ i ], 1 - taken );
		target.shares[ i ] = share;
		taken += share;

	}

	target.fallback = 1 - taken;
	return target;

}

/** The shares at a world point of volumes given in blend order. */
export function sharesAt( volumes: readonly InfluenceVolume[], worldPoint: Vector3, target?: BlendShares ): BlendShares {

	return blendShares( volumes.map( ( volume ) => influenceWeight( volume, worldPoint ) ), target );

}

/**
 * A group's shadow weights, the twin of `localCubemapGroupShadowWeights` and
 * `localCubemapGroupShadowVisibility`: a fragment is shadowed by the probes whose projection box
 * contains it (the openings of its own room), each by its share renormalized over those probes:
 * weight_i = share_i / sum of the containing probes' shares if probe i's box contains X, else 0.
 * Where no containing probe has a share, every weight is 0 and the visibility is 1 (as with one
 * probe outside its box). `shares` and `inside` in blend order.
 */
export function groupShadowWeights( shares: readonly number[], inside: readonly boolean[] ): number[] {

	let total = 0;
	for ( let i = 0; i < shares.length; i ++ ) if ( inside[ i ] ) total += shares[ i ];
	return shares.map( ( share, i ) => inside[ i ] && total > 0 ? share / total : 0 );

}

/** The group's visibility of a light at X from each probe's own (single-probe) visibility there. */
export function groupShadowVisibility( shares: readonly number[], inside: readonly boolean[], visibilities: readonly number[] ): number {

	const weights = groupShadowWeights( shares, inside );
	if ( weights.every( ( w ) => w === 0 ) ) return 1;
	return weights.reduce( ( sum, w, i ) => sum + w * visibilities[ i ], 0 );

}
