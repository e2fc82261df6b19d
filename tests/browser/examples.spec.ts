// Pixel tests of every example: deterministic frames, no console or WebGL errors, no warnings of
// three.js or of this package (a user would be puzzled by them), golden image.
import { expect, test } from '@playwright/test';
import { EXAMPLES } from '../../examples/shared/catalogue.js';
import { compareGolden, decodeDataUrl } from './support/golden.js';
import { openExample } from './support/page.js';
import { watchLibraryWarnings } from './support/warnings.js';

for ( const example of EXAMPLES ) {

	test( `example ${example.name} matches its golden image`, async ( { page } ) => {

		if ( example.loadTimeout ) test.setTimeout( example.loadTimeout + 60_000 );
		if ( example.viewport ) await page.setViewportSize( example.viewport );
		const warnings = watchLibraryWarnings( page );
		const problems = await openExample( page, example.name, '', example.loadTimeout );
		const image = await page.evaluate( () => window.__exampleImage ?? '' );
		expect( problems.errors, 'console and WebGL errors' ).toEqual( [] );
		expect( warnings, 'warnings of three.js or three-local-cubemap' ).toEqual( [] );
		const result = compareGolden( `example-${example.name}`, decodeDataUrl( image ) );
		expect( result.problem ).toBeUndefined();
		expect( result.fraction, `${result.differing} of ${result.total} pixels differ` ).toBeLessThanOrEqual( example.pixelBudget );

	} );

}

test( 'the index lists every example', async ( { page } ) => {

	await page.goto( '/' ); // the root URL `npm start` prints
	await expect( page ).toHaveURL( /\/examples\/$/ );
	const links = page.locator( '#examples a' );
	await expect( links ).toHaveCount( EXAMPLES.length );
	for ( const example of EXAMPLES ) await expect( page.locator( `#examples a[href="./${example.name}/"]` ) ).toHaveCount( 1 );

} );

test( 'every example links the shared favicon, icons and web app manifest', async ( { request } ) => {

	// The pages' HTML only (opening them would start every example's renderer).
	for ( const path of [ '/examples/', ...EXAMPLES.map( ( example ) => `/examples/${example.name}/` ) ] ) {

		const html = await ( await request.get( path ) ).text();
		const links = [[ 'icon', '/favicon.png' ], [ 'apple-touch-icon', '/icon-180.png' ], [ 'manifest', '/manifest.webmanifest' ]];
		for ( const [ rel, href ] of links ) {

			expect( html, `${path} links ${href}` ).toContain( `<link rel="${rel}" href="${href}">` );

		}

	}

	const manifest = await ( await request.get( '/manifest.webmanifest' ) ).json() as { icons: Array<{ src: string; sizes: string }> };
	for ( const icon of manifest.icons ) {

		const response = await request.get( `/${icon.src}` );
		expect( response.headers()[ 'content-type' ], icon.src ).toBe( 'image/png' );
		const size = Number( icon.sizes.split( 'x' )[ 0 ] );
		const png = ( await response.body() ).subarray( 16, 24 ); // IHDR width and height
		expect( [ png.readUInt32BE( 0 ), png.readUInt32BE( 4 ) ], icon.src ).toEqual( [ size, size ] );

	}

} );
