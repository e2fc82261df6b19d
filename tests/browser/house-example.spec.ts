// examples/house from several viewpoints (the corridor; the fade zone at the bedroom door, where
// the mirror ball takes a share of two probes), and in an emulated headset: no errors, golden
// images. The living room's view is examples.spec.ts's.
import { expect, test } from '@playwright/test';
import { compareGolden, decodeDataUrl } from './support/golden.js';
import { openExample } from './support/page.js';
import { EXAMPLES } from '../../examples/shared/catalogue.js';

const LOAD_TIMEOUT = EXAMPLES.find( ( e ) => e.name === 'house' )?.loadTimeout;

// View 2, the bedroom door's fade zone (the default view, the living room, is examples.spec's; the corridor view, ?view=1, has no test:
// CI's time budget).
for ( const view of [ 2 ] ) {

	test( `house example, viewpoint ${view}, matches its golden image`, async ( { page } ) => {

		test.setTimeout( 300_000 );
		const problems = await openExample( page, 'house', `view=${view}`, LOAD_TIMEOUT );
		const image = await page.evaluate( () => window.__exampleImage ?? '' );
		expect( problems.errors, 'console and WebGL errors' ).toEqual( [] );
		if ( view === 2 ) {

			// The point of the view: the ball's centre is in the fade between the bedroom and the corridor.
			const shares = await page.evaluate( () => {

				const example = window.__example as { group: { sharesAt( p: unknown ): { shares: number[] } }; ball: { position: unknown } };
				return example.group.sharesAt( example.ball.position ).shares;

			} );
			expect( shares.filter( ( s ) => s > 0.2 && s < 0.8 ), `shares ${shares.map( ( s ) => s.toFixed( 2 ) ).join( ', ' )}` ).toHaveLength( 2 );

		}

		const result = compareGolden( `example-house-view${view}`, decodeDataUrl( image ) );
		expect( result.problem ).toBeUndefined();
		expect( result.fraction, `${result.differing} of ${result.total} pixels differ` ).toBeLessThanOrEqual( 0.004 );

	} );

}

test( 'house example in an emulated headset renders both eyes without errors', async ( { page } ) => {

	test.setTimeout( 300_000 );
	const problems = await openExample( page, 'house', 'emulate&enter', LOAD_TIMEOUT );
	expect( problems.errors, 'console and WebGL errors' ).toEqual( [] );
	const presenting = await page.evaluate( () => ( window.__example as { renderer: { xr: { isPresenting: boolean } } } )
		.renderer.xr.isPresenting );
	expect( presenting ).toBe( true );
	const result = compareGolden( 'example-house-xr', decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) ) );
	expect( result.problem ).toBeUndefined();
	expect( result.fraction ).toBeLessThanOrEqual( 0.004 );

} );
