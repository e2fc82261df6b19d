// Two rooms, a probe in each: a mirror sphere deep inside a room matches that room's CPU ray
// trace; the other room's probe alone, the negative control, fails the same oracle.
import { expect, test as base, type Page } from '@playwright/test';
import { watchPage, type PageProblems } from './support/page.js';
import type { BlendZoneResult, FallbackResult, MixResult, SeamResult, TwoRoomResult, TwoRoomVariant } from './pages/two-rooms.js';

/**
 * One page per worker for the whole file: it captures the two rooms' probes once (captures are
 * slow on a CPU rasterizer), and every test renders its own objects in that world.
 */
const test = base.extend<object, { rooms: { page: Page; problems: PageProblems } }>( {
	rooms: [ async ( { browser }, use, workerInfo ) => {

		const page = await browser.newPage( { baseURL: workerInfo.project.use.baseURL, viewport: workerInfo.project.use.viewport } );
		const problems = await watchPage( page );
		await page.goto( '/tests/browser/pages/two-rooms.html' );
		await page.waitForFunction( () => document.title === 'ready' );
		await use( { page, problems } );
		await page.close();

	}, { scope: 'worker' } ],
} );

for ( const room of [ 0, 1 ] ) {

	test( `two-room oracle: mirror sphere in the ${room === 0 ? 'west' : 'east'} room`, async ( { rooms } ) => {

		const { page, problems } = rooms;
		test.setTimeout( 240_000 );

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

	test( `two-room oracle through a group: mirror sphere deep in the ${room === 0 ? 'west' : 'east'} room matches that room's trace`, async ( { rooms } ) => {

		const { page, problems } = rooms;
		test.setTimeout( 240_000 );
		const grouped = await page.evaluate( ( v ) => window.runTwoRooms( v ), { room, binding: 'group' } as TwoRoomVariant ) as TwoRoomResult;
		console.log( `room ${room}: group ${( grouped.fraction * 100 ).toFixed( 2 )}% of ${grouped.considered}` );
		expect( problems.errors ).toEqual( [] );
		expect( grouped.considered ).toBeGreaterThan( 3000 );
		expect( grouped.fraction ).toBeGreaterThanOrEqual( 0.99 );

	} );

}

for ( const material of [ 'basic', 'standard' ] as const ) {

	test( `blend zone (${material}): every pixel is the documented mix of the single-probe renders`, async ( { rooms } ) => {

		const { page, problems } = rooms;
		test.setTimeout( 240_000 );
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

	test( `refraction from a group (${material}): the blend zone is the documented mix of the single-probe refractions; deep in each room, that room's probe alone`, async ( { rooms } ) => {

		const { page, problems } = rooms;
		test.setTimeout( 300_000 );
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

// NOT DONE (fixme): this measure finds a real seam in the group, at each probe's projection-box
// face. With the camera moving with the ball (every ball pixel a fixed point of its surface and a
// fixed reflected ray) and the largest mean change of any 6×6 patch of the ball per 2 cm step:
// blended, in the fade zone 254 vs 76 outside; hard edges (the negative control) 204 vs 76. The
// cause: in the recommended layout (influence = box grown by blendDistance) a probe is used in
// the fade outside its own box, where localCubemapCorrectDirection falls back to the
// uncorrected direction; the lookup jumps where the fragment crosses the box face (x = 0).
// Dropping the containment select in the group's correction (tried, not committed: it changes
// what "the probe alone" gives outside its box, and the single-probe rule is unit-tested) takes
// the mean change in the zone from 45 to 16 (13 outside), but the patch measure still peaks in
// the doorway (149 vs 76): fragments at a box face whose reflection leaves the box right there
// sweep the captured doorway edge at the ball's own speed, blend or not. Until the correction is
// continuous at the box faces and the measure separates that doorway parallax, skipped, not passing.
test.fixme( 'no seam: a mirror ball moving through the doorway changes no faster in the fade zone than outside it; hard-edged probes do', async ( { rooms } ) => {

	const { page, problems } = rooms;
	test.setTimeout( 400_000 );
	const blended = await page.evaluate( () => window.runSeam( false ) ) as SeamResult;
	const hard = await page.evaluate( () => window.runSeam( true ) ) as SeamResult;
	const largest = ( result: SeamResult, key: 'mean' | 'max' | 'patch', inZone: boolean ) => Math.max( ...result.steps.filter( ( s ) => s.inZone === inZone ).map( ( s ) => s[ key ] ) );
	for ( const key of [ 'mean', 'max', 'patch' ] as const ) {

		console.log( `seam ${key}: blended in zone ${largest( blended, key, true ).toFixed( 2 )} vs outside ${largest( blended, key, false ).toFixed( 2 )}; hard in zone ${largest( hard, key, true ).toFixed( 2 )} vs outside ${largest( hard, key, false ).toFixed( 2 )}` );

	}

	console.log( `${blended.pixels} ball pixels, ${blended.steps.length} steps\nblended patch: ${blended.steps.map( ( s ) => `${s.x.toFixed( 2 )}${s.inZone ? '*' : ''}:${s.patch.toFixed( 1 )}` ).join( ' ' )}\nhard patch:    ${hard.steps.map( ( s ) => s.patch.toFixed( 1 ) ).join( ' ' )}` );
	expect( problems.errors ).toEqual( [] );
	expect( blended.pixels ).toBeGreaterThan( 5000 );
	expect( largest( blended, 'patch', true ) ).toBeLessThanOrEqual( largest( blended, 'patch', false ) );
	// Negative control: the hard switch at the doorway is caught by the same measure.
	expect( largest( hard, 'patch', true ) ).toBeGreaterThan( 1.5 * largest( hard, 'patch', false ) );

} );

for ( const material of [ 'basic', 'standard' ] as const ) {

	test( `fallback (${material}): the share no probe takes is the fallback environment's`, async ( { rooms } ) => {

		const { page, problems } = rooms;
		test.setTimeout( 240_000 );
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
