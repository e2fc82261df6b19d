// The WebGL entry's window shadow oracle (shadows.spec.ts), run against three-local-cubemap/webgpu
// on WebGPURenderer (WebGL2 backend): the same room, lights, softness, verdict, thresholds and
// negative control (shadowOracleJudge.ts), one page, one capture.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import { ORACLE_LIGHT, ORACLE_MOVED_LIGHT, ORACLE_SOFTNESS, judgeShadowOracle } from './shadowOracleJudge.js';
import { ORACLE_ROOM, compareLitDark, type Vec3 } from '../oracle/shadowRoom.js';

test( 'soft shadows on WebGPURenderer: a node material\'s floor against the analytic window visibility; the uncorrected lookup is not', async ( { page } ) => {

	test.setTimeout( 200_000 );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-shadow-oracle.html' );
	await page.waitForFunction( () => document.title === 'ready' );
	const result = await page.evaluate( ( [ a, b, s ] ) => window.runNodeShadowOracle( [ a, b ], s ),
		[ ORACLE_LIGHT, ORACLE_MOVED_LIGHT, ORACLE_SOFTNESS ] as [ Vec3, Vec3, number ] );

	// The coverage capture: alpha 0 through the window (over an opaque background), 1 on a wall.
	console.log( `WebGPU coverage at C: towards the window ${result.coverageProbe.window.toFixed( 3 )}, towards a wall ` +
		`${result.coverageProbe.wall.toFixed( 3 )}` );
	expect( result.coverageProbe.window ).toBeLessThan( 0.01 );
	expect( result.coverageProbe.wall ).toBeGreaterThan( 0.99 );

	judgeShadowOracle( result, 'WebGPU' );
	// A standard floor (the WebGL spec's "oracle on a standard floor"): the same agreement.
	const standard = compareLitDark( ORACLE_ROOM, result.standard, ORACLE_LIGHT, ORACLE_SOFTNESS );
	console.log( `WebGPU shadow oracle, standard floor: corrected ${( 100 * standard.agreement ).toFixed( 2 )}%` );
	expect( standard.agreement ).toBeGreaterThanOrEqual( 0.97 );
	// Only the named lights (shadows.spec.ts's thresholds): a light behind the solid wall.
	console.log( `WebGPU light behind the solid wall: mean visibility ${result.otherWhenUnnamed.toFixed( 4 )} unnamed, ` +
		`${result.otherWhenNamed.toFixed( 4 )} named` );
	expect( result.otherWhenUnnamed ).toBeGreaterThan( 0.99 );
	expect( result.otherWhenNamed, 'control: the same light named is blocked by the wall' ).toBeLessThan( 0.02 );
	expect( problems.errors ).toEqual( [] );

} );
