// A probe group on WebGL2: uniforms, not programs, as probes move, grow and are added within the
// compiled maximum; dispose returns renderer.info.memory to its start; a group of one is the probe.
import { expect, test as base, type Page } from '@playwright/test';
import { watchPage, type PageProblems } from './support/page.js';

/**
 * One page per worker for the whole file (each test leaves nothing behind: the page's functions
 * dispose what they make). A fresh page per test also opened a fresh WebGL2 context each time,
 * and Chromium on SwiftShader now and then stalled for minutes making the next one.
 */
const test = base.extend<{ page: Page }, { lifecycle: { page: Page; problems: PageProblems } }>( {
	lifecycle: [ async ( { browser }, use, workerInfo ) => {

		const page = await browser.newPage( { baseURL: workerInfo.project.use.baseURL, viewport: workerInfo.project.use.viewport } );
		const problems = await watchPage( page );
		await page.goto( '/tests/browser/pages/group-lifecycle.html' );
		await page.waitForFunction( () => window.groupLifecycle !== undefined );
		await use( { page, problems } );
		await page.close();

	}, { scope: 'worker' } ],
	page: async ( { lifecycle }, use ) => use( lifecycle.page ),
} );

test.afterEach( ( { lifecycle } ) => {

	expect( lifecycle.problems.errors ).toEqual( [] );

} );

test( 'moving C, growing an influence and adding a probe change the image, not the program count (reflections, and shadows from the group)', async ( { page } ) => {

	const frames = await page.evaluate( () => window.groupLifecycle.programsWhileProbesChange() );
	console.log( `programs per frame: ${frames.map( ( f ) => f.programs ).join( ', ' )}\n${frames.map( ( f ) => f.keys ).join( '\n' )}` );
	expect( new Set( frames.map( ( f ) => f.programs ) ).size ).toBe( 1 );
	// Each change shows: the test would not pass on a frozen image.
	expect( new Set( frames.map( ( f ) => f.hash ) ).size ).toBe( frames.length );

} );

test( 'disposing of the group (and its material) returns renderer.info.memory to its start', async ( { page } ) => {

	test.setTimeout( 300_000 ); // two cycles of three captures with two bounces each

	const { first, second } = await page.evaluate( () => window.groupLifecycle.memoryAfterDispose() );
	console.log( `memory, first cycle ${JSON.stringify( first )}; second ${JSON.stringify( second )}` );
	expect( second.during.textures ).toBeGreaterThan( second.before.textures + 6 );
	expect( second.after ).toEqual( second.before );
	// The first cycle leaves at most three's one-off texture (see the page), never a probe's worth.
	expect( first.after.geometries ).toBe( first.before.geometries );
	expect( first.after.textures - first.before.textures ).toBeLessThanOrEqual( 1 );

} );

for ( const kind of [ 'basic', 'basic-oriented', 'standard' ] as const ) {

	test( `a group of one renders as its probe alone, bit for bit (${kind})`, async ( { page } ) => {

		const result = await page.evaluate( ( k ) => window.groupLifecycle.groupOfOne( k ), kind );
		expect( result ).toEqual( { differing: 0, maxDifference: 0 } );

	} );

}

test( 'a group of one shadows (and reflects) as its probe alone, bit for bit (lambert, a light through the room\'s opening)', async ( { page } ) => {

	const { shadowed, ...result } = await page.evaluate( () => window.groupLifecycle.groupOfOne( 'lambert-shadows' ) );
	console.log( `group of one with shadows: ${result.differing} bytes differ; the shadows change ${shadowed} bytes of the image` );
	expect( result ).toEqual( { differing: 0, maxDifference: 0 } );
	// The images compared hold shadows: without them the probe's render differs.
	expect( shadowed ).toBeGreaterThan( 2000 );

} );

test( 'a group of one refracts as its probe alone, bit for bit (basic: one interface; standard: a sphere of glass, with the probe\'s distance roughness)', async ( { page } ) => {

	for ( const kind of [ 'basic-refraction', 'standard-refraction' ] as const ) {

		const result = await page.evaluate( ( k ) => window.groupLifecycle.groupOfOne( k ), kind );
		expect( result, kind ).toEqual( { differing: 0, maxDifference: 0 } );

	}

} );

test( 'a material bound again after an unbound draw samples its new probe, not the first one', async ( { page } ) => {

	const result = await page.evaluate( () => window.groupLifecycle.rebindAfterUnboundDraw() );
	console.log( `rebind: ${result.reboundDiffering} bytes differ from a fresh binding; probe A's image differs in ${result.aDiffering}` );
	expect( result.aDiffering ).toBeGreaterThan( 100 );
	expect( result.reboundDiffering ).toBe( 0 );

} );
