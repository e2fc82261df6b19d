// The Ice Cave demo: its budget, stereo in an emulated headset, the picture's detail and
// contrast, the panel's views, context loss, and disposal. At 1280×720, the README's size.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test as base, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { BUDGET } from '../../examples/ice-cave/budget.js';
import { EXAMPLES } from '../../examples/shared/catalogue.js';
import { compareGolden, decodeDataUrl, GOLDEN_DIR } from './support/golden.js';
import { imageStats, pictureProblems, washOut, type Region } from './support/imageStats.js';
import { openExample, watchPage, type PageProblems } from './support/page.js';

const VIEWPORT = { width: 1280, height: 720 };
// Opening the demo bakes a probe and compiles ~18 programs on a CPU rasterizer: each view (desktop,
// emulated headset) is opened once per worker and shared by the tests of this file, in file order;
// a test that changes the page's state (exposure, panel, context) puts it back.
const LOAD_TIMEOUT = EXAMPLES.find( ( e ) => e.name === 'ice-cave' )!.loadTimeout!;

interface OpenedDemo { page: Page; problems: PageProblems; readyMs: number }

const test = base.extend<object, { desktop: OpenedDemo; headset: OpenedDemo }>( {
	desktop: [ async ( { browser }, use, workerInfo ) => {

		const page = await browser.newPage( { baseURL: workerInfo.project.use.baseURL, viewport: VIEWPORT } );
		await use( await openTimed( page ) );
		await page.close();

	}, { scope: 'worker', timeout: LOAD_TIMEOUT + 60_000 } ],
	headset: [ async ( { browser }, use, workerInfo ) => {

		const page = await browser.newPage( { baseURL: workerInfo.project.use.baseURL, viewport: VIEWPORT } );
		await use( await openTimed( page, 'emulate&enter&ipd=0.3' ) );
		await page.close();

	}, { scope: 'worker', timeout: LOAD_TIMEOUT + 60_000 } ],
} );

test.use( { viewport: VIEWPORT } );
test.beforeEach( () => test.setTimeout( LOAD_TIMEOUT + 120_000 ) );

interface Budget {
	eyes: number; drawCallsPerEye: number; trianglesPerEye: number; programs: number; textureMegabytes: number; shadowMaps: number;
	cubemapsRenderedPerFrame: number;
}

const measure = () => ( window.__example!.budget as () => Budget )();

/** Opens the demo and says how long it took to its last test frame (the page's own clock is frozen). */
async function openTimed( page: Page, query = '' ): Promise<OpenedDemo> {

	const started = Date.now();
	const problems = await openExample( page, 'ice-cave', query, LOAD_TIMEOUT );
	return { page, problems, readyMs: Date.now() - started };

}

function expectWithinBudget( budget: Budget ): void {

	expect( budget.drawCallsPerEye ).toBeLessThanOrEqual( BUDGET.drawCallsPerEye );
	expect( budget.trianglesPerEye ).toBeLessThanOrEqual( BUDGET.trianglesPerEye );
	expect( budget.shadowMaps ).toBeLessThanOrEqual( BUDGET.shadowMaps );
	expect( budget.cubemapsRenderedPerFrame ).toBe( 0 );
	expect( budget.textureMegabytes ).toBeLessThan( BUDGET.textureMegabytes );

}

/** The two eyes of a side-by-side stereo frame. */
const eyes = ( png: PNG ): Region[] => [ { x: 0, y: 0, width: png.width / 2, height: png.height },
	{ x: png.width / 2, y: 0, width: png.width / 2, height: png.height } ];

test( 'the demo stays within the mobile budget on desktop', async ( { desktop } ) => {

	const { page, problems, readyMs } = desktop;
	const budget = await page.evaluate( measure );
	console.log( 'desktop budget', JSON.stringify( budget ), `ready (start-up + 4 test frames) after ${readyMs} ms` );
	expect( problems.errors ).toEqual( [] );
	expect( budget.eyes ).toBe( 1 );
	expectWithinBudget( budget );

} );

test( 'the demo in an emulated headset: both eyes, within budget, matching the golden image', async ( { headset } ) => {

	const { page, problems, readyMs } = headset;
	const state = await page.evaluate( () => ( { presenting: ( window.__example!.renderer as { xr: { isPresenting: boolean } } )
		.xr.isPresenting } ) );
	expect( state.presenting ).toBe( true );
	const image = decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) );
	const budget = await page.evaluate( measure );
	console.log( 'xr budget', JSON.stringify( budget ), `ready after ${readyMs} ms` );
	expect( problems.errors ).toEqual( [] );
	expect( budget.eyes ).toBe( 2 );
	expectWithinBudget( budget );

	// Two different eyes side by side: the halves must not be the same picture.
	const png = PNG.sync.read( image );
	const half = png.width / 2;
	let differing = 0;
	for ( let y = 0; y < png.height; y ++ ) for ( let x = 0; x < half; x ++ ) {

		const l = ( y * png.width + x ) * 4, r = ( y * png.width + x + half ) * 4;
		if ( Math.abs( png.data[ l ] - png.data[ r ] ) + Math.abs( png.data[ l + 1 ] - png.data[ r + 1 ] ) > 24 ) differing ++;

	}

	expect( differing / ( half * png.height ) ).toBeGreaterThan( 0.05 );
	const result = compareGolden( 'example-ice-cave-xr', image );
	expect( result.problem ).toBeUndefined();
	expect( result.fraction, `${result.differing} of ${result.total} pixels differ` ).toBeLessThanOrEqual( 0.004 );

	// Each eye of the live stereo frame has detail and contrast, and little clipped white.
	for ( const [ i, region ] of eyes( png ).entries() ) {

		const stats = imageStats( png, region );
		console.log( `live stereo eye ${i}`, JSON.stringify( stats ) );
		expect( pictureProblems( stats ), `eye ${i}` ).toEqual( [] );

	}

} );

test( 'the goldens have detail and contrast (gradient, std) and little clipped white; a washed-out copy fails', () => {

	const desktop = PNG.sync.read( readFileSync( join( GOLDEN_DIR, 'example-ice-cave.png' ) ) );
	expect( [ desktop.width, desktop.height ] ).toEqual( [ 1280, 720 ] );
	const stereo = PNG.sync.read( readFileSync( join( GOLDEN_DIR, 'example-ice-cave-xr.png' ) ) );
	const pictures: Array<[ string, PNG, Region | undefined ]> = [
		[ 'desktop golden', desktop, undefined ],
		...eyes( stereo ).map( ( region, i ): [ string, PNG, Region ] => [ `stereo golden eye ${i}`, stereo, region ] ),
	];
	for ( const [ name, png, region ] of pictures ) {

		const stats = imageStats( png, region );
		console.log( name, JSON.stringify( stats ) );
		expect( pictureProblems( stats ), name ).toEqual( [] );

	}

	// Negative control: the same golden blurred, flattened and lifted towards white is rejected
	// for its lost detail and contrast (clipping has its own control in the live test).
	const washed = pictureProblems( imageStats( washOut( desktop ) ) );
	console.log( 'washed-out desktop golden:', washed.join( '; ' ) );
	expect( washed.some( ( p ) => p.startsWith( 'mean luminance gradient' ) ) ).toBe( true );
	expect( washed.some( ( p ) => p.startsWith( 'luminance standard deviation' ) ) ).toBe( true );

} );

test( 'the live desktop frame has detail and contrast; over-exposed, the same frame fails', async ( { desktop } ) => {

	const { page, problems } = desktop;
	const live = PNG.sync.read( decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) ) );
	const stats = imageStats( live );
	console.log( 'live desktop', JSON.stringify( stats ) );
	expect( problems.errors ).toEqual( [] );
	expect( pictureProblems( stats ) ).toEqual( [] );

	// Negative control: four times the exposure clips the sunlit floor and the sky to white.
	const overExposed = await page.evaluate( () => {

		const { renderer, scene, camera } = window.__example as { renderer: import( 'three' ).WebGLRenderer; scene: import( 'three' )
			.Scene; camera: import( 'three' ).Camera };
		renderer.toneMappingExposure *= 4;
		renderer.render( scene, camera );
		renderer.toneMappingExposure /= 4;
		return renderer.domElement.toDataURL( 'image/png' );

	} );
	const over = imageStats( PNG.sync.read( decodeDataUrl( overExposed ) ) );
	console.log( 'over-exposed desktop', JSON.stringify( over ) );
	expect( pictureProblems( over ).some( ( p ) => p.includes( 'clipped' ) ) ).toBe( true );

} );

test( 'the panel: the proxy box shows through the walls, and side by side splits ours from three.js plain', async ( { desktop } ) => {

	const { page, problems } = desktop;
	const frames = await page.evaluate( () => {

		const example = window.__example as {
			renderer: import( 'three' ).WebGLRenderer; settings: { sideBySide: boolean; showProbe: boolean };
			helpers: import( 'three' ).Object3D[]; render(): void;
		};
		const shoot = () => {

			example.render();
			return example.renderer.domElement.toDataURL( 'image/png' );

		};

		const plain = shoot();
		for ( const helper of example.helpers ) helper.visible = true;
		const withProbe = shoot();
		for ( const helper of example.helpers ) helper.visible = false;
		example.settings.sideBySide = true;
		const split = shoot();
		example.settings.sideBySide = false;
		const after = shoot();
		return { plain, withProbe, split, after };

	} );
	expect( problems.errors ).toEqual( [] );
	const [ plain, withProbe, split, after ] = [ frames.plain, frames.withProbe, frames.split,
		frames.after ].map( ( f ) => PNG.sync.read( decodeDataUrl( f ) ) );

	// The helpers' yellow (0xffe066, not tone mapped): counted where it appears, none without them.
	const yellow = ( png: PNG ) => {

		let n = 0;
		for ( let i = 0; i < png.data.length; i += 4 ) if ( png.data[ i ] > 240 && png.data[ i + 1 ] > 205 && png.data[ i + 1 ] < 240
			&& png.data[ i + 2 ] < 130 ) n ++;
		return n;

	};

	const lines = yellow( withProbe ), none = yellow( plain );
	console.log( `proxy box pixels: ${lines} with the helper, ${none} without` );
	expect( none ).toBeLessThan( 20 );
	expect( lines ).toBeGreaterThan( 1500 ); // the box's edges across the view, through the walls

	// Side by side: the left half is our frame exactly; the right half is three's plain one, different.
	const differing = ( a: PNG, b: PNG, x0: number, x1: number ) => {

		let n = 0;
		for ( let y = 0; y < a.height; y ++ ) for ( let x = x0; x < x1; x ++ ) {

			const i = ( y * a.width + x ) * 4;
			if ( Math.max( Math.abs( a.data[ i ] - b.data[ i ] ), Math.abs( a.data[ i + 1 ] - b.data[ i + 1 ] ),
				Math.abs( a.data[ i + 2 ] - b.data[ i + 2 ] ) ) > 12 ) n ++;

		}

		return n / ( ( x1 - x0 ) * a.height );

	};

	const half = plain.width / 2;
	const left = differing( split, plain, 0, half - 2 ), right = differing( split, plain, half + 2, plain.width );
	console.log( `side by side: left half ${( left * 100 ).toFixed( 2 )}% differs from ours, right half ${( right * 100 ).toFixed( 2 )}%` );
	expect( left ).toBeLessThan( 0.002 );
	expect( right ).toBeGreaterThan( 0.1 );
	// And off again, the frame is ours everywhere: the plain materials were put back.
	expect( differing( after, plain, 0, plain.width ) ).toBeLessThan( 0.002 );

} );

test( 'after a lost and restored WebGL context the probe is re-baked and the frame matches', async ( { desktop } ) => {

	const { page, problems } = desktop;
	const before = decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) );
	const after = await page.evaluate( async () => {

		const { renderer, scene, camera } = window.__example as { renderer: import( 'three' ).WebGLRenderer; scene: import( 'three' )
			.Scene; camera: import( 'three' ).Camera };
		const canvas = renderer.domElement;
		const lose = renderer.getContext().getExtension( 'WEBGL_lose_context' )!;
		const lost = new Promise( ( resolve ) => canvas.addEventListener( 'webglcontextlost', resolve, { once: true } ) );
		lose.loseContext();
		await lost;
		// While lost, a render is a no-op; it must not throw.
		renderer.render( scene, camera );
		// Chromium allows restoreContext() only once the loss has been fully dispatched.
		await new Promise( ( resolve ) => setTimeout( resolve, 50 ) );
		const restored = new Promise( ( resolve ) => canvas.addEventListener( 'webglcontextrestored', resolve, { once: true } ) );
		lose.restoreContext();
		await restored;
		await new Promise( ( resolve ) => setTimeout( resolve, 0 ) ); // the probe's own listener ran too
		renderer.render( scene, camera );
		return canvas.toDataURL( 'image/png' );

	} );

	// The same threshold and budget as the pixel tests, against the frame before the loss.
	const { PNG: Png } = await import( 'pngjs' );
	const a = Png.sync.read( before ), b = Png.sync.read( decodeDataUrl( after ) );
	let differing = 0;
	for ( let i = 0; i < a.data.length; i += 4 ) {

		const d = Math.max( Math.abs( a.data[ i ] - b.data[ i ] ), Math.abs( a.data[ i + 1 ] - b.data[ i + 1 ] ),
			Math.abs( a.data[ i + 2 ] - b.data[ i + 2 ] ) );
		if ( d > 12 ) differing ++;

	}

	expect( problems.errors ).toEqual( [] );
	expect( differing / ( a.width * a.height ) ).toBeLessThanOrEqual( 0.004 );

} );

test( 'disposing the demo scene returns renderer.info.memory and programs to the start', async ( { page } ) => {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/ice-cave-lifecycle.html' );
	await page.waitForFunction( () => window.caveLifecycle !== undefined );
	await page.evaluate( () => window.caveLifecycle.run( 1 ) ); // warm-up: three's lazily made shared resources
	const result = await page.evaluate( () => window.caveLifecycle.run( 2 ) ); // a leak shows after one round; two show it does not settle
	expect( problems.errors ).toEqual( [] );
	expect( result.end ).toEqual( result.start );

} );

test( 'in the emulated headset the thumbstick walks the viewer the way the head faces', async ( { headset } ) => {

	const { page, problems } = headset;
	const walked = await page.evaluate( async () => {

		type Vec = { x: number; y: number; z: number };
		const example = window.__example as {
			renderer: import( 'three' ).WebGLRenderer;
			scene: import( 'three' ).Scene;
			camera: import( 'three' ).PerspectiveCamera;
			xr: {
				device: { controllers: Record<string, { updateAxes( id: string, x: number, y: number ): void }> };
				locomotion( delta: number ): void;
			};
		};
		const { renderer, scene, camera, xr } = example;
		// The viewer as three places it: the user camera follows the headset, under the dolly.
		const head = (): Vec => {

			const p = camera.getWorldPosition( camera.position.clone() );
			return { x: p.x, y: p.y, z: p.z };

		};

		const facing = camera.getWorldDirection( camera.position.clone() );
		const before = head();
		xr.device.controllers.right.updateAxes( 'thumbstick', 0, - 1 ); // stick forward
		// The test loop has stopped: run the XR session's frames by hand.
		await new Promise<void>( ( resolve ) => {

			let frames = 0;
			renderer.setAnimationLoop( () => {

				xr.locomotion( 1 / 20 ); // 10 frames of 1/20 s: each stereo frame of the cave is dear on a CPU rasterizer
				renderer.render( scene, camera );
				if ( ++ frames === 10 ) {

					renderer.setAnimationLoop( null );
					resolve();

				}

			} );

		} );
		xr.device.controllers.right.updateAxes( 'thumbstick', 0, 0 );
		return { before, after: head(), facing: { x: facing.x, z: facing.z } };

	} );

	expect( problems.errors ).toEqual( [] );
	const moved = { x: walked.after.x - walked.before.x, z: walked.after.z - walked.before.z };
	const distance = Math.hypot( moved.x, moved.z );
	const facingLength = Math.hypot( walked.facing.x, walked.facing.z );
	// 0.5 s at 1.6 m/s with the stick fully forward: about 0.8 m, along the head's facing on the floor
	// (the viewer starts turned towards the pool, so a walk along the untouched -z would fail).
	expect( distance ).toBeGreaterThan( 0.6 );
	expect( distance ).toBeLessThan( 1.0 );
	expect( ( moved.x * walked.facing.x + moved.z * walked.facing.z ) / ( distance * facingLength ) ).toBeGreaterThan( 0.95 );
	expect( Math.abs( walked.facing.x ), 'the start heading is turned' ).toBeGreaterThan( 0.3 );

} );
