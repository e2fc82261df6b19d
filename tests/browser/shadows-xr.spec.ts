// Cubemap shadows in both eyes of an emulated headset, against the same window oracle.
import { expect, test } from '@playwright/test';
import { ORACLE_ROOM, penumbraBand, windowCrossing, type Vec3 } from '../oracle/shadowRoom.js';
import { watchPage } from './support/page.js';

test( 'XR: in each eye the floor is lit exactly where the segment to the light passes the window', async ( { page } ) => {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/shadows-xr.html' );
	await page.waitForFunction( () => window.shadowsXR !== undefined );
	const light: Vec3 = [ 4.5, 4.2, - 1.0 ];
	const r = await page.evaluate( ( l ) => window.shadowsXR.run( l ), light );
	const control = await page.evaluate( ( l ) => window.shadowsXR.run( l, true ), light );
	expect( problems.errors ).toEqual( [] );

	const agreement = ( samples: number[][] ) => {

		let agree = 0, compared = 0, lit = 0;
		for ( const [ x, z, red ] of samples ) {

			const from: Vec3 = [ x, 0, z ];
			const crossing = windowCrossing( ORACLE_ROOM, from, light );
			if ( crossing.point && crossing.edgeDistance < 2 * penumbraBand( ORACLE_ROOM, crossing, 0.25, light, from ) ) continue;
			compared ++;
			if ( crossing.lit ) lit ++;
			if ( ( red > 40 ) === crossing.lit ) agree ++;

		}

		return { agreement: agree / compared, compared, lit: lit / compared };

	};

	expect( r.samples.length, 'two eyes' ).toBe( 2 );
	expect( r.eyeViews[ 0 ] ).not.toEqual( r.eyeViews[ 1 ] );
	r.samples.forEach( ( samples, eye ) => {

		const a = agreement( samples );
		const c = agreement( control.samples[ eye ] );
		console.log( `XR eye ${eye}: ${( 100 * a.agreement ).toFixed( 2 )}% of ${a.compared} floor samples agree ` +
			`(${( 100 * a.lit ).toFixed( 1 )}% lit); uncorrected control ${( 100 * c.agreement ).toFixed( 2 )}%` );
		expect( a.compared ).toBeGreaterThan( 2000 );
		expect( a.lit, 'the lit patch is in view' ).toBeGreaterThan( 0.1 );
		expect( a.lit ).toBeLessThan( 0.9 );
		expect( a.agreement ).toBeGreaterThanOrEqual( 0.97 );
		expect( c.agreement ).toBeLessThan( 0.85 );

	} );

} );
