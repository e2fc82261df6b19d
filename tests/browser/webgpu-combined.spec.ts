// Combined mode of the WebGPU StereoReflector, with a probe and with a group, against a CPU trace
// of the mirrored rays: the planar pass where the mirror sees the dynamic ball, the probe's
// corrected lookup of the room elsewhere. Negative control: the probe off (the room goes missing).
// The planar check sees rows as well as columns: it caught the reflection sampled upside down on the
// WebGL2 backend (66% of the ball's pixels, the image mirrored about the view's centre row).
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { CombinedResult } from './pages/webgpu-combined.js';

test( 'webgpu combined mode: planar where the mirror sees the dynamic ball, the probe (or group) elsewhere; without the probe the room is missing', async ( { page } ) => {

	test.setTimeout( 180_000 );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-combined.html' );
	await page.waitForFunction( () => document.title === 'ready', undefined, { timeout: 120_000 } );
	const run = ( mode: 'probe' | 'group' | 'off' ) => page.evaluate( ( m ) => window.runCombined( m ), mode ) as Promise<CombinedResult>;
	const share = ( matched: number, considered: number ) => considered ? matched / considered : 0;

	for ( const mode of [ 'probe', 'group', 'off' ] as const ) {

		const r = await run( mode );
		const planar = share( r.planarMatched, r.planarConsidered );
		const still = share( r.staticMatched, r.staticConsidered );
		console.log( `${mode}: planar ${( planar * 100 ).toFixed( 1 )}% of ${r.planarConsidered}, static ${( still * 100 ).toFixed( 1 )}% of ${r.staticConsidered}` );
		expect.soft( r.planarConsidered, mode ).toBeGreaterThan( 150 );
		expect.soft( r.staticConsidered, mode ).toBeGreaterThan( 3000 );
		expect.soft( planar, `${mode}: the ball, from the planar pass` ).toBeGreaterThanOrEqual( 0.98 );
		if ( mode === 'off' ) expect.soft( still, 'off: without the probe the room is missing (negative control)' ).toBeLessThan( 0.1 );
		else expect.soft( still, `${mode}: the room, from the probe` ).toBeGreaterThanOrEqual( 0.95 );

	}

	expect( problems.errors ).toEqual( [] );

} );
