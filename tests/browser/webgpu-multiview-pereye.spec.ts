// The fallback of the WebGPU StereoReflector: WebGPURenderer without multiview in the emulated
// headset draws the XR ArrayCamera eye by eye (three's cameraIndex); the mirror renders one pass
// per eye into that eye's layer, and each eye's half of the canvas shows its own reflection where
// the mirrored, projected marker says, in column and row. The same shared-layer control must miss in
// the right eye's column, the texture matrix of before the fix (v up) in both eyes' rows.
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { mirrorAcross, redBlobMiss, type BlobMiss, type EyeCamera } from './support/xrStereo.js';
import { watchPage } from './support/page.js';

test( 'WebGPU StereoReflector without multiview: one pass per eye, each eye\'s reflection within 1.5 px in column and row; a shared layer misses in the right eye, the texture matrix of before the fix misses the rows', async ( { page } ) => {

	await page.setViewportSize( { width: 512, height: 256 } );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-multiview.html?multiview=0' );
	await page.waitForFunction( () => window.__mvTestReady === true, null, { timeout: 90_000 } );

	await page.evaluate( () => window.__mvTest.enter() );
	await page.evaluate( () => window.__mvTest.build( 'front' ) );
	const { reflectionDraws } = await page.evaluate( () => window.__mvTest.frames( 3 ) );
	expect( ( await page.evaluate( () => window.__mvTest.xrState() ) ).useMultiview, 'no multiview' ).toBe( false );
	expect( await page.evaluate( () => window.__mvTest.info() ), 'a pass per eye' )
		.toEqual( { passes: 2, views: 2, skipped: 0, multiview: false } );
	expect( reflectionDraws, 'marker and wall, once per eye' ).toBe( 4 );

	const measure = async () => {

		const cameras = await page.evaluate( () => window.__mvTest.eyes() ) as EyeCamera[];
		const plane = await page.evaluate( () => window.__mvTest.mirrorPlane() );
		const image = mirrorAcross( await page.evaluate( () => window.__mvTest.markerPosition() ), plane );
		const out: BlobMiss[] = [];
		for ( let i = 0; i < 2; i ++ ) {

			const v = await page.evaluate( ( index ) => window.__mvTest.view( index ), i );
			const png = new PNG( { width: v.width, height: v.height } );
			Buffer.from( v.data, 'base64' ).copy( png.data );
			out.push( redBlobMiss( png, image, cameras[ i ] ) );

		}

		return out;

	};

	const own = await measure();
	await page.evaluate( () => window.__mvTest.shareLeftLayer( true ) );
	await page.evaluate( () => window.__mvTest.frames( 2 ) );
	const shared = await measure();
	await page.evaluate( () => window.__mvTest.shareLeftLayer( false ) );
	await page.evaluate( () => window.__mvTest.textureMatrixBeforeFix( true ) );
	await page.evaluate( () => window.__mvTest.frames( 2 ) );
	const beforeFix = await measure();

	const px = ( m: BlobMiss ) => `${m.dx.toFixed( 2 )}/${m.dy.toFixed( 2 )}`;
	const text = `per-eye: miss column/row L ${px( own[ 0 ] )} px, R ${px( own[ 1 ] )} px; one shared layer: L ${px( shared[ 0 ] )}, R ` +
		`${px( shared[ 1 ] )}; texture matrix before the fix: L ${px( beforeFix[ 0 ] )}, R ${px( beforeFix[ 1 ] )}`;
	test.info().annotations.push( { type: 'measured', description: text } );
	console.log( text );
	for ( const [ i, eye ] of [ 'left eye', 'right eye' ].entries() ) {

		expect( own[ i ].count, `${eye}: the reflection shows` ).toBeGreaterThan( 4 );
		expect( own[ i ].dx, `${eye}: column` ).toBeLessThan( 1.5 );
		expect( own[ i ].dy, `${eye}: row` ).toBeLessThan( 1.5 );
		expect( beforeFix[ i ].count, `before the fix: the ${eye} shows a marker` ).toBeGreaterThan( 4 );
		expect( beforeFix[ i ].dy, `before the fix: the ${eye}'s row misses` ).toBeGreaterThan( 1.5 );

	}

	expect( shared[ 0 ].dx, 'shared layer: the left eye is still right' ).toBeLessThan( 1.5 );
	expect( shared[ 1 ].count, 'shared layer: the right eye shows a marker' ).toBeGreaterThan( 4 );
	expect( shared[ 1 ].dx, 'shared layer: the right eye misses' ).toBeGreaterThan( 1.5 );
	expect( await page.evaluate( () => window.__mvTest.errors() ), 'WebGL errors in three\'s renders' ).toEqual( [] );
	expect( problems.errors ).toEqual( [] );

} );
