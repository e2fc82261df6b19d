// Two rooms, a probe in each: a mirror sphere deep inside a room matches that room's CPU ray
// trace; the other room's probe alone, the negative control, fails the same oracle.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { BlendZoneResult, FallbackResult, MixResult, SeamResult, TwoRoomResult, TwoRoomVariant } from './pages/two-rooms.js';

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

for ( const room of [ 0, 1 ] ) {

	test( `two-room oracle through a group: mirror sphere deep in the ${room === 0 ? 'west' : 'east'} room matches that room's trace`, async ( { page } ) => {

		test.setTimeout( 240_000 );
		const problems = await watchPage( page );
		await page.goto( '/tests/browser/pages/two-rooms.html' );
		await page.waitForFunction( () => typeof window.runTwoRooms === 'function' );
		const grouped = await page.evaluate( ( v ) => window.runTwoRooms( v ), { room, binding: 'group' } as TwoRoomVariant ) as TwoRoomResult;
		console.log( `room ${room}: group ${( grouped.fraction * 100 ).toFixed( 2 )}% of ${grouped.considered}` );
		expect( problems.errors ).toEqual( [] );
		expect( grouped.considered ).toBeGreaterThan( 3000 );
		expect( grouped.fraction ).toBeGreaterThanOrEqual( 0.99 );

	} );

}

for ( const material of [ 'basic', 'standard' ] as const ) {

	test( `blend zone (${material}): every pixel is the documented mix of the single-probe renders`, async ( { page } ) => {

		test.setTimeout( 240_000 );
		const problems = await watchPage( page );
		await page.goto( '/tests/browser/pages/two-rooms.html' );
		await page.waitForFunction( () => typeof window.runBlendZone === 'function' );
		const result = await page.evaluate( ( m ) => window.runBlendZone( m ), material ) as BlendZoneResult;
		console.log( `blend zone ${material}: ${result.considered} pixels, ${result.mixed} mixing both probes; max error ${result.maxError.toFixed( 2 )}/255; probes differ by up to ${result.probeContrast}; reversed order within 2/255 at ${( result.reversedWithin * 100 ).toFixed( 1 )}%` );
		expect( problems.errors ).toEqual( [] );
		expect( result.considered ).toBeGreaterThan( 2000 );
		expect( result.mixed ).toBeGreaterThan( 0.8 * result.considered );
		expect( result.probeContrast ).toBeGreaterThan( 100 );
		expect( result.maxError ).toBeLessThanOrEqual( 2 );
		// Negative control: the mix of the other blend order is rejected by the same comparison.
		expect( result.reversedWithin ).toBeLessThan( 0.5 );

	} );

}

for ( const material of [ 'basic', 'standard' ] as const ) {

	test( `refraction from a group (${material}): the blend zone is the documented mix of the single-probe refractions; deep in each room, that room's probe alone`, async ( { page } ) => {

		test.setTimeout( 300_000 );
		const problems = await watchPage( page );
		await page.goto( '/tests/browser/pages/two-rooms.html' );
		await page.waitForFunction( () => typeof window.runGroupDeep === 'function' );
		const blend = await page.evaluate( ( m ) => window.runBlendZone( m, 'refraction' ), material ) as BlendZoneResult;
		const deep = [ 0, 1 ].map( ( room ) => page.evaluate( ( [ m, r ] ) => window.runGroupDeep( m, 'refraction', r ), [ material, room ] as const ) as Promise<MixResult> );
		const [ west, east ] = await Promise.all( deep );
		console.log( `refraction blend zone ${material}: ${blend.considered} px, ${blend.mixed} mixing both; max error ${blend.maxError.toFixed( 2 )}/255; probes differ by up to ${blend.probeContrast}; reversed order within 2/255 at ${( blend.reversedWithin * 100 ).toFixed( 1 )}%` );
		console.log( `refraction deep ${material}: west room vs west probe ${west.maxErrorAlone[ 0 ]}/255, vs east probe ${west.maxErrorAlone[ 1 ]}/255; east room vs east probe ${east.maxErrorAlone[ 1 ]}/255, vs west probe ${east.maxErrorAlone[ 0 ]}/255` );
		expect( problems.errors ).toEqual( [] );
		expect( blend.considered ).toBeGreaterThan( 2000 );
		expect( blend.mixed ).toBeGreaterThan( 0.8 * blend.considered );
		expect( blend.probeContrast ).toBeGreaterThan( 100 );
		expect( blend.maxError ).toBeLessThanOrEqual( 2 );
		// Negative control: the other blend order's mix is rejected.
		expect( blend.reversedWithin ).toBeLessThan( 0.5 );
		expect( west.considered ).toBeGreaterThan( 3000 );
		expect( west.maxErrorAlone[ 0 ] ).toBeLessThanOrEqual( 2 );
		expect( east.maxErrorAlone[ 1 ] ).toBeLessThanOrEqual( 2 );
		// Negative control: the other room's probe alone is far from the group there.
		expect( west.maxErrorAlone[ 1 ] ).toBeGreaterThan( 100 );
		expect( east.maxErrorAlone[ 0 ] ).toBeGreaterThan( 100 );

	} );

}

// NOT DONE (fixme): as measured here (mean frame-to-frame change of the whole image, ball seen
// from the side), the negative control is not caught: a hard edge at the doorway sweeps across
// the moving ball strip by strip, so its frame-to-frame change (2.40) is no larger than the fade's
// (2.46) or the motion's (2.15). The criterion needs a measure that sees a spatial seam on a
// moving object; until then this test is skipped, not passing.
test.fixme( 'no seam: a mirror ball rolling through the doorway fade zone changes no faster in the fade zone than outside; hard-edged probes do', async ( { page } ) => {

	test.setTimeout( 300_000 );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/two-rooms.html' );
	await page.waitForFunction( () => typeof window.runSeam === 'function' );
	const blended = await page.evaluate( () => window.runSeam( false ) ) as SeamResult;
	const hard = await page.evaluate( () => window.runSeam( true ) ) as SeamResult;
	console.log( `seam: blended in zone ${blended.maxInZone.toFixed( 3 )} vs outside ${blended.maxOutside.toFixed( 3 )}; hard edges in zone ${hard.maxInZone.toFixed( 3 )} vs outside ${hard.maxOutside.toFixed( 3 )} (${blended.steps} steps)` );
	console.log( `blended: ${blended.changes.map( ( c ) => c.toFixed( 2 ) ).join( ' ' )}\nhard:    ${hard.changes.map( ( c ) => c.toFixed( 2 ) ).join( ' ' )}` );
	expect( problems.errors ).toEqual( [] );
	expect( blended.maxInZone ).toBeLessThanOrEqual( blended.maxOutside );
	// Negative control: the hard switch at the doorway is caught by the same measure.
	expect( hard.maxInZone ).toBeGreaterThan( 1.5 * hard.maxOutside );

} );

for ( const material of [ 'basic', 'standard' ] as const ) {

	test( `fallback (${material}): the share no probe takes is the fallback environment's`, async ( { page } ) => {

		test.setTimeout( 240_000 );
		const problems = await watchPage( page );
		await page.goto( '/tests/browser/pages/two-rooms.html' );
		await page.waitForFunction( () => typeof window.runFallback === 'function' );
		const result = await page.evaluate( ( m ) => window.runFallback( m ), material ) as FallbackResult;
		console.log( `fallback ${material}: ${result.considered} pixels, ${result.mixed} mixing probe and fallback; max error ${result.maxError.toFixed( 2 )}/255; without the fallback within 2/255 at ${( result.withoutWithin * 100 ).toFixed( 1 )}%` );
		expect( problems.errors ).toEqual( [] );
		expect( result.considered ).toBeGreaterThan( 2000 );
		expect( result.mixed ).toBeGreaterThan( 0.5 * result.considered );
		expect( result.maxError ).toBeLessThanOrEqual( 2 );
		// Negative control: the same group without a fallback (that share black) fails the comparison.
		expect( result.withoutWithin ).toBeLessThan( 0.5 );

	} );

}
