// The stereo-reflections example in an emulated headset (iwer, Quest 3): both eyes side by side,
// deterministic frames, no console or WebGL errors, its own golden image.
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { EXAMPLES } from '../../examples/shared/catalogue.js';
import { compareGolden, decodeDataUrl } from './support/golden.js';
import { openExample } from './support/page.js';

test( 'example stereo-reflections in an emulated headset matches its stereo golden image', async ( { page } ) => {

	await page.setViewportSize( { width: 512, height: 256 } );
	const problems = await openExample( page, 'stereo-reflections', 'emulate' );
	const state = await page.evaluate( () => {

		const example = window.__example as { renderer: import( 'three' ).WebGLRenderer; lake: { info: { passes: number } } };
		return { presenting: example.renderer.xr.isPresenting, passes: example.lake.info.passes };

	} );
	expect( problems.errors, 'console and WebGL errors' ).toEqual( [] );
	expect( state, 'in XR, one reflection pass per eye' ).toEqual( { presenting: true, passes: 2 } );

	const png = decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) );
	const image = PNG.sync.read( png );
	expect( [ image.width, image.height ] ).toEqual( [ 512, 256 ] );
	// Two eyes, two different pictures: the halves are not copies of each other.
	let differing = 0;
	for ( let y = 0; y < image.height; y ++ ) for ( let x = 0; x < image.width / 2; x ++ ) {

		const l = ( y * image.width + x ) * 4, r = l + ( image.width / 2 ) * 4;
		if ( Math.abs( image.data[ l ] - image.data[ r ] ) + Math.abs( image.data[ l + 1 ] - image.data[ r + 1 ] ) > 24 ) differing ++;

	}

	expect( differing, 'pixels where the left and right eyes differ' ).toBeGreaterThan( 200 );

	const budget = EXAMPLES.find( ( e ) => e.name === 'stereo-reflections' )?.pixelBudget ?? 0;
	const result = compareGolden( 'example-stereo-reflections-xr', png );
	expect( result.problem ).toBeUndefined();
	expect( result.fraction, `${result.differing} of ${result.total} pixels differ` ).toBeLessThanOrEqual( budget );

} );
