// The Ice Cave demo: its budget, stereo in an emulated headset, context loss, and disposal.
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { compareGolden, decodeDataUrl } from './support/golden.js';
import { openExample, watchPage } from './support/page.js';

interface Budget { eyes: number; drawCallsPerEye: number; trianglesPerEye: number; programs: number; shadowMaps: number; cubemapsRenderedPerFrame: number }

const measure = () => ( window.__example!.budget as () => Budget )();

test( 'the demo stays within the mobile budget on desktop', async ( { page } ) => {

	const problems = await openExample( page, 'ice-cave' );
	const budget = await page.evaluate( measure );
	console.log( 'desktop budget', JSON.stringify( budget ) );
	expect( problems.errors ).toEqual( [] );
	expect( budget.eyes ).toBe( 1 );
	expect( budget.drawCallsPerEye ).toBeLessThanOrEqual( 60 );
	expect( budget.trianglesPerEye ).toBeLessThanOrEqual( 150_000 );
	expect( budget.shadowMaps ).toBeLessThanOrEqual( 1 );
	expect( budget.cubemapsRenderedPerFrame ).toBe( 0 );

} );

test( 'the demo in an emulated headset: both eyes, within budget, matching the golden image', async ( { page } ) => {

	const problems = await openExample( page, 'ice-cave', 'emulate&enter&ipd=0.3' );
	const state = await page.evaluate( () => ( { presenting: ( window.__example!.renderer as { xr: { isPresenting: boolean } } ).xr.isPresenting } ) );
	expect( state.presenting ).toBe( true );
	const image = decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) );
	const budget = await page.evaluate( measure );
	console.log( 'xr budget', JSON.stringify( budget ) );
	expect( problems.errors ).toEqual( [] );
	expect( budget.eyes ).toBe( 2 );
	expect( budget.drawCallsPerEye ).toBeLessThanOrEqual( 60 );
	expect( budget.trianglesPerEye ).toBeLessThanOrEqual( 150_000 );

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

} );

test( 'after a lost and restored WebGL context the probe is re-baked and the frame matches', async ( { page } ) => {

	const problems = await openExample( page, 'ice-cave' );
	const before = decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) );
	const after = await page.evaluate( async () => {

		const { renderer, scene, camera } = window.__example as { renderer: import( 'three' ).WebGLRenderer; scene: import( 'three' ).Scene; camera: import( 'three' ).Camera };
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

		const d = Math.max( Math.abs( a.data[ i ] - b.data[ i ] ), Math.abs( a.data[ i + 1 ] - b.data[ i + 1 ] ), Math.abs( a.data[ i + 2 ] - b.data[ i + 2 ] ) );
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
	const result = await page.evaluate( () => window.caveLifecycle.run( 3 ) );
	expect( problems.errors ).toEqual( [] );
	expect( result.end ).toEqual( result.start );

} );

test( 'in the emulated headset the thumbstick walks the viewer the way the head faces', async ( { page } ) => {

	const problems = await openExample( page, 'ice-cave', 'emulate&enter' );
	const walked = await page.evaluate( async () => {

		type Vec = { x: number; y: number; z: number };
		const example = window.__example as {
			renderer: import( 'three' ).WebGLRenderer;
			scene: import( 'three' ).Scene;
			camera: import( 'three' ).PerspectiveCamera;
			xr: { device: { controllers: Record<string, { updateAxes( id: string, x: number, y: number ): void }> }; locomotion( delta: number ): void };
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

				xr.locomotion( 1 / 60 );
				renderer.render( scene, camera );
				if ( ++ frames === 30 ) {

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
	// 30 frames at 1.6 m/s with the stick fully forward: about 0.8 m, along the head's facing on the floor
	// (the viewer starts turned towards the pool, so a walk along the untouched -z would fail).
	expect( distance ).toBeGreaterThan( 0.6 );
	expect( distance ).toBeLessThan( 1.0 );
	expect( ( moved.x * walked.facing.x + moved.z * walked.facing.z ) / ( distance * facingLength ) ).toBeGreaterThan( 0.95 );
	expect( Math.abs( walked.facing.x ), 'the start heading is turned' ).toBeGreaterThan( 0.3 );

} );
