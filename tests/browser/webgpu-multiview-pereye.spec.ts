// The fallback of the WebGPU StereoReflector: WebGPURenderer without multiview in the emulated
// headset draws the XR ArrayCamera eye by eye (three's cameraIndex); the mirror renders one pass
// per eye into that eye's layer, and each eye's half of the canvas shows its own reflection where
// the mirrored, projected marker says. The same shared-layer control must miss in the right eye.
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { centroid, isRed, mirrorAcross, projectToCanvas, type EyeCamera } from './support/xrStereo.js';
import { watchPage } from './support/page.js';

test( 'WebGPU StereoReflector without multiview: one pass per eye, each eye\'s reflection within 1.5 px; a shared layer misses in the right eye', async ( { page } ) => {

	await page.setViewportSize( { width: 512, height: 256 } );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-multiview.html?multiview=0' );
	await page.waitForFunction( () => window.__mvTestReady === true, null, { timeout: 90_000 } );

	await page.evaluate( () => window.__mvTest.enter() );
	await page.evaluate( () => window.__mvTest.build( 'front' ) );
	const { reflectionDraws } = await page.evaluate( () => window.__mvTest.frames( 3 ) );
	expect( ( await page.evaluate( () => window.__mvTest.xrState() ) ).useMultiview, 'no multiview' ).toBe( false );
	expect( await page.evaluate( () => window.__mvTest.info() ), 'a pass per eye' ).toEqual( { passes: 2, views: 2, skipped: 0, multiview: false } );
	expect( reflectionDraws, 'marker and wall, once per eye' ).toBe( 4 );

	const measure = async () => {

		const cameras = await page.evaluate( () => window.__mvTest.eyes() ) as EyeCamera[];
		const plane = await page.evaluate( () => window.__mvTest.mirrorPlane() );
		const image = mirrorAcross( await page.evaluate( () => window.__mvTest.markerPosition() ), plane );
		const out = [];
		for ( let i = 0; i < 2; i ++ ) {

			const v = await page.evaluate( ( index ) => window.__mvTest.view( index ), i );
			const png = new PNG( { width: v.width, height: v.height } );
			Buffer.from( v.data, 'base64' ).copy( png.data );
			const at = projectToCanvas( image, cameras[ i ], png.height );
			const blob = centroid( png, { x0: 0, x1: png.width, y0: 0, y1: png.height }, isRed );
			out.push( { error: Math.abs( blob.x - at.x ), count: blob.count } );

		}

		return out;

	};

	const own = await measure();
	await page.evaluate( () => window.__mvTest.shareLeftLayer( true ) );
	await page.evaluate( () => window.__mvTest.frames( 2 ) );
	const shared = await measure();

	const text = `per-eye: column error L ${own[ 0 ].error.toFixed( 2 )} px, R ${own[ 1 ].error.toFixed( 2 )} px; one shared layer: L ${shared[ 0 ].error.toFixed( 2 )} px, R ${shared[ 1 ].error.toFixed( 2 )} px`;
	test.info().annotations.push( { type: 'measured', description: text } );
	console.log( text );
	for ( const eye of own ) expect( eye.count, 'the reflection shows in both eyes' ).toBeGreaterThan( 4 );
	expect( own[ 0 ].error, 'left eye' ).toBeLessThan( 1.5 );
	expect( own[ 1 ].error, 'right eye' ).toBeLessThan( 1.5 );
	expect( shared[ 0 ].error, 'shared layer: the left eye is still right' ).toBeLessThan( 1.5 );
	expect( shared[ 1 ].count, 'shared layer: the right eye shows a marker' ).toBeGreaterThan( 4 );
	expect( shared[ 1 ].error, 'shared layer: the right eye misses' ).toBeGreaterThan( 1.5 );
	expect( await page.evaluate( () => window.__mvTest.errors() ), 'WebGL errors in three\'s renders' ).toEqual( [] );
	expect( problems.errors ).toEqual( [] );

} );
