// The refraction and distance-roughness oracles of the WebGL entry (refraction.spec.ts,
// distance-roughness.spec.ts), run against three-local-cubemap/webgpu on WebGPURenderer (WebGL2
// backend): the same scenes, traces, judges, thresholds and negative controls, on one page with
// one capture per scene.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { FresnelResult, RefractionResult, RefractionVariant } from './pages/refractionOracleScene.js';
import type { DistanceRoughnessResult } from './pages/distanceRoughnessScene.js';
import type { NodeDistanceRoughnessVariant } from './pages/webgpu-refraction-oracle.js';

test( 'refraction and distance roughness on WebGPURenderer: node materials against the CPU trace', async ( { page } ) => {

	test.setTimeout( 400_000 );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-refraction-oracle.html' );
	await page.waitForFunction( () => document.title === 'ready' );
	const run = ( v: RefractionVariant ) => page.evaluate( ( variant ) => window.runNodeRefractionOracle( variant ),
		v ) as Promise<RefractionResult>;
	const percent = ( r: RefractionResult ) => `${( r.fraction * 100 ).toFixed( 1 )}% of ${r.considered}`;

	// Water, one interface: every node material; three's own refraction of the cubemap is the negative control.
	const plain = await run( { scene: 'water', material: 'basic', refraction: 'plain', truth: { ior: 1.33 } } );
	expect.soft( plain.fraction, 'water: three\'s refractVector lookup (negative control)' ).toBeLessThan( 0.6 );
	for ( const material of [ 'basic', 'lambert', 'phong', 'standard', 'physical' ] as const ) {

		const corrected = await run( { scene: 'water', material, refraction: { ior: 1.33 }, truth: { ior: 1.33 } } );
		console.log( `water, ${material}: local refraction ${percent( corrected )}; three's refractVector ${percent( plain )}` );
		expect.soft( corrected.considered, `water, ${material}: enough pixels` ).toBeGreaterThan( 5000 );
		expect.soft( corrected.fraction, `water, ${material}` ).toBeGreaterThanOrEqual( 0.99 );

	}

	// The glass sphere, two interfaces; one interface on the same pixels is the negative control.
	for ( const material of [ 'basic', 'standard', 'physical' ] as const ) {

		const sphere = await run( { scene: 'sphere', material, refraction: { ior: 1.5, thickness: 1.5 }, truth: { ior: 1.5 } } );
		const oneInterface = await run( { scene: 'sphere', material, refraction: { ior: 1.5, thickness: 0 }, truth: { ior: 1.5 } } );
		console.log( `glass sphere, ${material}: thickness 2r ${percent( sphere )}; thickness 0 ${percent( oneInterface )}` );
		expect.soft( sphere.considered, `sphere, ${material}: enough pixels` ).toBeGreaterThan( 3000 );
		expect.soft( sphere.fraction, `sphere, ${material}` ).toBeGreaterThanOrEqual( 0.98 );
		expect.soft( oneInterface.fraction, `sphere, ${material}: one interface (negative control)` ).toBeLessThan( 0.6 );

	}

	// Absorption: Beer–Lambert over the way to the box; without it against the tinted truth fails.
	const absorption: [ number, number, number ] = [ 0.55, 0.8, 0.95 ];
	const tinted = await run( { scene: 'water', material: 'basic', refraction: { ior: 1.33, absorption }, truth: { ior: 1.33, absorption } } );
	const untinted = await run( { scene: 'water', material: 'basic', refraction: { ior: 1.33 }, truth: { ior: 1.33, absorption } } );
	console.log( `absorption: tinted ${percent( tinted )}; without absorption against the tinted truth ${percent( untinted )}` );
	expect.soft( tinted.fraction, 'absorption' ).toBeGreaterThanOrEqual( 0.99 );
	expect.soft( untinted.fraction, 'absorption off (negative control)' ).toBeLessThan( 0.6 );

	// Dispersion: each channel by its documented ior, judged where a rival spread predicts other cells.
	const dispersed = { ior: 1.5, dispersion: 24 };
	const undispersed = { ior: 1.5 };
	const wider = { ior: 1.5, dispersion: 36 };
	const water = ( refraction: RefractionVariant[ 'refraction' ],
		rival: RefractionVariant[ 'rival' ] ) => run( { scene: 'water', material: 'basic', refraction, truth: dispersed, rival } );
	const right = await water( dispersed, undispersed );
	const none = await water( undispersed, undispersed );
	const rightAgainstWider = await water( dispersed, wider );
	const tooWide = await water( wider, wider );
	const zero = await run( { scene: 'water', material: 'basic', refraction: { ior: 1.5, dispersion: 0 }, truth: undispersed } );
	const share = ( r: RefractionResult ) => `${( 100 * r.discriminatingMatched / Math.max( r.discriminating, 1 ) ).toFixed( 1 )}% of ` +
		`${r.discriminating}`;
	console.log( `dispersion 24: ${percent( right )} overall; where no spread predicts otherwise: dispersion 24 ${share( right )}, ` +
		`dispersion 0 ${share( none )}; where spread 36 predicts otherwise: dispersion 24 ${share( rightAgainstWider )}, dispersion 36 ` +
			`${share( tooWide )}; dispersion 0 against one ior ${percent( zero )}` );
	expect.soft( right.fraction, 'dispersion 24' ).toBeGreaterThanOrEqual( 0.98 );
	for ( const r of [ right, rightAgainstWider ] ) {

		expect.soft( r.discriminating, 'pixels the spread decides' ).toBeGreaterThan( 150 );
		expect.soft( r.discriminatingMatched / r.discriminating, 'dispersion 24 where the spread decides' ).toBeGreaterThanOrEqual( 0.95 );

	}

	expect.soft( none.discriminatingMatched / none.discriminating, 'no spread (negative control)' ).toBeLessThan( 0.3 );
	expect.soft( tooWide.discriminatingMatched / tooWide.discriminating, '1.5 times the spread (negative control)' ).toBeLessThan( 0.3 );
	expect.soft( zero.fraction, 'dispersion 0' ).toBeGreaterThanOrEqual( 0.99 );

	// Fresnel: the combined render is the Schlick mix of the reflection-only and refraction-only ones.
	const f = await page.evaluate( () => window.runNodeFresnelOracle() ) as FresnelResult;
	console.log( `Fresnel: max error ${f.normalError.toFixed( 2 )}/255 at normal incidence (${f.normalPixels} px), ` +
		`${f.grazingError.toFixed( 2 )}/255 grazing (${f.grazingPixels} px); constant mix ${f.constantNormalError.toFixed( 2 )} and ` +
			`${f.constantGrazingError.toFixed( 2 )}` );
	expect.soft( f.normalPixels ).toBeGreaterThan( 200 );
	expect.soft( f.grazingPixels ).toBeGreaterThan( 200 );
	expect.soft( f.normalError, 'Fresnel at normal incidence' ).toBeLessThanOrEqual( 2 );
	expect.soft( f.grazingError, 'Fresnel grazing' ).toBeLessThanOrEqual( 2 );
	expect.soft( f.constantGrazingError, 'a constant mix (negative control)' ).toBeGreaterThan( 10 );

	// Distance roughness: sharp at the contact, the plain roughness far away, 0 = the plain roughness bit for bit.
	const rough = ( v: NodeDistanceRoughnessVariant ) => page.evaluate( ( variant ) => window.runNodeDistanceRoughness( variant ),
		v ) as Promise<DistanceRoughnessResult>;
	const mirror = await rough( { roughness: 0, distanceRoughness: 0, label: 'mirror' } );
	const plainRough = await rough( { roughness: 0.2, distanceRoughness: 0, label: 'rough' } );
	const graded = await rough( { roughness: 0.2, distanceRoughness: 1, label: 'graded' } );
	await rough( { roughness: 0.2, distanceRoughness: 0, legacy: true, label: 'legacy' } );
	// A bound material drawn before the switch: at 0 (or with an aligned box) its build leaves the work out, so the switch must rebuild it.
	await rough( { roughness: 0.2, distanceRoughness: 1, switchedFrom: 0, label: 'switched-on' } );
	await rough( { roughness: 0.2, distanceRoughness: 0, switchedFrom: 1, label: 'switched-off' } );
	await rough( { roughness: 0.2, distanceRoughness: 0, turnBox: 0.15, turnAfterDraw: true, label: 'turned' } );
	await rough( { roughness: 0.2, distanceRoughness: 0, turnBox: 0.15, label: 'turned-fresh' } );
	const d = ( r: DistanceRoughnessResult ) => `near ${r.nearContrast.toFixed( 2 )}, far ${r.farContrast.toFixed( 2 )}`;
	const gradedVsRough = await page.evaluate( () => window.diffNodeRenders( 'graded', 'rough' ) );
	const roughVsLegacy = await page.evaluate( () => window.diffNodeRenders( 'rough', 'legacy' ) );
	const switched = await page.evaluate( () => [ window.diffNodeRenders( 'switched-on', 'graded' ).all,
		window.diffNodeRenders( 'switched-off', 'rough' ).all ] );
	const turned = await page.evaluate( () => ( {
		// The turned box's image of a material drawn aligned first, against ...
		vsAligned: window.diffNodeRenders( 'turned', 'rough' ).all, // the aligned image (the turn must change it)
		vsFresh: window.diffNodeRenders( 'turned', 'turned-fresh' ).all, // a material whose first draw had the box turned
		back: window.diffNodeRenders( 'turned-back', 'rough' ).all, // turned back: the aligned image again
	} ) );
	console.log( `after a switch, pixels differing from a material bound in that state: distance roughness on ${switched[ 0 ]}, off ` +
		`${switched[ 1 ]}; box turned ${turned.vsFresh} (the turn changes ${turned.vsAligned}), turned back ${turned.back}` );
	console.log( `distance roughness, neighbour contrast (near ${graded.nearPixels} px, far ${graded.farPixels} px): mirror ` +
		`${d( mirror )}; roughness 0.2 ${d( plainRough )}; with distanceRoughness 1 ${d( graded )}; pixels differing 1 vs 0: ` +
			`${gradedVsRough.all} (far band ${gradedVsRough.far}), 0 vs the lookup without it: ${roughVsLegacy.all}` );
	expect.soft( graded.nearPixels ).toBeGreaterThan( 500 );
	expect.soft( graded.farPixels ).toBeGreaterThan( 500 );
	expect.soft( plainRough.nearContrast, 'the band tells sharp from rough (negative control)' ).toBeLessThan( 0.7 * mirror.nearContrast );
	expect.soft( graded.nearContrast, 'near the contact as sharp as the mirror' ).toBeGreaterThan( 0.85 * mirror.nearContrast );
	expect.soft( gradedVsRough.far, 'far away exactly the plain roughness' ).toBe( 0 );
	expect.soft( gradedVsRough.all ).toBeGreaterThan( 500 );
	expect.soft( roughVsLegacy.all, '0: today\'s image, bit for bit' ).toBe( 0 );
	expect.soft( switched, 'switched on, switched off: the image of a material bound in that state' ).toEqual( [ 0, 0 ] );
	expect.soft( turned.vsAligned, 'turning the box changes the image (else the next check could not fail)' ).toBeGreaterThan( 500 );
	expect.soft( turned.vsFresh, 'box turned after a draw: the image of a material first drawn with it turned' ).toBe( 0 );
	expect.soft( turned.back, 'box turned back: the aligned image' ).toBe( 0 );

	expect( problems.errors ).toEqual( [] );

} );
