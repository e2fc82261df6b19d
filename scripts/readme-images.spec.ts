// Writes the README's house screenshot (docs/house.png, 960×540) from examples/house in test mode.
// README_IMAGES_OUT=dir writes there instead; README_IMAGES_VIEWS=0,1,2 picks the viewpoints.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { expect, test } from '@playwright/test';
import { decodeDataUrl } from '../tests/browser/support/golden.js';
import { openExample } from '../tests/browser/support/page.js';

const out = resolve( process.env.README_IMAGES_OUT ?? join( import.meta.dirname, '../docs' ) );
const views = ( process.env.README_IMAGES_VIEWS ?? '0' ).split( ',' ).map( Number );

for ( const view of views ) {

	test( `house screenshot, viewpoint ${view}`, async ( { page } ) => {

		await page.setViewportSize( { width: 960, height: 540 } );
		const problems = await openExample( page, 'house', `view=${view}&resolution=256&capture`, 400_000 );
		expect( problems.errors ).toEqual( [] );
		const image = await page.evaluate( () => window.__exampleImage ?? '' );
		mkdirSync( out, { recursive: true } );
		writeFileSync( join( out, view === 0 ? 'house.png' : `house-view${view}.png` ), decodeDataUrl( image ) );

	} );

}
