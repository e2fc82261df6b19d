// StereoReflector on WebGPURenderer (WebGL2 backend) in an emulated headset with multiview: both
// eyes' reflections rendered in ONE multiview pass into a two-layer texture, and each eye's view
// (read from its layer of the XR projection layer) shows the marker's reflection where the
// mirrored, projected marker says, in column AND row (a row check catches an upside-down
// reflection, which a column check cannot see). How the headless multiview harness works, and what it patches:
// tests/browser/pages/multiviewHeadset.ts. A second harness without a session (a multiview
// ArrayCamera into a multiview output target: no layers polyfill) must agree. Every check has a
// variant it must reject.
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { mirrorAcross, redBlobMiss, type BlobMiss, type EyeCamera } from './support/xrStereo.js';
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

/** Per eye: how far the marker's reflection is from the mirrored, projected marker (column and row). */
async function markerMisses( page: Page ): Promise<BlobMiss[]> {

	const cameras = await page.evaluate( () => window.__mvTest.eyes() ) as EyeCamera[];
	expect( cameras ).toHaveLength( 2 );
	const plane = await page.evaluate( () => window.__mvTest.mirrorPlane() );
	const image = mirrorAcross( await page.evaluate( () => window.__mvTest.markerPosition() ), plane );
	const misses: BlobMiss[] = [];
	for ( let i = 0; i < 2; i ++ ) misses.push( redBlobMiss( await view( page, i ), image, cameras[ i ] ) );
	return misses;

}

const px = ( m: BlobMiss ) => `${m.dx.toFixed( 2 )}/${m.dy.toFixed( 2 )}`;

const frames = ( page: Page, n: number ) => page.evaluate( ( count ) => window.__mvTest.frames( count ), n );
const info = ( page: Page ) => page.evaluate( () => window.__mvTest.info() ) as Promise<ReturnType<MVTest[ 'info' ]>>;

function note( text: string ): void {

	test.info().annotations.push( { type: 'measured', description: text } );
	console.log( text );

}

test( 'WebGPU StereoReflector under multiview: one pass for both eyes, each eye\'s reflection within 1.5 px in column and row; a shared layer misses in the right eye, the texture matrix of before the fix misses the rows; no pass for a mirror no eye sees; dispose frees all', async ( { page } ) => {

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
		expect( await page.evaluate( () => window.__mvTest.xrState() ) )
			.toEqual( { useMultiview: true, targetDepth: 2, targetMultiview: true, multiViewCamera: true, hasFeature: true } );

	} );

	await test.step( 'per-eye oracle: each eye\'s layer shows the reflection where the mirrored marker projects', async () => {

		const { reflectionDraws } = await frames( page, 2 );
		during = await page.evaluate( () => window.__mvTest.memory() );
		expect( await info( page ), 'one multiview pass renders both eyes' ).toEqual( { passes: 1, views: 2, skipped: 0, multiview: true } );
		expect( reflectionDraws, 'draws into the reflection target (marker and wall, each once for both views)' ).toBe( 2 );

		const own = await markerMisses( page );
		for ( const m of own ) expect( m.count, 'the reflection shows in both eyes' ).toBeGreaterThan( 4 );
		expect( Math.abs( own[ 0 ].expected.x - own[ 1 ].expected.x ), 'the two eyes\' expected columns differ' ).toBeGreaterThan( 5 );

		await page.evaluate( () => window.__mvTest.shareLeftLayer( true ) );
		await frames( page, 2 );
		const shared = await markerMisses( page );
		await page.evaluate( () => window.__mvTest.shareLeftLayer( false ) );

		await page.evaluate( () => window.__mvTest.textureMatrixBeforeFix( true ) );
		await frames( page, 2 );
		const beforeFix = await markerMisses( page );
		await page.evaluate( () => window.__mvTest.textureMatrixBeforeFix( false ) );

		note( `multiview: miss column/row L ${px( own[ 0 ] )} px, R ${px( own[ 1 ] )} px; one shared layer: L ${px( shared[ 0 ] )}, R ` +
			`${px( shared[ 1 ] )}; texture matrix before the fix: L ${px( beforeFix[ 0 ] )}, R ${px( beforeFix[ 1 ] )}; expected L ` +
				`(${own[ 0 ].expected.x.toFixed( 2 )}, ${own[ 0 ].expected.y.toFixed( 2 )}), R (${own[ 1 ].expected.x.toFixed( 2 )}, ` +
					`${own[ 1 ].expected.y.toFixed( 2 )})` );
		for ( const [ i, eye ] of [ 'left eye', 'right eye' ].entries() ) {

			expect( own[ i ].dx, `${eye}: column` ).toBeLessThan( 1.5 );
			expect( own[ i ].dy, `${eye}: row` ).toBeLessThan( 1.5 );
			expect( beforeFix[ i ].count, `before the fix: the ${eye} shows a marker` ).toBeGreaterThan( 4 );
			expect( beforeFix[ i ].dy, `before the fix: the ${eye}'s row misses` ).toBeGreaterThan( 1.5 );

		}

		expect( shared[ 0 ].dx, 'shared layer: the left eye is still right' ).toBeLessThan( 1.5 );
		expect( shared[ 1 ].count, 'shared layer: the right eye shows a marker' ).toBeGreaterThan( 4 );
		expect( shared[ 1 ].dx, 'shared layer: the right eye misses' ).toBeGreaterThan( 1.5 );

	} );

	await test.step( 'a mirror no eye sees gets no pass and no draw', async () => {

		for ( const placement of [ 'behind', 'backfacing' ] as const ) {

			await page.evaluate( ( p ) => window.__mvTest.build( p ), placement );
			const { reflectionDraws } = await frames( page, 2 );
			expect( { ...( await info( page ) ), reflectionDraws }, placement )
				.toEqual( { passes: 0, views: 0, skipped: 2, multiview: false, reflectionDraws: 0 } );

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
			const out: BlobMiss[] = [];
			for ( let i = 0; i < 2; i ++ ) {

				const v = await page.evaluate( ( index ) => window.__mvTest.offlineView( index ), i );
				const png = new PNG( { width: v.width, height: v.height } );
				Buffer.from( v.data, 'base64' ).copy( png.data );
				out.push( redBlobMiss( png, image, eyes[ i ] as EyeCamera ) );

			}

			return { out, passes };

		};

		const own = await offline();
		await page.evaluate( () => window.__mvTest.shareLeftLayer( true ) );
		const shared = await offline();
		note( `no session: miss column/row L ${px( own.out[ 0 ] )} px, R ${px( own.out[ 1 ] )} px; ` +
			`one shared layer: R ${px( shared.out[ 1 ] )}` );
		expect( own.passes, 'one multiview pass' ).toEqual( { passes: 1, views: 2, skipped: 0, multiview: true } );
		for ( const eye of own.out ) {

			expect( eye.count, 'the reflection shows' ).toBeGreaterThan( 4 );
			expect( eye.dx, 'column' ).toBeLessThan( 1.5 );
			expect( eye.dy, 'row' ).toBeLessThan( 1.5 );

		}

		expect( shared.out[ 1 ].count ).toBeGreaterThan( 4 );
		expect( shared.out[ 1 ].dx, 'shared layer: the right eye misses' ).toBeGreaterThan( 1.5 );

	} );

	// three's renders (the reflection passes included) raise no WebGL error. Between frames the
	// layers polyfill clears a framebuffer with no attachments (GL_INVALID_FRAMEBUFFER_OPERATION,
	// logged by Chromium as a warning): counted apart, not three's.
	note( 'WebGL errors between frames (the layers polyfill\'s, not three\'s): ' +
		`${( await page.evaluate( () => window.__mvTest.outsideErrors() ) ).length}` );
	expect( await page.evaluate( () => window.__mvTest.errors() ), 'WebGL errors in three\'s renders' ).toEqual( [] );
	expect( problems.errors ).toEqual( [] );

} );
