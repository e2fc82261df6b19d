// The WebGPU entry's README snippet (tests/snippets/webgpu-quick-start.ts) runs as written on
// WebGPURenderer (headless: its WebGL2 fallback) and renders what its text says; unbinding the
// probe is the negative control.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import { watchLibraryWarnings } from './support/warnings.js';

type Vec3 = [ number, number, number ];

test( 'webgpu quick start: the mirror ball reflects the walls the probe baked (behind the camera blue, left green, right red)', async ( { page } ) => {

	const warnings = watchLibraryWarnings( page );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/snippet.html?name=webgpu-quick-start' );
	await page.waitForFunction( () => window.__snippet && ( window.__snippet.frames >= 3 || window.__snippet.error !== null ), null,
		{ timeout: 90_000 } );
	const colourAt = ( point: Vec3 ) => page.evaluate( ( p ) => window.__snippet!.colourAt( p ), point );
	const front: Vec3 = [ 0, 1.4, 0.8 ];
	const left: Vec3 = [ - 0.8 * Math.sin( Math.PI / 3 ), 1.4, 0.8 * Math.cos( Math.PI / 3 ) ];
	const right: Vec3 = [ 0.8 * Math.sin( Math.PI / 3 ), 1.4, 0.8 * Math.cos( Math.PI / 3 ) ];
	const [ f, l, r ] = [ await colourAt( front ), await colourAt( left ), await colourAt( right ) ];
	console.log( `webgpu quick start: front ${f}, left ${l}, right ${r}` );
	expect( problems.errors ).toEqual( [] );
	// Headless Chromium has no WebGPU adapter: three says once that it falls back, as it should.
	expect( warnings.filter( ( w ) => ! w.includes( 'WebGPU is not available, running under WebGL2 backend' ) ) ).toEqual( [] );
	expect( f[ 2 ] - Math.max( f[ 0 ], f[ 1 ] ), 'front reflects the blue +z wall' ).toBeGreaterThan( 40 );
	expect( l[ 1 ] - Math.max( l[ 0 ], l[ 2 ] ), 'left reflects the green -x wall' ).toBeGreaterThan( 40 );
	expect( r[ 0 ] - Math.max( r[ 1 ], r[ 2 ] ), 'right reflects the red +x wall' ).toBeGreaterThan( 40 );

	// Control: unbound (the same module instance the snippet imported), the metal ball reflects nothing.
	const unbound = await page.evaluate( async () => {

		const entry = await import( '/src/webgpu/index.ts' as string ) as typeof import( '../../src/webgpu/index.js' );
		const sphere = window.__snippet!.find( 'SphereGeometry' ) as unknown as { material: Parameters<typeof entry.removeLocalCubemap>[ 0 ] };
		const bound = entry.getLocalCubemap( sphere.material ) !== null;
		entry.removeLocalCubemap( sphere.material );
		await window.__snippet!.waitFrames( 2 );
		return bound;

	} );
	expect( unbound ).toBe( true );
	const bare = await colourAt( front );
	console.log( `webgpu quick start without the probe: front ${bare}` );
	expect( bare[ 2 ] - Math.max( bare[ 0 ], bare[ 1 ] ) ).toBeLessThan( 20 );

} );

test( 'webgpu quick start: LocalCubemapHelper (shared by both entries) draws on WebGPURenderer: its mirror ball and a box edge', async ( { page } ) => {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/snippet.html?name=webgpu-quick-start' );
	await page.waitForFunction( () => window.__snippet && ( window.__snippet.frames >= 3
		|| window.__snippet.error !== null ), null, { timeout: 90_000 } );
	const colourAt = ( point: Vec3 ) => page.evaluate( ( p ) => window.__snippet!.colourAt( p ), point );
	// C moved in front of the metal sphere, left of it (the helper's ball sits at C); the box's
	// bottom front edge, drawn in magenta, runs across the view at y 0.9.
	const ball: Vec3 = [ - 1.3, 1.4, 1.5 ];
	const edge: Vec3 = [ 0, 0.9, 1.5 ];
	const before = [ await colourAt( ball ), await colourAt( edge ) ];
	const toggle = ( show: boolean ) => page.evaluate( async ( on ) => {

		const entry = await import( '/src/webgpu/index.ts' as string ) as typeof import( '../../src/webgpu/index.js' );
		const { Box3, Vector3 } = await import( 'three' );
		const scene = window.__snippet!.scene!;
		const old = scene.getObjectByName( 'helper' );
		if ( old ) scene.remove( old );
		if ( on ) {

			const sphere = window.__snippet!.find( 'SphereGeometry' ) as unknown as { material: Parameters<typeof entry.getLocalCubemap>[ 0 ] };
			const probe = entry.getLocalCubemap( sphere.material ) as InstanceType<typeof entry.LocalCubemap>;
			probe.position.set( - 1.3, 1.4, 1.5 );
			probe.update();
			const helper = new entry.LocalCubemapHelper( probe, { mirrorBall: 0.25, centerSize: 0 } );
			helper.name = 'helper';
			// A second, small probe-shaped box, so one edge crosses the view where a pixel can be read.
			const box = new entry.LocalCubemapHelper( { position: new Vector3( 0, 1.2, 1.5 ), box: new Box3( new Vector3( - 1, 0.9, 1.5 ),
				new Vector3( 1, 1.5, 1.6 ) ), boxMatrix: probe.boxMatrix }, { boxColor: 0xff00ff, centerSize: 0 } );
			helper.add( box );
			scene.add( helper );

		}

		await window.__snippet!.waitFrames( 2 );

	}, show );
	await toggle( true );
	const shown = [ await colourAt( ball ), await colourAt( edge ) ];
	await toggle( false );
	const hidden = [ await colourAt( ball ), await colourAt( edge ) ];
	console.log( `helper on WebGPURenderer: ball ${before[ 0 ]} → ${shown[ 0 ]} → ${hidden[ 0 ]}, edge ${before[ 1 ]} → ${shown[ 1 ]} → ${hidden[ 1 ]}` );
	expect( problems.errors ).toEqual( [] );
	// The ball at C mirrors the cubemap: at its centre, the blue +z wall behind the camera.
	expect( shown[ 0 ][ 2 ] - Math.max( shown[ 0 ][ 0 ], shown[ 0 ][ 1 ] ), 'the mirror ball shows the blue +z wall' ).toBeGreaterThan( 40 );
	// The edge is magenta: red and blue well above green.
	expect( Math.min( shown[ 1 ][ 0 ], shown[ 1 ][ 2 ] ) - shown[ 1 ][ 1 ], 'the magenta box edge' ).toBeGreaterThan( 60 );
	// Controls: without the helper, neither is there (and the room showed neither before).
	for ( const colours of [ before, hidden ] ) {

		expect( colours[ 0 ][ 2 ] - Math.max( colours[ 0 ][ 0 ], colours[ 0 ][ 1 ] ) ).toBeLessThan( 20 );
		expect( Math.min( colours[ 1 ][ 0 ], colours[ 1 ][ 2 ] ) - colours[ 1 ][ 1 ] ).toBeLessThan( 30 );

	}

} );
