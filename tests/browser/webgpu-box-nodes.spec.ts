// The TSL box math (three-local-cubemap/webgpu) against its TypeScript reference, on the GPU:
// 4096 rays per case through WebGPURenderer's WebGL2 backend; the uncorrected direction and a
// C tied to the box centre (three's getParallaxCorrectNormal's assumption) are the negative controls.
// The refraction (refractionModels.ts) and distance-roughness (distanceRoughness.ts) twins on the same rays.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { BoxNodeResult, BoxNodeVariant } from './pages/webgpu-box-nodes.js';

test( 'TSL localCubemapCorrectDirection, localCubemapExitDistance, the refraction and distance-roughness twins match the TypeScript', async ( { page } ) => {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-box-nodes.html' );
	await page.waitForFunction( () => document.title === 'ready' || document.title === 'failed' );
	const run = ( variant: BoxNodeVariant, oriented: boolean ) => page.evaluate( ( [ v, o ] ) => window.runBoxNodes( v, o ),
		[ variant, oriented ] as const ) as Promise<BoxNodeResult>;

	for ( const oriented of [ false, true ] ) {

		const corrected = await run( 'correctDirection', oriented );
		const exit = await run( 'exitDistance', oriented );
		const plain = await run( 'uncorrected', oriented );
		const centre = await run( 'centreTied', oriented );
		const f = ( r: BoxNodeResult ) => `${( r.fraction * 100 ).toFixed( 2 )}% (max error ${r.maxError.toExponential( 1 )})`;
		console.log( `${oriented ? 'oriented' : 'axis-aligned'} box: correctDirection ${f( corrected )}, ${corrected.outside} outside the ` +
			`box; exitDistance ${f( exit )}; uncorrected ${f( plain )}; C at the box centre ${f( centre )}` );

		if ( corrected.mismatches.length ) console.log( 'correctDirection mismatches [origin, direction, GPU, reference]:',
			JSON.stringify( corrected.mismatches ) );
		expect( corrected.samples ).toBe( 4096 );
		expect( corrected.outside, 'samples outside the box, where the correction continues' ).toBeGreaterThan( 200 );
		// Every sample, the wall-grazing and axis-aligned ones included.
		expect( corrected.matched ).toBe( corrected.samples );
		expect( exit.matched ).toBe( exit.samples );
		// Negative controls, judged by the same measure.
		expect( plain.fraction ).toBeLessThan( 0.2 );
		expect( centre.fraction ).toBeLessThan( 0.2 );

		// The twins below on the oriented box only (it runs the box transform the axis-aligned one skips; CI time).
		if ( ! oriented ) continue;

		// The refraction twins (refractionModels.ts): the corrected lookup of the refracted ray and the way inside, thickness 0 and > 0
		// on alternate samples; the control ignores the thickness (one interface everywhere) and must miss the thick half.
		const refracted = await run( 'refractedLookup', oriented );
		const inside = await run( 'refractedInside', oriented );
		const oneInterface = await run( 'oneInterface', oriented );
		// Distance roughness (distanceRoughness.ts) at amounts 0, 0.5, 1; the control is the roughness as given.
		const graded = await run( 'lookupRoughness', oriented );
		const ungraded = await run( 'plainRoughness', oriented );
		console.log( `${oriented ? 'oriented' : 'axis-aligned'} box: refracted lookup ${f( refracted )}, way inside ${f( inside )}; one ` +
			`interface for all ${f( oneInterface )}; lookup roughness ${f( graded )}; the roughness as given ${f( ungraded )}` );
		if ( refracted.mismatches.length ) console.log( 'refracted lookup mismatches [origin, view, GPU, reference]:',
			JSON.stringify( refracted.mismatches ) );
		expect( refracted.matched ).toBe( refracted.samples );
		expect( inside.matched ).toBe( inside.samples );
		expect( graded.matched ).toBe( graded.samples );
		expect( oneInterface.fraction ).toBeLessThan( 0.6 );
		expect( ungraded.fraction ).toBeLessThan( 0.6 );

	}

	expect( problems.errors ).toEqual( [] );

} );
