// Combined mode of the WebGPU StereoReflector, with a probe and with a group, against a CPU trace
// of the mirrored rays: the planar pass where the mirror sees the dynamic ball, the probe's
// corrected lookup of the room elsewhere. Negative control: the probe off (the room goes missing).
// The planar check sees rows as well as columns: it caught the reflection sampled upside down on the
// WebGL2 backend (66% of the ball's pixels, the image mirrored about the view's centre row).
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { CombinedResult, DeviceLossResult } from './pages/webgpu-combined.js';

test( 'webgpu combined mode: planar where the mirror sees the dynamic ball, the probe (or group) elsewhere; without the probe the room is missing; a lost device comes back by a new renderer and a re-bake', async ( { page } ) => {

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
		console.log( `${mode}: planar ${( planar * 100 ).toFixed( 1 )}% of ${r.planarConsidered}, static ${( still * 100 ).toFixed( 1 )}% of ` +
			`${r.staticConsidered}` );
		expect.soft( r.planarConsidered, mode ).toBeGreaterThan( 150 );
		expect.soft( r.staticConsidered, mode ).toBeGreaterThan( 3000 );
		expect.soft( planar, `${mode}: the ball, from the planar pass` ).toBeGreaterThanOrEqual( 0.98 );
		if ( mode === 'off' ) expect.soft( still, 'off: without the probe the room is missing (negative control)' ).toBeLessThan( 0.1 );
		else expect.soft( still, `${mode}: the room, from the probe` ).toBeGreaterThanOrEqual( 0.95 );

	}

	// A lost device (WebGL2 backend): three r187 never restores that renderer; a new renderer
	// and the probe's re-bake give the image of before; without the re-bake (the control) not.
	const loss = await page.evaluate( () => window.runDeviceLoss() ) as DeviceLossResult;
	console.log( `device loss: onDeviceLost got ${loss.lostApi}; new renderer vs before: after the re-bake ${loss.afterRebake}/255, ` +
		`without it ${loss.withoutRebake}/255` );
	expect.soft( loss.lostApi ).toBe( 'WebGL' );
	expect.soft( loss.afterRebake, 'the re-baked probe gives the image of before' ).toBeLessThanOrEqual( 1 );
	expect.soft( loss.withoutRebake, 'without the re-bake the room is missing (negative control)' ).toBeGreaterThan( 100 );
	expect( problems.errors ).toEqual( [] );

} );
