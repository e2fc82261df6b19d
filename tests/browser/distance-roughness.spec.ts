// probe.distanceRoughness: sharp at the contact, the plain roughness far away, and 0 = today's image.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { DistanceRoughnessResult, DistanceRoughnessVariant } from './pages/distance-roughness.js';

test( 'distance-based roughness: a mirror at the contact line, the plain roughness far away', async ( { page } ) => {

	test.setTimeout( 300_000 );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/distance-roughness.html' );
	await page.waitForFunction( () => typeof window.runDistanceRoughness === 'function' );
	const run = ( v: DistanceRoughnessVariant ) => page.evaluate( ( variant ) => window.runDistanceRoughness( variant ),
		v ) as Promise<DistanceRoughnessResult>;

	const mirror = await run( { roughness: 0, distanceRoughness: 0, label: 'mirror' } );
	const rough = await run( { roughness: 0.2, distanceRoughness: 0, label: 'rough' } );
	const graded = await run( { roughness: 0.2, distanceRoughness: 1, label: 'graded' } );
	await run( { roughness: 0.2, distanceRoughness: 0, legacy: true, label: 'legacy' } );
	// A bound material drawn before the switch: at 0 its program leaves the work out, so turning it on must recompile it (and off again).
	await run( { roughness: 0.2, distanceRoughness: 1, switchedFrom: 0, label: 'switched-on' } );
	await run( { roughness: 0.2, distanceRoughness: 0, switchedFrom: 1, label: 'switched-off' } );
	const f = ( r: DistanceRoughnessResult ) => `near ${r.nearContrast.toFixed( 2 )}, far ${r.farContrast.toFixed( 2 )}`;
	console.log( `neighbour contrast (near ${graded.nearPixels} px, far ${graded.farPixels} px): mirror ${f( mirror )}; roughness 0.2 ` +
		`${f( rough )}; with distanceRoughness 1 ${f( graded )}` );
	const gradedVsRough = await page.evaluate( () => window.diffRenders( 'graded', 'rough' ) );
	const roughVsLegacy = await page.evaluate( () => window.diffRenders( 'rough', 'legacy' ) );
	const switchedOn = await page.evaluate( () => window.diffRenders( 'switched-on', 'graded' ) );
	const switchedOff = await page.evaluate( () => window.diffRenders( 'switched-off', 'rough' ) );
	console.log( `pixels differing: distanceRoughness 1 vs 0 ${gradedVsRough.all} (far band ${gradedVsRough.far}); distanceRoughness 0 vs ` +
		`the chunk without it ${roughVsLegacy.all}` );

	expect( problems.errors ).toEqual( [] );
	expect( graded.nearPixels ).toBeGreaterThan( 500 );
	expect( graded.farPixels ).toBeGreaterThan( 500 );
	// The band must tell sharp from rough at all (else the test could not fail).
	expect( rough.nearContrast ).toBeLessThan( 0.7 * mirror.nearContrast );
	// Near the contact: as sharp as the mirror (the lookup level ≈ 0); the plain roughness is the negative control above.
	expect( graded.nearContrast ).toBeGreaterThan( 0.85 * mirror.nearContrast );
	// Far away: exactly the plain roughness level.
	expect( gradedVsRough.far ).toBe( 0 );
	expect( gradedVsRough.all ).toBeGreaterThan( 500 );
	// 0: today's image, bit for bit.
	expect( roughVsLegacy.all ).toBe( 0 );
	// Switched on or off after a draw: the image of a material bound in that state (graded and rough differ in 500+ pixels, above).
	console.log( `pixels differing after the switch: on vs bound on ${switchedOn.all}, off vs bound off ${switchedOff.all}` );
	expect( switchedOn.all ).toBe( 0 );
	expect( switchedOff.all ).toBe( 0 );

} );
