// three-local-cubemap/webgpu's lifecycle on WebGPURenderer: probe moves are uniforms (no build, no
// program; a box turned oriented rebuilds the PBR materials once), removeLocalCubemap restores the
// image exactly, disposing returns the memory.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { NodeLifecycleResult } from './pages/webgpu-lifecycle.js';

test( 'webgpu lifecycle: moves recompile nothing, restore is exact, dispose returns renderer.info.memory', async ( { page } ) => {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-lifecycle.html' );
	await page.waitForFunction( () => document.title === 'ready' );
	const r = await page.evaluate( () => window.runNodeLifecycle() ) as NodeLifecycleResult;
	console.log( `programs bound ${r.programsBound}, after move and turn ${r.programsMoved}; builds ${r.buildsBound} → ${r.buildsMoved}; ` +
		`image change by the move ${r.moveChange.toFixed( 2 )}, by the turn ${r.turnChange.toFixed( 2 )}, after restore ` +
			`${r.restoreChange.toFixed( 3 )}` );
	console.log( `uniform buffers after three more bind/unbind cycles: ${r.uniformBuffersPerCycle.join( ', ' )}` );
	console.log( `memory before ${JSON.stringify( r.memoryBefore )}` );
	console.log( `memory after  ${JSON.stringify( r.memoryAfter )}` );

	console.log( `GL errors of a capture seeing the bound materials: [${r.feedbackErrors}]; with a mesh sampling the cubemap itself ` +
		`(control): [${r.controlErrors}]` );
	expect( problems.errors ).toEqual( [] );
	expect( r.feedbackErrors, 'no feedback loop: bound materials sample a stand-in during the capture' ).toEqual( [] );
	expect( r.controlErrors.length, 'the control (no stand-in) does form the loop' ).toBeGreaterThan( 0 );
	expect( r.buildsBound, 'the five bound materials were built' ).toBeGreaterThanOrEqual( 5 );
	expect( r.buildsAfterMove, 'no node build after the move' ).toBe( r.buildsBound );
	// The turn: an aligned box turned oriented leaves the PBR lookup's fast path, one rebuild per PBR material.
	expect( r.pbrMaterials ).toBeGreaterThan( 0 );
	expect( r.buildsMoved - r.buildsAfterMove, 'the turn rebuilds each PBR material once, nothing else' ).toBe( r.pbrMaterials );
	// renderer.info.memory.programs counts shader stages: a vertex and a fragment stage per rebuilt material.
	expect( r.programsMoved - r.programsBound, 'at most one pair of stages per rebuilt PBR material' ).toBeLessThanOrEqual( 2 * r.pbrMaterials );
	// The moves reach the image (the uniforms flow), and unbinding gives the image of before.
	expect( r.moveChange ).toBeGreaterThan( 0.5 );
	expect( r.turnChange ).toBeGreaterThan( 0.2 );
	expect( r.restoreChange ).toBe( 0 );
	expect( r.uniformBuffersPerCycle[ 2 ], 'nothing grows per bind/unbind cycle' ).toBe( r.uniformBuffersPerCycle[ 0 ] );
	expect( r.disposeWarnings ).toBe( 1 );
	expect( r.unboundOnDispose ).toBe( true );
	for ( const key of [ 'textures', 'texturesSize', 'renderTargets', 'geometries', 'attributes', 'attributesSize' ] ) {

		expect( r.memoryAfter[ key ], key ).toBe( r.memoryBefore[ key ] );

	}

} );
