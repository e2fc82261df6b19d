// The two-room oracle and the blend zone of the WebGL entry, run against three-local-cubemap/webgpu
// on WebGPURenderer (WebGL2 backend), one page load: the same scene, CPU trace and judges
// (pages/twoRoomsScene.ts); the other room's probe alone and the reversed blend order are the
// negative controls. Smaller than the WebGL page (256×192, 64² cubemaps), the same thresholds.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { TwoRoomResult } from './pages/twoRoomsScene.js';
import type { NodeBlendZoneResult, NodeGroupUniformsResult, NodeTwoRoomVariant } from './pages/webgpu-two-rooms.js';

test( 'webgpu groups: two-room oracle (group; other room\'s probe fails), blend zone mix (basic, standard), group of one, moves are uniforms', async ( { page } ) => {

	test.setTimeout( 300_000 );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-two-rooms.html' );
	await page.waitForFunction( () => document.title === 'ready', undefined, { timeout: 120_000 } );
	const run = ( v: NodeTwoRoomVariant ) => page.evaluate( ( variant ) => window.runNodeTwoRooms( variant ), v ) as Promise<TwoRoomResult>;

	for ( const room of [ 0, 1 ] ) {

		// The group against the CPU trace of both rooms (the room's own probe alone scores 100% too,
		// measured; left out to save browser time: the group is judged by the trace itself).
		const grouped = await run( { room, binding: 'group' } );
		const other = await run( { room, binding: 'other' } );
		const pct = ( r: TwoRoomResult ) => `${( r.fraction * 100 ).toFixed( 2 )}%`;
		console.log( `room ${room}: group ${pct( grouped )} of ${grouped.considered} (${grouped.throughDoor} through the doorway left out), ` +
			`other room's probe ${pct( other )}` );
		expect.soft( grouped.considered, `room ${room}` ).toBeGreaterThan( 3000 );
		expect.soft( grouped.fraction, `room ${room}: group` ).toBeGreaterThanOrEqual( 0.99 );
		// Negative control: the other room's probe alone fails the same oracle.
		expect.soft( other.fraction, `room ${room}: other room's probe (negative control)` ).toBeLessThan( 0.3 );

	}

	for ( const kind of [ 'basic', 'standard' ] as const ) {

		const r = await page.evaluate( ( k ) => window.runNodeBlendZone( k ), kind ) as NodeBlendZoneResult;
		console.log( `blend zone ${kind}: ${r.considered} px, ${r.mixed} mixing both; max error ${r.maxError.toFixed( 2 )}/255; probes differ ` +
			`by up to ${r.probeContrast}; reversed order within 2/255 at ${( r.reversedWithin * 100 ).toFixed( 1 )}%; group of one vs its probe ` +
				`${r.groupOfOne}/255` );
		expect.soft( r.considered, kind ).toBeGreaterThan( 2000 );
		expect.soft( r.mixed, kind ).toBeGreaterThan( 0.8 * r.considered );
		expect.soft( r.probeContrast, kind ).toBeGreaterThan( 100 );
		expect.soft( r.maxError, `${kind}: the documented mix` ).toBeLessThanOrEqual( 2 );
		// Negative control: the other blend order's mix is rejected by the same comparison.
		expect.soft( r.reversedWithin, `${kind}: reversed order (negative control)` ).toBeLessThan( 0.5 );
		expect.soft( r.groupOfOne, `${kind}: a group of one is its probe` ).toBe( 0 );

	}

	const u = await page.evaluate( () => window.runNodeGroupUniforms() ) as NodeGroupUniformsResult;
	console.log( `group uniforms: builds ${u.buildsBefore} → ${u.buildsAfter}, programs ${u.programsBefore} → ${u.programsAfter}; image ` +
		`change by the add ${u.addChange.toFixed( 2 )}, by the move ${u.moveChange.toFixed( 2 )}` );
	expect.soft( u.buildsBefore ).toBeGreaterThanOrEqual( 1 );
	expect.soft( u.buildsAfter, 'no node build when a probe joins and moves' ).toBe( u.buildsBefore );
	expect.soft( u.programsAfter, 'no program either' ).toBe( u.programsBefore );
	expect.soft( u.addChange, 'the joining probe shows' ).toBeGreaterThan( 0.5 );
	expect.soft( u.moveChange, 'the move shows' ).toBeGreaterThan( 0.2 );
	expect( problems.errors ).toEqual( [] );

} );
