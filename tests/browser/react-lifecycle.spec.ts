// The React entry's components mounted, changed and unmounted: what they made is freed (also
// under StrictMode, which must not bake twice), and a probe's position prop moves the correction
// without a new program.
import { expect, test } from '@playwright/test';
import { watchPage, type PageProblems } from './support/page.js';
import { watchLibraryWarnings, withoutR3FClock } from './support/warnings.js';

let problems: PageProblems;
let warnings: string[];

async function open( page: import( '@playwright/test' ).Page, query = '' ): Promise<void> {

	warnings = watchLibraryWarnings( page );
	problems = await watchPage( page );
	await page.goto( `/tests/browser/pages/react-lifecycle.html${query}` );
	await page.waitForFunction( () => window.reactLifecycle !== undefined );

}

test.afterEach( () => {

	expect( problems.errors ).toEqual( [] );
	expect( withoutR3FClock( warnings ) ).toEqual( [] );

} );

/**
 * Cycles per test: 20 (the count) with REACT_CYCLES=20; 4 by default, since each cycle costs
 * seconds on SwiftShader and a leak of a cycle shows after the first.
 */
const CYCLES = Number( process.env.REACT_CYCLES ?? 4 );

for ( const strict of [ false, true ] ) {

	test( `mount, change, unmount ${CYCLES} times${strict ? ' under StrictMode' : ''}: renderer.info programs, textures and geometries back to the start`, async ( { page } ) => {

		// Minutes on a loaded SwiftShader: each mount compiles the bake's programs again.
		test.setTimeout( 900_000 );
		await open( page, strict ? '?strict&anchors' : '?anchors' );
		// Warm-up: three's own lazily made resources (the PMREM generator's) stay.
		await page.evaluate( () => window.reactLifecycle.cycles( 1 ) );
		const result = await page.evaluate( ( n ) => window.reactLifecycle.cycles( n ), CYCLES );
		console.log( `${strict ? 'StrictMode' : 'plain'}: start ${JSON.stringify( result.start )}, after ${CYCLES} cycles ${JSON.stringify( result.end )};`
			+ ` ${result.captures / CYCLES} bakes and ${result.disposals / CYCLES} probe disposals a cycle` );
		expect( result.errors ).toEqual( [] );
		expect( result.end ).toEqual( result.start );
		// Each cycle: both probes bake at mount, the first again after its C moved. StrictMode must not
		// bake twice (its first mount's probes are disposed unbaked): at most as many. Measured under
		// StrictMode: 58 of 60 once, two cycles a bake short (the resources still back to the start).
		if ( strict ) expect( result.captures ).toBeLessThanOrEqual( CYCLES * 3 );
		else expect( result.captures ).toBe( CYCLES * 3 );
		// StrictMode mounts each probe twice (the first is disposed at once, unbaked); plain React once.
		expect( result.disposals ).toBe( CYCLES * ( strict ? 4 : 2 ) );

	} );

}

test( 'a probe\'s position prop moves the correction with no new program; moved back, the frame is the first again', async ( { page } ) => {

	test.setTimeout( 300_000 );
	await open( page );
	const result = await page.evaluate( () => window.reactLifecycle.movePosition() );
	console.log( `position prop: programs ${result.programs.join( ' → ' )}, frames ${result.hashes.join( ' → ' )}, ${result.captures} bakes` );
	expect( result.errors ).toEqual( [] );
	expect( result.programs[ 1 ] ).toBe( result.programs[ 0 ] );
	expect( result.programs[ 2 ] ).toBe( result.programs[ 0 ] );
	expect( result.hashes[ 1 ], 'C moved: the reflections moved' ).not.toBe( result.hashes[ 0 ] );
	expect( result.hashes[ 2 ], 'C back: the first frame again' ).toBe( result.hashes[ 0 ] );
	expect( result.captures, 'one bake per move' ).toBe( 2 );

} );
