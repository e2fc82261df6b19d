// StereoReflector on WebGPURenderer (WebGL2 backend) in an emulated headset with multiview: both
// eyes' reflections rendered in ONE multiview pass into a two-layer texture, and each eye's view
// (read from its layer of the XR projection layer) shows the marker's reflection where the
// mirrored, projected marker says. How the headless multiview harness works, and what it patches:
// tests/browser/pages/multiviewHeadset.ts. A second harness without a session (a multiview
// ArrayCamera into a multiview output target: no layers polyfill) must agree. Every check has a
// variant it must reject.
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { centroid, isRed, mirrorAcross, projectToCanvas, type EyeCamera } from './support/xrStereo.js';
import { watchPage } from './support/page.js';

const VIEWPORT = { width: 512, height: 256 };

type MVTest = Window[ '__mvTest' ];

async function openPage( page: Page, query: string ) {

	await page.setViewportSize( VIEWPORT );
	const problems = await watchPage( page );
	await page.goto( `/tests/browser/pages/webgpu-multiview.html${query}` );
	await page.waitForFunction( () => window.__mvTestReady === true, null, { timeout: 90_000 } );
	return problems;

}

/** Eye `index`'s image of the last frame, as a PNG-shaped object for centroid(). */
async function view( page: Page, index: number ): Promise<PNG> {

	const v = await page.evaluate( ( i ) => window.__mvTest.view( i ), index );
	const png = new PNG( { width: v.width, height: v.height } );
	Buffer.from( v.data, 'base64' ).copy( png.data );
	return png;

}

/** Per eye: the marker's reflection's column error against the mirrored, projected marker. */
async function columnErrors( page: Page ): Promise<{ errors: number[]; counts: number[]; expected: number[] }> {

	const cameras = await page.evaluate( () => window.__mvTest.eyes() ) as EyeCamera[];
	expect( cameras ).toHaveLength( 2 );
	const plane = await page.evaluate( () => window.__mvTest.mirrorPlane() );
	const image = mirrorAcross( await page.evaluate( () => window.__mvTest.markerPosition() ), plane );
	const errors: number[] = [], counts: number[] = [], expected: number[] = [];
	for ( let i = 0; i < 2; i ++ ) {

		const png = await view( page, i );
		const at = projectToCanvas( image, cameras[ i ], png.height );
		const blob = centroid( png, { x0: 0, x1: png.width, y0: 0, y1: png.height }, isRed );
		errors.push( Math.abs( blob.x - at.x ) );
		counts.push( blob.count );
		expected.push( at.x );

	}

	return { errors, counts, expected };

}

const frames = ( page: Page, n: number ) => page.evaluate( ( count ) => window.__mvTest.frames( count ), n );
const info = ( page: Page ) => page.evaluate( () => window.__mvTest.info() ) as Promise<ReturnType<MVTest[ 'info' ]>>;

function note( text: string ): void {

	test.info().annotations.push( { type: 'measured', description: text } );
	console.log( text );

}

test( 'WebGPU StereoReflector under multiview: one pass for both eyes, each eye\'s reflection within 1.5 px; a shared layer misses in the right eye; no pass for a mirror no eye sees; dispose frees all', async ( { page } ) => {

	const problems = await openPage( page, '' );
	let start: Record<string, number> = {};
	let during: Record<string, number> = {};

	await test.step( 'three engages multiview in the emulated session', async () => {

		await page.evaluate( () => window.__mvTest.enter() );
		// The baseline: the session's own targets, an empty scene.
		await frames( page, 2 );
		start = await page.evaluate( () => window.__mvTest.memory() );
		await page.evaluate( () => window.__mvTest.build( 'front' ) );
		await frames( page, 3 );
		expect( await page.evaluate( () => window.__mvTest.xrState() ) ).toEqual( { useMultiview: true, targetDepth: 2, targetMultiview: true, multiViewCamera: true, hasFeature: true } );

	} );

	await test.step( 'per-eye oracle: each eye\'s layer shows the reflection where the mirrored marker projects', async () => {

		const { reflectionDraws } = await frames( page, 2 );
		during = await page.evaluate( () => window.__mvTest.memory() );
		expect( await info( page ), 'one multiview pass renders both eyes' ).toEqual( { passes: 1, views: 2, skipped: 0, multiview: true } );
		expect( reflectionDraws, 'draws into the reflection target (marker and wall, each once for both views)' ).toBe( 2 );

		const own = await columnErrors( page );
		for ( const count of own.counts ) expect( count, 'the reflection shows in both eyes' ).toBeGreaterThan( 4 );
		expect( Math.abs( own.expected[ 0 ] - own.expected[ 1 ] ), 'the two eyes\' expected columns differ' ).toBeGreaterThan( 5 );

		await page.evaluate( () => window.__mvTest.shareLeftLayer( true ) );
		await frames( page, 2 );
		const shared = await columnErrors( page );
		await page.evaluate( () => window.__mvTest.shareLeftLayer( false ) );

		note( `multiview: column error L ${own.errors[ 0 ].toFixed( 2 )} px, R ${own.errors[ 1 ].toFixed( 2 )} px; one shared layer: L ${shared.errors[ 0 ].toFixed( 2 )} px, R ${shared.errors[ 1 ].toFixed( 2 )} px; expected columns L ${own.expected[ 0 ].toFixed( 2 )}, R ${own.expected[ 1 ].toFixed( 2 )}` );
		expect( own.errors[ 0 ], 'left eye' ).toBeLessThan( 1.5 );
		expect( own.errors[ 1 ], 'right eye' ).toBeLessThan( 1.5 );
		expect( shared.errors[ 0 ], 'shared layer: the left eye is still right' ).toBeLessThan( 1.5 );
		expect( shared.counts[ 1 ], 'shared layer: the right eye shows a marker' ).toBeGreaterThan( 4 );
		expect( shared.errors[ 1 ], 'shared layer: the right eye misses' ).toBeGreaterThan( 1.5 );

	} );

	await test.step( 'a mirror no eye sees gets no pass and no draw', async () => {

		for ( const placement of [ 'behind', 'backfacing' ] as const ) {

			await page.evaluate( ( p ) => window.__mvTest.build( p ), placement );
			const { reflectionDraws } = await frames( page, 2 );
			expect( { ...( await info( page ) ), reflectionDraws }, placement ).toEqual( { passes: 0, views: 0, skipped: 2, multiview: false, reflectionDraws: 0 } );

		}

	} );

	await test.step( 'dispose returns renderer.info.memory to its start', async () => {

		const end = await page.evaluate( () => window.__mvTest.disposeAll() );
		await page.evaluate( () => window.__mvTest.exit() );
		note( `memory at start ${JSON.stringify( start )}, after dispose ${JSON.stringify( end )}` );
		expect( during.textures, 'the check sees the mirror\'s textures while it lives' ).toBeGreaterThan( start.textures );
		expect( end ).toEqual( start );

	} );

	await test.step( 'second harness, no session: a multiview ArrayCamera into a multiview target gives the same per-eye reflections', async () => {

		await page.evaluate( () => window.__mvTest.build( 'front' ) );
		const offline = async () => {

			const { eyes, info: passes } = await page.evaluate( () => window.__mvTest.offline() );
			const plane = await page.evaluate( () => window.__mvTest.mirrorPlane() );
			const image = mirrorAcross( await page.evaluate( () => window.__mvTest.markerPosition() ), plane );
			const out = [];
			for ( let i = 0; i < 2; i ++ ) {

				const v = await page.evaluate( ( index ) => window.__mvTest.offlineView( index ), i );
				const png = new PNG( { width: v.width, height: v.height } );
				Buffer.from( v.data, 'base64' ).copy( png.data );
				const blob = centroid( png, { x0: 0, x1: png.width, y0: 0, y1: png.height }, isRed );
				out.push( { error: Math.abs( blob.x - projectToCanvas( image, eyes[ i ] as EyeCamera, png.height ).x ), count: blob.count } );

			}

			return { out, passes };

		};

		const own = await offline();
		await page.evaluate( () => window.__mvTest.shareLeftLayer( true ) );
		const shared = await offline();
		note( `no session: column error L ${own.out[ 0 ].error.toFixed( 2 )} px, R ${own.out[ 1 ].error.toFixed( 2 )} px; one shared layer: R ${shared.out[ 1 ].error.toFixed( 2 )} px` );
		expect( own.passes, 'one multiview pass' ).toEqual( { passes: 1, views: 2, skipped: 0, multiview: true } );
		for ( const eye of own.out ) {

			expect( eye.count, 'the reflection shows' ).toBeGreaterThan( 4 );
			expect( eye.error ).toBeLessThan( 1.5 );

		}

		expect( shared.out[ 1 ].count ).toBeGreaterThan( 4 );
		expect( shared.out[ 1 ].error, 'shared layer: the right eye misses' ).toBeGreaterThan( 1.5 );

	} );

	// three's renders (the reflection passes included) raise no WebGL error. Between frames the
	// layers polyfill clears a framebuffer with no attachments (GL_INVALID_FRAMEBUFFER_OPERATION,
	// logged by Chromium as a warning): counted apart, not three's.
	note( `WebGL errors between frames (the layers polyfill's, not three's): ${( await page.evaluate( () => window.__mvTest.outsideErrors() ) ).length}` );
	expect( await page.evaluate( () => window.__mvTest.errors() ), 'WebGL errors in three\'s renders' ).toEqual( [] );
	expect( problems.errors ).toEqual( [] );

} );
