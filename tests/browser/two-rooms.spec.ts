// Two rooms, a probe in each: a mirror sphere deep inside a room matches that room's CPU ray
// trace; the other room's probe alone, the negative control, fails the same oracle.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { TwoRoomResult, TwoRoomVariant } from './pages/two-rooms.js';

for ( const room of [ 0, 1 ] ) {

	test( `two-room oracle: mirror sphere in the ${room === 0 ? 'west' : 'east'} room`, async ( { page } ) => {

		test.setTimeout( 240_000 );

		const problems = await watchPage( page );
		await page.goto( '/tests/browser/pages/two-rooms.html' );
		await page.waitForFunction( () => typeof window.runTwoRooms === 'function' );
		const run = ( binding: TwoRoomVariant[ 'binding' ] ) => page.evaluate( ( v ) => window.runTwoRooms( v ), { room, binding } ) as Promise<TwoRoomResult>;

		const own = await run( 'own' );
		const other = await run( 'other' );
		console.log( `room ${room}: own probe ${( own.fraction * 100 ).toFixed( 2 )}% of ${own.considered} (${own.throughDoor} through the doorway left out), other room's probe ${( other.fraction * 100 ).toFixed( 2 )}%` );

		expect( problems.errors ).toEqual( [] );
		expect( own.considered ).toBeGreaterThan( 3000 );
		expect( own.fraction ).toBeGreaterThanOrEqual( 0.99 );
		// Negative control: the other room's probe alone must fail the same oracle.
		expect( other.fraction ).toBeLessThan( 0.3 );

	} );

}
