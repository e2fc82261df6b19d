// The group blend rule and the box correction on the GPU equal their TypeScript twins, point for point.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { CorrectionResult, WeightsResult } from './pages/probe-weights.js';

test( 'the group GLSL computes the same weights, shares and fallback as src/core/math/probeWeights.ts', async ( { page } ) => {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/probe-weights.html' );
	await page.waitForFunction( () => typeof window.runProbeWeights === 'function' );
	const result = await page.evaluate( () => window.runProbeWeights() ) as WeightsResult;
	console.log( `probe weights: ${result.points} points, ${result.blendedPoints} blending >= 2 probes; max error weight ` +
		`${result.maxWeightError.toExponential( 2 )}, share ${result.maxShareError.toExponential( 2 )}, fallback ` +
			`${result.maxFallbackError.toExponential( 2 )}; reversed order ${result.reversedOrderError.toFixed( 3 )}` );

	expect( problems.errors ).toEqual( [] );
	expect( result.blendedPoints ).toBeGreaterThan( 200 );
	expect( result.maxWeightError ).toBeLessThan( 1e-4 );
	expect( result.maxShareError ).toBeLessThan( 1e-4 );
	expect( result.maxFallbackError ).toBeLessThan( 1e-4 );
	// Negative control: the same comparison rejects the shares of another blend order.
	expect( result.reversedOrderError ).toBeGreaterThan( 0.1 );

} );

test( 'the GLSL box correction equals src/core/math/boxIntersection.ts just inside and just outside the box faces (no jump there)', async ( { page } ) => {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/probe-weights.html' );
	await page.waitForFunction( () => typeof window.runBoxCorrection === 'function' );
	const result = await page.evaluate( () => window.runBoxCorrection() ) as CorrectionResult;
	console.log( `box correction: ${result.matched} of ${result.samples} match the TypeScript (${result.outside} outside the box); outside ` +
		`samples on the old rule (uncorrected outside): ${result.outsideMatchingOldRule}` );
	expect( problems.errors ).toEqual( [] );
	expect( result.outside ).toBeGreaterThan( 0.4 * result.samples );
	expect( result.matched ).toBeGreaterThanOrEqual( 0.999 * result.samples );
	// Negative control: the old rule (the uncorrected direction outside the box, a jump at every face) is not what the GPU does.
	expect( result.outsideMatchingOldRule ).toBeLessThan( 0.01 * result.outside );

} );
