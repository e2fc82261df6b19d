// The React entry renders the README's quick start as the vanilla one does: the guide's snippet
// (tests/snippets/react-quick-start.tsx) against the README's (quick-start.ts), same size and camera.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import { watchLibraryWarnings, withoutR3FClock } from './support/warnings.js';

test.use( { viewport: { width: 320, height: 240 } } );

test( 'the quick start as components renders within 1/255 of the vanilla quick start; the probe\'s C moved is rejected', async ( { page } ) => {

	const warnings = watchLibraryWarnings( page );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/react-quick-start.html' );
	const result = await page.evaluate( () => window.reactQuickStart );
	console.log( `react quick start ${result.size.join( '×' )}: max channel difference ${result.same.max}/255, ${result.same.over} pixels over 1/255;`
		+ ` C moved: ${result.moved.max}/255, ${result.moved.over} pixels over` );
	expect( result.errors ).toEqual( [] );
	expect( problems.errors ).toEqual( [] );
	expect( withoutR3FClock( warnings ) ).toEqual( [] );
	expect( result.size ).toEqual( [ 320, 240 ] );
	// One bake each: the vanilla page's and the component's.
	expect( result.captures ).toBe( 2 );
	expect( result.same.max ).toBeLessThanOrEqual( 1 );
	// The control: the same comparison rejects the probe corrected from another C (the ball's reflections move).
	expect( result.moved.max ).toBeGreaterThan( 1 );
	expect( result.moved.over ).toBeGreaterThan( 200 );

} );
