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

		const run = ( binding: TwoRoomVariant[ 'binding' ] ) => page.evaluate( ( v ) => window.runTwoRooms( v ),
			{ room, binding } ) as Promise<TwoRoomResult>;

		const own = await run( 'own' );
		const other = await run( 'other' );
		console.log( `room ${room}: own probe ${( own.fraction * 100 ).toFixed( 2 )}% of ${own.considered} (${own.throughDoor} through the ` +
			`doorway left out), other room's probe ${( other.fraction * 100 ).toFixed( 2 )}%` );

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
		console.log( `blend zone ${material}: ${result.considered} pixels, ${result.mixed} mixing both probes; max error ` +
			`${result.maxError.toFixed( 2 )}/255; probes differ by up to ${result.probeContrast}; reversed order within 2/255 at ` +
				`${( result.reversedWithin * 100 ).toFixed( 1 )}%` );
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
		const deep = [ 0, 1 ].map( ( room ) => page.evaluate( ( [ m, r ] ) => window.runGroupDeep( m, 'refraction', r ),
			[ material, room ] as const ) as Promise<MixResult> );
		const [ west, east ] = await Promise.all( deep );
		console.log( `refraction blend zone ${material}: ${blend.considered} px, ${blend.mixed} mixing both; max error ` +
			`${blend.maxError.toFixed( 2 )}/255; probes differ by up to ${blend.probeContrast}; reversed order within 2/255 at ` +
				`${( blend.reversedWithin * 100 ).toFixed( 1 )}%` );
		console.log( `refraction deep ${material}: west room vs west probe ${west.maxErrorAlone[ 0 ]}/255, vs east probe ` +
			`${west.maxErrorAlone[ 1 ]}/255; east room vs east probe ${east.maxErrorAlone[ 1 ]}/255, vs west probe ${east.maxErrorAlone[ 0 ]}/255` );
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

// No seam: the ball crosses the doorway in 2 cm steps (see runSeam). Compared with the same
// steps outside the fade (the ball wholly in one room), the fade zone is where each probe alone
// changes fastest too: next to the doorway plane, reflections leaving through the box face sweep
// the captured doorway edge (the east probe alone: 108 per 4×4 patch in the zone, 49 outside it).
// So "outside the blend" is measured on the same steps: each probe alone. The group in the zone
// must change no faster than the faster probe alone does there, and per pixel by no more than the
// probes' own change plus what the fade adds (a share moves by step / blendDistance per step).
test( 'no seam: a mirror ball crossing the doorway changes no faster in the fade zone than each probe alone does there; hard-edged probes do', async ( { rooms } ) => {

	const { page, problems } = rooms;
	test.setTimeout( 240_000 );
	const seam = await page.evaluate( () => window.runSeam() ) as SeamResult;
	const zone = ( series: number[], inZone = true ) => Math.max( ...series.filter( ( _, i ) => seam.inZone[ i ] === inZone ) );
	const alone = Math.max( zone( seam.patch.west ), zone( seam.patch.east ) );
	// |Δ group| ≤ max_i |Δ probe i| + |Δ share| · 255 per pixel (the mix is Σ share_i · probe_i), and 2 for the 8-bit rounding of both.
	const fadeBound = 255 * seam.step / seam.blendDistance + 2;
	const steps = seam.inZone.filter( Boolean ).length;
	console.log( `no seam: ${seam.pixels} ball px, ${steps} of ${seam.inZone.length} steps in the zone; largest patch change in the zone: ` +
		`group ${zone( seam.patch.group ).toFixed( 1 )}, hard ${zone( seam.patch.hard ).toFixed( 1 )}, west alone ` +
			`${zone( seam.patch.west ).toFixed( 1 )}, east alone ${zone( seam.patch.east ).toFixed( 1 )}; outside the zone: group ` +
				`${zone( seam.patch.group, false ).toFixed( 1 )}, west alone ${zone( seam.patch.west, false ).toFixed( 1 )}, east alone ` +
					`${zone( seam.patch.east, false ).toFixed( 1 )}` );
	console.log( `no seam: change beyond the probes' own, in the zone: group ${zone( seam.excess.group ).toFixed( 1 )}, hard ` +
		`${zone( seam.excess.hard ).toFixed( 1 )} (bound ${fadeBound.toFixed( 1 )})` );
	expect( problems.errors ).toEqual( [] );
	expect( seam.pixels ).toBeGreaterThan( 1500 );
	expect( steps ).toBeGreaterThan( 60 );
	expect( zone( seam.patch.group ) ).toBeLessThanOrEqual( alone );
	expect( zone( seam.excess.group ) ).toBeLessThanOrEqual( fadeBound );
	// Negative control: the hard switch at the doorway is rejected by both measures.
	expect( zone( seam.patch.hard ) ).toBeGreaterThan( alone );
	expect( zone( seam.excess.hard ) ).toBeGreaterThan( 10 * fadeBound );

} );

for ( const material of [ 'basic', 'standard' ] as const ) {

	test( `fallback (${material}): the share no probe takes is the fallback environment's`, async ( { rooms } ) => {

		const { page, problems } = rooms;
		test.setTimeout( 240_000 );
		const result = await page.evaluate( ( m ) => window.runFallback( m ), material ) as FallbackResult;
		console.log( `fallback ${material}: ${result.considered} pixels, ${result.mixed} mixing probe and fallback; max error ` +
			`${result.maxError.toFixed( 2 )}/255; without the fallback within 2/255 at ${( result.withoutWithin * 100 ).toFixed( 1 )}%` );
		expect( problems.errors ).toEqual( [] );
		expect( result.considered ).toBeGreaterThan( 2000 );
		expect( result.mixed ).toBeGreaterThan( 0.5 * result.considered );
		expect( result.maxError ).toBeLessThanOrEqual( 2 );
		// Negative control: the same group without a fallback (that share black) fails the comparison.
		expect( result.withoutWithin ).toBeLessThan( 0.5 );

	} );

}
