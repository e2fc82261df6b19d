// The three.js matrix really runs the release it names: THREE_VERSION=170 serves three 0.170,
// unset serves the newest, and the addons import that same copy.
import { expect, test } from '@playwright/test';
import { THREE_REVISION } from '../../three-versions.config.js';

test( `the test server serves three r${THREE_REVISION}, one copy for the addons too`, async ( { page } ) => {

	const warnings: string[] = [];
	page.on( 'console', ( message ) => {

		if ( message.type() === 'warning' || message.type() === 'error' ) warnings.push( message.text() );

	} );
	await page.goto( '/tests/browser/pages/three-revision.html' );
	const three = await page.waitForFunction( () => ( window as unknown as { __three?: unknown } ).__three )
		.then( ( handle ) => handle.jsonValue() );
	expect( three ).toEqual( { revision: THREE_REVISION, addonSeesSameThree: true } );
	expect( warnings ).toEqual( [] );

} );
