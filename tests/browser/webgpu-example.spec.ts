// The WebGPU example's frozen lake (?scene=lake; the reflections room is examples.spec.ts's), in one
// page load: the desktop frames, then the emulated Quest 3 (?emulate) with both eyes read from the
// XR layer three drew them into, in one multiview reflection pass. Deterministic frames, no console
// or WebGL errors, no warnings of three.js or this package, golden images.
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { EXAMPLES } from '../../examples/shared/catalogue.js';
import { compareGolden, decodeDataUrl } from './support/golden.js';
import { openExample } from './support/page.js';
import { watchLibraryWarnings } from './support/warnings.js';

const budget = EXAMPLES.find( ( e ) => e.name === 'webgpu' )?.pixelBudget ?? 0;

interface LakeState {
	presenting: boolean;
	multiview: boolean;
	info: { passes: number; views: number; skipped: number; multiview: boolean };
}

async function lakeState( page: import( '@playwright/test' ).Page ): Promise<LakeState> {

	return page.evaluate( () => {

		const example = window.__example as {
			renderer: { xr: { isPresenting: boolean; useMultiview(): boolean } }; lake: { info: LakeState[ 'info' ] };
		};
		return { presenting: example.renderer.xr.isPresenting, multiview: example.renderer.xr.useMultiview(), info: { ...example.lake.info } };

	} );

}

test( 'example webgpu ?scene=lake&emulate: the desktop lake, then both eyes in one multiview reflection pass, each matching its golden image', async ( { page } ) => {

	await page.setViewportSize( { width: 512, height: 256 } );
	const warnings = watchLibraryWarnings( page );
	const problems = await openExample( page, 'webgpu', 'scene=lake&emulate' );
	expect( problems.errors, 'console and WebGL errors' ).toEqual( [] );
	expect( warnings, 'warnings of three.js or three-local-cubemap' ).toEqual( [] );

	await test.step( 'the desktop frames, before the session', async () => {

		const desktop = await page.evaluate( () => ( window.__example as { desktop: { image: string; info: LakeState[ 'info' ] } } ).desktop );
		expect( desktop.info, 'one reflection pass, not multiview' ).toEqual( { passes: 1, views: 1, skipped: 0, multiview: false } );
		const result = compareGolden( 'example-webgpu-lake', decodeDataUrl( desktop.image ) );
		expect( result.problem ).toBeUndefined();
		expect( result.fraction, `${result.differing} of ${result.total} pixels differ` ).toBeLessThanOrEqual( budget );

	} );

	await test.step( 'the emulated headset: both eyes read from the XR layer', async () => {

		expect( await lakeState( page ), 'in XR with multiview: one pass renders both eyes\' reflections' ).toEqual( {
			presenting: true, multiview: true, info: { passes: 1, views: 2, skipped: 0, multiview: true },
		} );
		const png = decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) );
		const image = PNG.sync.read( png );
		expect( [ image.width, image.height ] ).toEqual( [ 512, 256 ] );
		// Two eyes, two different pictures: the halves are not copies of each other.
		let differing = 0;
		for ( let y = 0; y < image.height; y ++ ) for ( let x = 0; x < image.width / 2; x ++ ) {

			const l = ( y * image.width + x ) * 4, r = l + ( image.width / 2 ) * 4;
			if ( Math.abs( image.data[ l ] - image.data[ r ] ) + Math.abs( image.data[ l + 1 ] - image.data[ r + 1 ] ) > 24 ) differing ++;

		}

		expect( differing, 'pixels where the left and right eyes differ' ).toBeGreaterThan( 200 );
		const result = compareGolden( 'example-webgpu-lake-xr', png );
		expect( result.problem ).toBeUndefined();
		expect( result.fraction, `${result.differing} of ${result.total} pixels differ` ).toBeLessThanOrEqual( budget );

	} );

} );
