// captureAsync(): the same cubemap as capture() (a moved C is told apart), the page gets turns
// between the steps (capture() gives none), progress reaches 1 in order, and abort or dispose in
// the middle leave no half-bound material and no texture behind.
import { expect, test, type Page } from '@playwright/test';
import { watchPage, type PageProblems } from './support/page.js';
import type { ProgressiveRun, ProgressiveVariant } from './pages/progressive-capture.js';

let page: Page;
let problems: PageProblems;
test.beforeAll( async ( { browser } ) => {

	page = await browser.newPage();
	problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/progressive-capture.html' );
	await page.waitForFunction( () => document.title === 'ready' );

} );
test.afterAll( async () => {

	await page?.close();

} );

const run = ( variant: ProgressiveVariant ) => page.evaluate( ( v ) => window.runProgressive( v ), variant ) as Promise<ProgressiveRun>;

/** Pixels whose channels differ by more than 1/255. */
function differing( a: number[], b: number[] ): number {

	let count = 0;
	for ( let i = 0; i < a.length; i += 4 ) {

		if ( Math.abs( a[ i ] - b[ i ] ) > 1 || Math.abs( a[ i + 1 ] - b[ i + 1 ] ) > 1 || Math.abs( a[ i + 2 ] - b[ i + 2 ] ) > 1 ) count ++;

	}

	return count;

}

test( 'captureAsync bakes what capture() bakes, a task per step; capture() gives the page no turn', async () => {

	const once = await run( { mode: 'capture' } );
	const spread = await run( { mode: 'captureAsync' } );
	const moved = await run( { mode: 'captureAsync', offset: 0.4 } );
	console.log( `steps ${spread.progress.map( ( [ f, s ] ) => `${s} ${f.toFixed( 2 )}` ).join( ', ' )}; page turns: capture ${once.pageTurns}, ` +
		`captureAsync ${spread.pageTurns}; differing px: captureAsync ${differing( once.pixels, spread.pixels )}, moved C ` +
		`${differing( once.pixels, moved.pixels )}` );

	expect( problems.errors ).toEqual( [] );
	expect( spread.error ).toBeNull();
	expect( differing( once.pixels, spread.pixels ) ).toBe( 0 );
	// Negative control: the comparison tells a probe baked 0.4 m away.
	expect( differing( once.pixels, moved.pixels ) ).toBeGreaterThan( 1000 );
	expect( spread.progress.map( ( [ , step ] ) => step ) ).toEqual( [ 'compile', 'colour', 'alpha', 'coverage', 'prefilter' ] );
	expect( spread.progress.map( ( [ fraction ] ) => fraction ) ).toEqual( [ 0.2, 0.4, 0.6, 0.8, 1 ] );
	expect( spread.pageTurns ).toBeGreaterThanOrEqual( spread.progress.length - 1 );
	expect( once.pageTurns ).toBe( 0 );
	for ( const r of [ once, spread ] ) {

		expect( r.feedbackRestored ).toBe( true );
		expect( r.texturesAfter ).toBe( r.texturesBefore );

	}

} );

test( 'captureAsync stopped by its signal or by dispose(): rejects, puts the stand-ins back, leaves no texture', async () => {

	const aborted = await run( { mode: 'captureAsync', abortAfter: 2 } );
	const disposed = await run( { mode: 'captureAsync', disposeAfter: 2 } );
	console.log( `aborted: ${JSON.stringify( aborted.error )} after ${aborted.progress.length} steps; disposed: ${JSON.stringify( disposed.error )}` );

	expect( problems.errors ).toEqual( [] );
	expect( aborted.error?.name ).toBe( 'AbortError' );
	expect( aborted.progress.length ).toBe( 2 );
	expect( aborted.feedbackRestored ).toBe( true );
	expect( aborted.texturesAfter ).toBe( aborted.texturesBefore );
	expect( disposed.error?.message ).toBe( 'three-local-cubemap: LocalCubemap: captureAsync(): the probe was disposed during the capture' );
	expect( disposed.progress.length ).toBe( 2 );
	expect( disposed.texturesAfter ).toBe( disposed.texturesBefore );

} );
