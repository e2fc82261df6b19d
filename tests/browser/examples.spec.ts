// Pixel tests of every example: deterministic frames, no console or WebGL errors, golden image.
import { expect, test } from '@playwright/test';
import { EXAMPLES } from '../../examples/shared/catalogue.js';
import { compareGolden, decodeDataUrl } from './support/golden.js';
import { openExample } from './support/page.js';

for ( const example of EXAMPLES ) {

	test( `example ${example.name} matches its golden image`, async ( { page } ) => {

		if ( example.loadTimeout ) test.setTimeout( example.loadTimeout + 60_000 );
		if ( example.viewport ) await page.setViewportSize( example.viewport );
		const problems = await openExample( page, example.name, '', example.loadTimeout );
		const image = await page.evaluate( () => window.__exampleImage ?? '' );
		expect( problems.errors, 'console and WebGL errors' ).toEqual( [] );
		const result = compareGolden( `example-${example.name}`, decodeDataUrl( image ) );
		expect( result.problem ).toBeUndefined();
		expect( result.fraction, `${result.differing} of ${result.total} pixels differ` ).toBeLessThanOrEqual( example.pixelBudget );

	} );

}

test( 'the index lists every example', async ( { page } ) => {

	await page.goto( '/examples/' );
	const links = page.locator( '#examples a' );
	await expect( links ).toHaveCount( EXAMPLES.length );
	for ( const example of EXAMPLES ) await expect( page.locator( `#examples a[href="./${example.name}/"]` ) ).toHaveCount( 1 );

} );
