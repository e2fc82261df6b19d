// Refraction through the local cubemap against a CPU ray trace of the checker room, each oracle
// with a negative control the same test must reject.
import { expect, test, type Page } from '@playwright/test';
import { watchPage, type PageProblems } from './support/page.js';
import type { FresnelResult, ProgramResult, RefractionResult, RefractionVariant } from './pages/refraction-oracle.js';

async function open( page: Page ) {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/refraction-oracle.html' );
	await page.waitForFunction( () => typeof window.runRefractionOracle === 'function' );
	return problems;

}

// One page for the file: it bakes each scene's room once (its stage), and every oracle renders its
// own material in it. A failed test restarts the worker, which opens the page again.
test.describe.configure( { timeout: 300_000 } );
let page: Page;
let problems: PageProblems;
test.beforeAll( async ( { browser } ) => {

	page = await browser.newPage();
	problems = await open( page );

} );
test.beforeEach( () => {

	problems.errors.length = 0;

} );
test.afterAll( async () => {

	await page?.close();

} );

const run = ( page: Page, variant: RefractionVariant ) => page.evaluate( ( v ) => window.runRefractionOracle( v ),
	variant ) as Promise<RefractionResult>;
const percent = ( r: RefractionResult ) => `${( r.fraction * 100 ).toFixed( 1 )}% of ${r.considered}`;

for ( const material of [ 'basic', 'lambert', 'phong', 'standard', 'physical' ] as const ) {

	test( `water oracle: one interface, ${material}`, async () => {

		const truth = { ior: 1.33 };
		const corrected = await run( page, { scene: 'water', material, refraction: { ior: 1.33 }, truth } );
		const plain = await run( page, { scene: 'water', material: 'basic', refraction: 'plain', truth } );
		console.log( `water, ${material}: local refraction ${percent( corrected )}; three's CubeRefractionMapping ${percent( plain )}` );

		expect( problems.errors ).toEqual( [] );
		expect( corrected.considered, 'enough water pixels away from cell edges' ).toBeGreaterThan( 5000 );
		expect( corrected.fraction ).toBeGreaterThanOrEqual( 0.99 );
		// Negative control: the uncorrected refracted direction must fall far below.
		expect( plain.fraction ).toBeLessThan( 0.6 );

	} );

}

for ( const material of [ 'basic', 'standard', 'physical' ] as const ) {

	test( `glass sphere oracle: two interfaces, ${material}`, async () => {

		const truth = { ior: 1.5 };
		const sphere = await run( page, { scene: 'sphere', material, refraction: { ior: 1.5, thickness: 1.5 }, truth } );
		const oneInterface = await run( page, { scene: 'sphere', material, refraction: { ior: 1.5, thickness: 0 }, truth } );
		console.log( `glass sphere, ${material}: thickness 2r ${percent( sphere )}; thickness 0 ${percent( oneInterface )}` );

		expect( problems.errors ).toEqual( [] );
		expect( sphere.considered ).toBeGreaterThan( 3000 );
		expect( sphere.fraction ).toBeGreaterThanOrEqual( 0.98 );
		// Negative control: one interface on the same pixels must fail.
		expect( oneInterface.fraction ).toBeLessThan( 0.6 );

	} );

}

test( 'absorption: Beer–Lambert over the way to the box', async () => {

	const absorption: [ number, number, number ] = [ 0.55, 0.8, 0.95 ];
	const tinted = await run( page, { scene: 'water', material: 'basic', refraction: { ior: 1.33, absorption },
		truth: { ior: 1.33, absorption } } );
	const untinted = await run( page, { scene: 'water', material: 'basic', refraction: { ior: 1.33 }, truth: { ior: 1.33, absorption } } );
	console.log( `absorption: tinted ${percent( tinted )}; without absorption against the tinted truth ${percent( untinted )}` );
	expect( problems.errors ).toEqual( [] );
	expect( tinted.fraction ).toBeGreaterThanOrEqual( 0.99 );
	expect( untinted.fraction ).toBeLessThan( 0.6 );

} );

test( 'dispersion: each channel refracts by its documented ior', async () => {

	// A spread far beyond glass, so that the channels land in different cells of the coarse checker.
	const dispersed = { ior: 1.5, dispersion: 24 }; // red 1.2, green 1.5, blue 1.8
	const undispersed = { ior: 1.5 };
	const wider = { ior: 1.5, dispersion: 36 };
	const water = ( refraction: RefractionVariant[ 'refraction' ], rival: RefractionVariant[ 'rival' ] ) => run( page,
		{ scene: 'water', material: 'basic', refraction, truth: dispersed, rival } );
	// Judged where the documented spread and a rival (none, or 1.5 times it) predict different cells.
	const right = await water( dispersed, undispersed );
	const none = await water( undispersed, undispersed );
	const rightAgainstWider = await water( dispersed, wider );
	const tooWide = await water( wider, wider );
	const zero = await run( page, { scene: 'water', material: 'basic', refraction: { ior: 1.5, dispersion: 0 }, truth: undispersed } );
	const share = ( r: RefractionResult ) => `${( 100 * r.discriminatingMatched / Math.max( r.discriminating, 1 ) ).toFixed( 1 )}% of ` +
		`${r.discriminating}`;
	console.log( `dispersion 24: ${percent( right )} overall; where no spread predicts otherwise: dispersion 24 ${share( right )}, ` +
		`dispersion 0 ${share( none )}; where spread 36 predicts otherwise: dispersion 24 ${share( rightAgainstWider )}, dispersion 36 ` +
			`${share( tooWide )}; dispersion 0 against one ior ${percent( zero )}` );

	expect( problems.errors ).toEqual( [] );
	expect( right.fraction ).toBeGreaterThanOrEqual( 0.98 );
	for ( const r of [ right, rightAgainstWider ] ) {

		expect( r.discriminating, 'pixels the spread decides' ).toBeGreaterThan( 150 );
		expect( r.discriminatingMatched / r.discriminating ).toBeGreaterThanOrEqual( 0.95 );

	}

	// Negative controls: no spread, or 1.5 times the documented spread, fail where they differ.
	expect( none.discriminatingMatched / none.discriminating ).toBeLessThan( 0.3 );
	expect( tooWide.discriminatingMatched / tooWide.discriminating ).toBeLessThan( 0.3 );
	// dispersion 0: every channel from the one ior.
	expect( zero.fraction ).toBeGreaterThanOrEqual( 0.99 );

} );

test( 'Fresnel: the combined render is the Schlick mix of reflection-only and refraction-only', async () => {

	const r = await page.evaluate( () => window.runFresnelOracle() ) as FresnelResult;
	console.log( `Fresnel: max error ${r.normalError.toFixed( 2 )}/255 at normal incidence (${r.normalPixels} px), ` +
		`${r.grazingError.toFixed( 2 )}/255 grazing (${r.grazingPixels} px); constant mix ${r.constantNormalError.toFixed( 2 )} and ` +
			`${r.constantGrazingError.toFixed( 2 )}` );
	expect( problems.errors ).toEqual( [] );
	expect( r.normalPixels ).toBeGreaterThan( 200 );
	expect( r.grazingPixels ).toBeGreaterThan( 200 );
	expect( r.normalError ).toBeLessThanOrEqual( 2 );
	expect( r.grazingError ).toBeLessThanOrEqual( 2 );
	// Negative control: ARM's hand-set mix (one constant) misses at grazing angles.
	expect( r.constantGrazingError ).toBeGreaterThan( 10 );

} );

test( 'one program for every ior, thickness and absorption; no transmission pass', async () => {

	const r = await page.evaluate( () => window.runRefractionPrograms() ) as ProgramResult;
	console.log( `programs ${r.programsBefore} → ${r.programsAfter}, compiles ${r.compilesBefore} → ${r.compilesAfter}, image change ` +
		`${r.imageChange.toFixed( 2 )}/255; draw calls bound ${r.boundCalls}, three's transmission ${r.threeTransmissionCalls}` );
	expect( problems.errors ).toEqual( [] );
	// Two materials of different optics compiled once between them.
	expect( r.compilesBefore ).toBe( 1 );
	expect( r.compilesAfter ).toBe( r.compilesBefore );
	expect( r.programsAfter ).toBe( r.programsBefore );
	expect( r.imageChange ).toBeGreaterThan( 0.5 );
	// The walls and the sphere once each; three's own transmission draws the walls a second time first.
	expect( r.boundCalls ).toBe( 7 );
	expect( r.threeTransmissionCalls ).toBeGreaterThan( r.boundCalls );

} );
