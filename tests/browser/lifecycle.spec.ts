// Program sharing, no recompiles on probe moves, dispose cycles and renderer state, on WebGL2.
import { expect, test } from '@playwright/test';
import { watchPage, type PageProblems } from './support/page.js';

let problems: PageProblems;

test.beforeEach( async ( { page } ) => {

	problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/lifecycle.html' );
	await page.waitForFunction( () => window.lifecycle !== undefined );

} );

test.afterEach( () => {

	expect( problems.errors ).toEqual( [] );

} );

test( 'materials with one configuration share one program per material type', async ( { page } ) => {

	const result = await page.evaluate( () => window.lifecycle.programSharing() );
	expect( result.errors ).toEqual( [] );
	expect( result.distinctPerType ).toEqual( [ 1, 1, 1, 1, 1 ] ); // three materials per type, two probes
	expect( result.distinctOverall ).toBe( 5 );

} );

test( 'moving the probe, the box or its matrix changes the image without a recompile (an AABB turned oriented: once)', async ( { page } ) => {

	const result = await page.evaluate( () => window.lifecycle.moveWithoutRecompile() );
	expect( result.errors ).toEqual( [] );
	expect( result.distinctImages, 'each move changed the render' ).toBe( 5 );
	expect( result.programsAfterMoves, 'moving the probe and its box' ).toBe( result.programsBefore );
	expect( result.programsAfterOriented, 'world-aligned to oriented: one program per material type (Basic, Standard)' )
		.toBe( result.programsBefore + 2 );
	expect( result.programsAfter, 'turning an oriented box further' ).toBe( result.programsAfterOriented );

} );

test( 'create / capture / dispose cycles return renderer.info.memory and programs to the start', async ( { page } ) => {

	await page.evaluate( () => window.lifecycle.disposeCycles( 1 ) ); // warm-up: three's own lazily made resources
	const result = await page.evaluate( () => window.lifecycle.disposeCycles( 5 ) );
	expect( result.errors ).toEqual( [] );
	expect( result.end ).toEqual( result.start );

} );

test( 'capture leaves the renderer state as it found it', async ( { page } ) => {

	const result = await page.evaluate( () => window.lifecycle.captureKeepsRendererState() );
	expect( result.errors ).toEqual( [] );
	expect( result.after ).toEqual( result.before );

} );

test( 'a material rebound to another probe renders as one bound to it from the start', async ( { page } ) => {

	const result = await page.evaluate( () => window.lifecycle.rebindToAnotherProbe() );
	expect( result.errors ).toEqual( [] );
	expect( result.rebind, 'the rebinding changed the image' ).not.toBe( result.withA );
	expect( result.rebind ).toBe( result.fresh );

} );
