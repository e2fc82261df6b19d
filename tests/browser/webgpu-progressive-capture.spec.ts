// captureAsync() on WebGPURenderer (WebGL2 backend): the same image as capture() (a moved C is told
// apart), a task per step. The schedule, abort and dispose are the probe base's, tested with the
// main entry (progressive-capture.spec.ts).
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { NodeProgressiveRun } from './pages/webgpu-progressive-capture.js';

/** Pixels whose channels differ by more than 1/255. */
function differing( a: number[], b: number[] ): number {

	let count = 0;
	for ( let i = 0; i < a.length; i += 4 ) {

		if ( Math.abs( a[ i ] - b[ i ] ) > 1 || Math.abs( a[ i + 1 ] - b[ i + 1 ] ) > 1 || Math.abs( a[ i + 2 ] - b[ i + 2 ] ) > 1 ) count ++;

	}

	return count;

}

test( 'captureAsync bakes what capture() bakes, a task per step (a moved C is told apart)', async ( { page: gpu } ) => {

	const gpuProblems = await watchPage( gpu );
	await gpu.goto( '/tests/browser/pages/webgpu-progressive-capture.html' );
	await gpu.waitForFunction( () => document.title === 'ready' );
	const runNode = ( mode: 'capture' | 'captureAsync', offset: number ) => gpu.evaluate( ( [ m, o ] ) => window.runNodeProgressive( m, o ),
		[ mode, offset ] as const ) as Promise<NodeProgressiveRun>;
	const once = await runNode( 'capture', 0 );
	const spread = await runNode( 'captureAsync', 0 );
	const moved = await runNode( 'captureAsync', 0.4 );
	console.log( `WebGPU steps ${spread.steps.join( ', ' )}; page turns: capture ${once.pageTurns}, captureAsync ${spread.pageTurns}; ` +
		`differing px: captureAsync ${differing( once.pixels, spread.pixels )}, moved C ${differing( once.pixels, moved.pixels )}` );

	expect( gpuProblems.errors ).toEqual( [] );
	expect( differing( once.pixels, spread.pixels ) ).toBe( 0 );
	expect( differing( once.pixels, moved.pixels ) ).toBeGreaterThan( 1000 );
	expect( spread.steps ).toEqual( [ 'compile', 'coverage', 'colour', 'prefilter' ] );
	expect( spread.pageTurns ).toBeGreaterThanOrEqual( spread.steps.length - 1 );
	expect( once.pageTurns ).toBe( 0 );
	// The renderer draws where it drew before the capture (WebGPURenderer's compileAsync() puts its target back late).
	expect( [ once.targetAfter, spread.targetAfter ] ).toEqual( [ 'canvas', 'canvas' ] );

} );
