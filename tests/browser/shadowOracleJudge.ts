// The window oracle's verdict (tests/oracle/shadowRoom.ts: analytic visibility through a rectangular
// window), shared by the WebGL entry's shadows.spec.ts and the WebGPU entry's
// webgpu-shadow-oracle.spec.ts: the same lights, softness, thresholds and negative control (the
// uncorrected lookup, as if every fragment stood at C), on the visibility images a page returns.
import { expect } from '@playwright/test';
import { ORACLE_ROOM, compareLitDark, floorPoint, penumbraBand, uncorrectedLit, windowCrossing, type Vec3 } from '../oracle/shadowRoom.js';

export const ORACLE_LIGHT: Vec3 = [ 4.5, 4.2, - 1.0 ];
export const ORACLE_MOVED_LIGHT: Vec3 = [ 4.0, 3.8, 0.8 ];
export const ORACLE_SOFTNESS = 0.25;

/** What a page's oracle run returns: visibility per floor pixel (ORACLE_ROOM), top row first. */
export interface ShadowOracleResult {
	/** The corrected lookup, for ORACLE_LIGHT then ORACLE_MOVED_LIGHT. */
	corrected: number[][];
	/** The negative control's image, for ORACLE_LIGHT. */
	uncorrected: number[];
	/** Programs after the first light position was rendered and after the last (moving the light must recompile nothing). */
	programsBefore: number;
	programsAfter: number;
}

/** Judges an oracle run; `label` names the entry in the log. Returns the corrected and uncorrected agreements. */
export function judgeShadowOracle( result: ShadowOracleResult, label: string ): { corrected: number; uncorrected: number; moved: number } {

	const softness = ORACLE_SOFTNESS;
	const corrected = compareLitDark( ORACLE_ROOM, result.corrected[ 0 ], ORACLE_LIGHT, softness );
	const uncorrected = compareLitDark( ORACLE_ROOM, result.uncorrected, ORACLE_LIGHT, softness );
	const moved = compareLitDark( ORACLE_ROOM, result.corrected[ 1 ], ORACLE_MOVED_LIGHT, softness );
	const noBand = compareLitDark( ORACLE_ROOM, result.corrected[ 0 ], ORACLE_LIGHT, softness, 0 );
	const halfBand = compareLitDark( ORACLE_ROOM, result.corrected[ 0 ], ORACLE_LIGHT, softness, 0.5 );
	console.log( `${label} shadow oracle, for information: ${( 100 * noBand.agreement ).toFixed( 2 )}% with no band left out, ` +
		`${( 100 * halfBand.agreement ).toFixed( 2 )}% with half the band` );
	console.log( `${label} shadow oracle: corrected ${( 100 * corrected.agreement ).toFixed( 2 )}% of ${corrected.compared} px ` +
		`(${corrected.excluded} in the penumbra band left out, lit ${( 100 * corrected.litFraction ).toFixed( 1 )}%), ` +
		`uncorrected ${( 100 * uncorrected.agreement ).toFixed( 2 )}%, moved light ${( 100 * moved.agreement ).toFixed( 2 )}%` );

	// The scene is a real test: a sizeable lit patch, a band that leaves most of the floor in.
	expect( corrected.litFraction ).toBeGreaterThan( 0.15 );
	expect( corrected.litFraction ).toBeLessThan( 0.6 );
	expect( corrected.excluded / ( ORACLE_ROOM.size * ORACLE_ROOM.size ) ).toBeLessThan( 0.3 );

	expect( corrected.agreement ).toBeGreaterThanOrEqual( 0.97 );
	expect( moved.agreement, 'the shadow followed the moved light' ).toBeGreaterThanOrEqual( 0.97 );
	expect( result.programsAfter, 'moving the light recompiles nothing' ).toBe( result.programsBefore );

	// Negative control: the raw light direction from C, as if every fragment stood at the probe.
	expect( uncorrected.agreement ).toBeLessThan( 0.85 );
	expect( corrected.agreement - uncorrected.agreement ).toBeGreaterThan( 0.12 );

	// The uncorrected render is what its own model predicts (the control is the lookup we think it is).
	let control = 0, controlCompared = 0;
	for ( let j = 0; j < ORACLE_ROOM.size; j ++ ) for ( let i = 0; i < ORACLE_ROOM.size; i ++ ) {

		const from = floorPoint( ORACLE_ROOM, i, j );
		const crossing = windowCrossing( ORACLE_ROOM, from, ORACLE_LIGHT );
		if ( crossing.point && crossing.edgeDistance < 3 * penumbraBand( ORACLE_ROOM, crossing, softness, ORACLE_LIGHT, from ) ) continue;
		controlCompared ++;
		if ( ( result.uncorrected[ j * ORACLE_ROOM.size + i ] > 0.5 ) === uncorrectedLit( ORACLE_ROOM, from, ORACLE_LIGHT ) ) control ++;

	}

	console.log( `${label} uncorrected render vs the uncorrected model: ${( 100 * control / controlCompared ).toFixed( 2 )}%` );
	expect( control / controlCompared ).toBeGreaterThan( 0.9 );

	// Ambient light is not attenuated: in full shadow the floor keeps exactly its light-off value.
	expect( Math.min( ...result.corrected[ 0 ] ) ).toBeGreaterThan( - 0.02 );
	return { corrected: corrected.agreement, uncorrected: uncorrected.agreement, moved: moved.agreement };

}
