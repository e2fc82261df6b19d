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
