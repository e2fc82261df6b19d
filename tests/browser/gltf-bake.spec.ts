// `three-local-cubemap bake` on the committed scene (public/gltf/house.glb): the command exits 0 and
// writes a group file; loaded, its probes render within 1/255 of a live capture of the same file by
// the plugin (mirror balls in every room), and the same files with one probe's C moved do not. The one
// run is --embed (with --files): the .glb it writes loads with no capture, renders as the files do, and
// the same .glb with a probe's capture node moved is refused as a stale bake.
// Bad arguments exit 2 with the usage, a missing Chromium 3 with how to get one.
import { execFile } from 'node:child_process';
import { readFileSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { promisify } from 'node:util';
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import { findChromium } from './support/chromium.js';

const ROOT = resolve( import.meta.dirname, '../..' );
const CLI = resolve( ROOT, 'bin/three-local-cubemap.mjs' );
const OUT = 'test-results/gltf-bake';
const EMBEDDED = `${OUT}/house-baked.glb`;
const RESOLUTION = 16;
const SKY = '#8ec5f0';
const run = promisify( execFile );

/** The command's exit status and output (a non-zero exit is a result here, not an exception). */
async function cli( ...args: string[] ): Promise<{ code: number; stdout: string; stderr: string }> {

	try {

		const { stdout, stderr } = await run( process.execPath, [ CLI, ...args ], { cwd: ROOT, env: { ...process.env, CHROMIUM_PATH: '' } } );
		return { code: 0, stdout, stderr };

	} catch ( error ) {

		const e = error as { code: number; stdout: string; stderr: string };
		return { code: e.code, stdout: e.stdout, stderr: e.stderr };

	}

}

test.setTimeout( 300_000 );

test( 'bake house.glb: the files load and render within 1/255 of a live capture; a moved C does not', async ( { page } ) => {

	// The command serves the built package (dist/): build it from this tree first.
	await run( 'npx', [ 'vite', 'build' ], { cwd: ROOT } );
	rmSync( resolve( ROOT, OUT ), { recursive: true, force: true } );
	const baked = await cli( 'bake', 'public/gltf/house.glb', '--embed', '--out', EMBEDDED, '--files', OUT, '--resolution', String( RESOLUTION ),
		'--background', SKY, '--format', 'ktx2', '--chromium', findChromium() );
	console.log( baked.stdout.trim() );
	expect( baked.code, baked.stderr ).toBe( 0 );
	expect( baked.stdout ).toMatch( /^baked 4 probes \(corridor probe, kitchen probe, living room probe, bedroom probe\) in .* s: .*house-baked\.glb/ );
	expect( baked.stderr, 'progress' ).toContain( '100% prefilter' );
	const group = JSON.parse( readFileSync( resolve( ROOT, OUT, 'group.json' ), 'utf8' ) );
	expect( group.probes.map( ( p: { resolution: number; cube: string } ) => [ p.resolution, p.cube ] ) )
		.toEqual( [ 0, 1, 2, 3 ].map( ( i ) => [ RESOLUTION, `probe${i}-cube.ktx2` ] ) );

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/gltf-bake.html' );
	await page.waitForFunction( () => typeof window.compareBake === 'function' );
	const r = await page.evaluate( ( o ) => window.compareBake( o ),
		{ scene: '/gltf/house.glb', baked: `/${OUT}/group.json`, embedded: `/${EMBEDDED}`, resolution: RESOLUTION, background: SKY } );
	console.log( `bake vs live per room: ${r.over.join( ', ' )} of ${r.total} pixels over 1/255 (largest ${r.max.join( ', ' )}/255); ` +
		`C moved: ${r.controlOver.join( ', ' )}` );
	expect( problems.errors ).toEqual( [] );
	expect( r.probes ).toBe( 4 );
	for ( const over of r.over ) expect( over ).toBeLessThanOrEqual( r.total * 0.001 );
	// The control: the moved probe's room (the corridor, probe 0) differs clearly.
	expect( r.controlOver[ 0 ] ).toBeGreaterThan( r.total * 0.02 );

	const e = r.embedded;
	console.log( `--embed vs live per room: ${e.over.join( ', ' )} pixels over 1/255 (largest ${e.max.join( ', ' )}/255); ` +
		`${e.renders} renders during its load; C moved: ${e.movedC}` );
	expect( [ e.probes, e.uncaptured, e.renders ] ).toEqual( [ 4, 0, 0 ] );
	for ( const over of e.over ) expect( over ).toBeLessThanOrEqual( r.total * 0.001 );
	console.log( `20 loads of the --embed file, drawn and disposed: renderer.info.memory ${JSON.stringify( r.lifecycle.before )} → ` +
		JSON.stringify( r.lifecycle.after ) );
	expect( r.lifecycle.after ).toEqual( r.lifecycle.before );
	expect( e.movedC ).toMatch( /node "corridor probe" \(its embedded bake\): the embedded bake is stale: the node's capture point C changed since/ );

} );

test( 'bad arguments exit 2 with the usage; no Chromium exits 3 with how to get one', async () => {

	const none = await cli();
	expect( none.code ).toBe( 2 );
	expect( none.stderr ).toContain( 'usage: three-local-cubemap bake' );
	const format = await cli( 'bake', 'public/gltf/house.glb', '--format', 'exr' );
	expect( [ format.code, format.stderr ] ).toEqual( [ 2, expect.stringContaining( '--format must be auto, png or ktx2, got exr' ) ] );
	const png = await cli( 'bake', 'public/gltf/house.glb', '--embed', '--format', 'png' );
	expect( [ png.code, png.stderr ] ).toEqual( [ 2, expect.stringContaining( '--embed stores KTX2 cubes (linear radiance): drop --format png' ) ] );
	const files = await cli( 'bake', 'public/gltf/house.glb', '--files', 'x' );
	expect( [ files.code, files.stderr ] ).toEqual( [ 2, expect.stringContaining( '--files goes with --embed' ) ] );
	const folder = await cli( 'bake', 'public/gltf/house.glb', '--embed', '--out', 'baked' );
	expect( [ folder.code, folder.stderr ] ).toEqual( [ 2, expect.stringContaining( 'with --embed, --out names the .glb to write, got baked' ) ] );
	const itself = await cli( 'bake', 'public/gltf/house.glb', '--embed', '--out', 'public/gltf/house.glb', '--chromium', '/nowhere/chromium' );
	expect( [ itself.code, itself.stderr ] ).toEqual( [ 2, expect.stringContaining( 'is the scene itself: --embed writes a copy' ) ] );
	const missing = await cli( 'bake', 'public/gltf/nowhere.glb' );
	expect( [ missing.code, missing.stderr ] ).toEqual( [ 2, expect.stringContaining( 'no scene file at' ) ] );
	const chromium = await cli( 'bake', 'public/gltf/house.glb', '--chromium', '/nowhere/chromium' );
	expect( [ chromium.code, chromium.stderr.trim() ] )
		.toEqual( [ 3, 'three-local-cubemap bake: no Chromium at /nowhere/chromium (--chromium)' ] );

} );
