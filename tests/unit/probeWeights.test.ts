import { describe, expect, it } from 'vitest';
import { Matrix4, Vector3 } from 'three';
import {
	blendShares, compareProbeOrder, groupShadowVisibility, groupShadowWeights, influenceDistance, influenceWeight, influenceWorldVolume,
	probeOrder, sharesAt,
	type InfluenceVolume,
} from '../../src/core/math/probeWeights.js';

function volume( min: [ number, number, number ], max: [ number, number, number ], blendDistance: number,
	boxToWorld = new Matrix4() ): InfluenceVolume {

	return {
		influenceMin: new Vector3( ...min ), influenceMax: new Vector3( ...max ),
		worldToInfluence: boxToWorld.clone().invert(), blendDistance, insideTolerance: 1e-6,
	};

}

let seed = 11;
const random = () => ( seed = ( seed * 16807 ) % 2147483647 ) / 2147483647;

describe( 'probe weight (the TypeScript twin of the group GLSL)', () => {

	const box = volume( [ - 2, 0, - 1 ], [ 2, 3, 1 ], 0.5 );

	it( 'is 0 outside, fades over blendDistance from the nearest face, 1 deeper inside', () => {

		expect( influenceWeight( box, new Vector3( 2.5, 1, 0 ) ) ).toBe( 0 );
		expect( influenceWeight( box, new Vector3( 0, - 0.01, 0 ) ) ).toBe( 0 );
		expect( influenceWeight( box, new Vector3( 0, 1.5, 0 ) ) ).toBe( 1 ); // 1 from the z faces
		expect( influenceWeight( box, new Vector3( 1.9, 1.5, 0 ) ) ).toBeCloseTo( 0.2, 12 ); // 0.1 from +x
		expect( influenceWeight( box, new Vector3( 0, 0.25, 0.9 ) ) ).toBeCloseTo( 0.2, 12 ); // nearest: +z at 0.1
		expect( influenceWeight( box, new Vector3( 0, 0.25, 0 ) ) ).toBeCloseTo( 0.5, 12 ); // nearest: floor at 0.25

	} );

	it( 'counts the bounds as inside (weight 0 there with a fade, 1 without)', () => {

		const onFace = new Vector3( 2, 1, 0 );
		expect( influenceDistance( box, onFace ) ).toBe( 0 );
		expect( influenceWeight( box, onFace ) ).toBe( 0 );
		const hard = volume( [ - 2, 0, - 1 ], [ 2, 3, 1 ], 0 );
		expect( influenceWeight( hard, onFace ) ).toBe( 1 );
		expect( influenceWeight( hard, new Vector3( - 2, 0, - 1 ) ) ).toBe( 1 ); // a corner
		expect( influenceWeight( hard, new Vector3( 2.001, 1, 0 ) ) ).toBe( 0 );
		expect( influenceWeight( hard, new Vector3( 0, 1.5, 0 ) ) ).toBe( 1 );

	} );

	it( 'measures distance in the box space of an oriented influence box', () => {

		const matrix = new Matrix4().makeRotationY( Math.PI / 2 ).setPosition( 10, 0, 0 );
		const oriented = volume( [ - 2, 0, - 1 ], [ 2, 3, 1 ], 0.5, matrix );
		// Box-space (1.9, 1.5, 0) → world: rotate +x onto -z, then move.
		const world = new Vector3( 1.9, 1.5, 0 ).applyMatrix4( matrix );
		expect( influenceWeight( oriented, world ) ).toBeCloseTo( 0.2, 12 );
		expect( influenceWeight( oriented, new Vector3( 1.9, 1.5, 0 ) ) ).toBe( 0 );
		expect( influenceWorldVolume( oriented ) ).toBeCloseTo( 24, 9 );
		const scaled = volume( [ 0, 0, 0 ], [ 1, 1, 1 ], 0, new Matrix4().makeScale( 2, 3, 4 ) );
		expect( influenceWorldVolume( scaled ) ).toBeCloseTo( 24, 9 );

	} );

} );

describe( 'probe order', () => {

	it( 'puts higher priority first, then the smaller volume, then the group order', () => {

		const keys = [
			{ priority: 0, volume: 10, index: 0 },
			{ priority: 1, volume: 50, index: 1 },
			{ priority: 0, volume: 5, index: 2 },
			{ priority: 0, volume: 10, index: 3 },
			{ priority: - 1, volume: 1, index: 4 },
		];
		expect( probeOrder( keys ) ).toEqual( [ 1, 2, 0, 3, 4 ] );
		expect( compareProbeOrder( keys[ 0 ], keys[ 3 ] ) ).toBeLessThan( 0 ); // full tie: group order
		expect( compareProbeOrder( keys[ 3 ], keys[ 0 ] ) ).toBeGreaterThan( 0 );

	} );

} );

describe( 'front-to-back shares', () => {

	it( 'gives each probe min( weight, what is left ), the fallback the rest', () => {

		expect( blendShares( [ 0.3, 0.5, 0.6 ] ) )
			.toEqual( { shares: [ 0.3, 0.5, expect.closeTo( 0.2, 12 ) ], fallback: expect.closeTo( 0, 12 ) } );
		expect( blendShares( [ 1, 1 ] ) ).toEqual( { shares: [ 1, 0 ], fallback: 0 } );
		expect( blendShares( [ 0, 0 ] ) ).toEqual( { shares: [ 0, 0 ], fallback: 1 } );
		expect( blendShares( [] ) ).toEqual( { shares: [], fallback: 1 } );
		expect( blendShares( [ 0.25 ] ).fallback ).toBe( 0.75 );

	} );

	it( 'sums to 1 ± 1e-6 with the fallback, every share in [0, 1], over random points and boxes', () => {

		for ( let trial = 0; trial < 200; trial ++ ) {

			const volumes = Array.from( { length: 1 + Math.floor( random() * 6 ) }, () => {

				const min: [ number, number, number ] = [ random() * 4 - 4, random() * 2 - 1, random() * 4 - 4 ];
				const max: [ number, number, number ] = [ min[ 0 ] + 0.1 + random() * 5, min[ 1 ] + 0.1 + random() * 3, min[ 2 ] + 0.1 + random() * 5 ];
				const rotation = new Matrix4().makeRotationY( random() * 6.3 ).setPosition( random() - 0.5, 0, random() - 0.5 );
				return volume( min, max, random() < 0.2 ? 0 : random() * 2, rotation );

			} );

			for ( let n = 0; n < 50; n ++ ) {

				const point = new Vector3( random() * 10 - 6, random() * 5 - 2, random() * 10 - 6 );
				const { shares, fallback } = sharesAt( volumes, point );
				const sum = shares.reduce( ( a, b ) => a + b, 0 ) + fallback;
				expect( Math.abs( sum - 1 ) ).toBeLessThanOrEqual( 1e-6 );
				for ( const share of [ ...shares, fallback ] ) {

					expect( share ).toBeGreaterThanOrEqual( - 1e-12 );
					expect( share ).toBeLessThanOrEqual( 1 + 1e-12 );

				}

			}

		}

	} );

	it( 'a probe with blendDistance 0 takes everything inside it: later probes get nothing', () => {

		const front = volume( [ 0, 0, 0 ], [ 2, 2, 2 ], 0 );
		const back = volume( [ - 5, - 5, - 5 ], [ 5, 5, 5 ], 1 );
		expect( sharesAt( [ front, back ], new Vector3( 1, 1, 1 ) ) ).toEqual( { shares: [ 1, 0 ], fallback: 0 } );
		expect( sharesAt( [ front, back ], new Vector3( 3, 1, 1 ) ) ).toEqual( { shares: [ 0, 1 ], fallback: 0 } );
		expect( sharesAt( [ front, back ], new Vector3( 4.5, 1, 1 ) ).shares[ 1 ] ).toBeCloseTo( 0.5, 12 );
		expect( sharesAt( [ front, back ], new Vector3( 4.5, 1, 1 ) ).fallback ).toBeCloseTo( 0.5, 12 );

	} );

} );

describe( 'group shadow weights (the twin of localCubemapGroupShadowWeights)', () => {

	it( 'renormalizes the shares over the probes whose projection box contains the point', () => {

		expect( groupShadowWeights( [ 0.25, 0.75 ], [ true, true ] ) ).toEqual( [ 0.25, 0.75 ] );
		expect( groupShadowWeights( [ 0.25, 0.75 ], [ true, false ] ) ).toEqual( [ 1, 0 ] );
		expect( groupShadowWeights( [ 0.2, 0.3, 0.1 ], [ true, false, true ] ) )
			.toEqual( [ expect.closeTo( 2 / 3, 12 ), 0, expect.closeTo( 1 / 3, 12 ) ] );
		// Probes' shares that leave some to the fallback: the containing ones still sum to 1.
		expect( groupShadowWeights( [ 0.5, 0 ], [ true, true ] ) ).toEqual( [ 1, 0 ] );

	} );

	it( 'gives visibility 1 where no containing probe has a share (as one probe outside its box)', () => {

		expect( groupShadowWeights( [ 0, 1 ], [ true, false ] ) ).toEqual( [ 0, 0 ] );
		expect( groupShadowVisibility( [ 0, 1 ], [ true, false ], [ 0, 0 ] ) ).toBe( 1 );
		expect( groupShadowVisibility( [], [], [] ) ).toBe( 1 );

	} );

	it( 'mixes the single-probe visibilities by those weights; a probe outside its box lends no light', () => {

		expect( groupShadowVisibility( [ 0.25, 0.75 ], [ true, true ], [ 0, 1 ] ) ).toBeCloseTo( 0.75, 12 );
		// The east probe (share 0.75) does not contain the point: its visibility 1 there would be a leak.
		expect( groupShadowVisibility( [ 0.25, 0.75 ], [ true, false ], [ 0.1, 1 ] ) ).toBeCloseTo( 0.1, 12 );
		// A group of one is its probe.
		expect( groupShadowVisibility( [ 1 ], [ true ], [ 0.37 ] ) ).toBe( 0.37 );

	} );

} );
