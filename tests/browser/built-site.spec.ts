// The static site `npm run build:examples` writes, served from a sub-path the way a project page
// is (/three-local-cubemap/), in the pixel tests' browser: the index links every example; every
// example page loads its scripts and baked probe files from the sub-path (no failed request, no
// HTML where a file was asked for, no console error); two examples render their test frames (a
// non-blank canvas, the same image as its golden, no three.js warnings); the API reference
// (TypeDoc, built by the same script) is linked from the index and has both entries' pages.
// The pixels of every example are examples.spec.ts's: the bundle is the same code.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, resolve } from 'node:path';
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { EXAMPLES, type ExampleEntry } from '../../examples/shared/catalogue.js';
import { UPDATE_GOLDEN, compareGolden, decodeDataUrl } from './support/golden.js';
import { watchPage } from './support/page.js';
import { watchLibraryWarnings } from './support/warnings.js';

const ROOT = resolve( import.meta.dirname, '../..' );
const SITE = resolve( ROOT, 'test-results/built-site' );
const SUB_PATH = '/three-local-cubemap/';
const TYPES: Record<string, string> = {
	'.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.png': 'image/png',
	'.webmanifest': 'application/manifest+json', '.svg': 'image/svg+xml', '.map': 'application/json', '.json': 'application/json',
	'.ktx2': 'image/ktx2',
};

let server: Server;
let origin = '';

test.describe.configure( { mode: 'serial' } );

test.beforeAll( async () => {

	test.setTimeout( 300_000 );
	// The script itself: the examples' bundle, then the API reference into its api/.
	execFileSync( 'npm', [ 'run', '--silent', 'build:examples' ], {
		cwd: ROOT, env: { ...process.env, EXAMPLES_OUT_DIR: SITE }, stdio: 'pipe',
	} );

	// A static file server that knows nothing but the sub-path: anything else is a 404.
	server = createServer( async ( request, response ) => {

		const path = decodeURIComponent( new URL( request.url ?? '/', 'http://x' ).pathname );
		if ( ! path.startsWith( SUB_PATH ) ) {

			response.writeHead( 404 ).end();
			return;

		}

		let file = normalize( join( SITE, path.slice( SUB_PATH.length ) ) );
		if ( path.endsWith( '/' ) ) file = join( file, 'index.html' );
		if ( ! file.startsWith( SITE ) ) {

			response.writeHead( 403 ).end();
			return;

		}

		try {

			const body = await readFile( file );
			response.writeHead( 200, { 'Content-Type': TYPES[ extname( file ) ] ?? 'application/octet-stream' } ).end( body );

		} catch {

			response.writeHead( 404 ).end();

		}

	} );
	await new Promise<void>( ( done ) => server.listen( 0, '127.0.0.1', done ) );
	origin = `http://127.0.0.1:${( server.address() as AddressInfo ).port}`;

} );

test.afterAll( () => new Promise<void>( ( done ) => server ? server.close( () => done() ) : done() ) );

/** Every response that failed: a path that is not relative would miss the sub-path and 404. */
function watchFailedRequests( page: import( '@playwright/test' ).Page ): string[] {

	const failed: string[] = [];
	page.on( 'response', ( response ) => {

		if ( response.status() >= 400 ) failed.push( `${response.status()} ${response.url()}` );

	} );
	page.on( 'requestfailed', ( request ) => failed.push( `failed ${request.url()}` ) );
	return failed;

}

test( 'the built index links every example, the icons and the manifest, all under the sub-path', async ( { page } ) => {

	const failed = watchFailedRequests( page );
	await page.goto( `${origin}${SUB_PATH}` );
	await expect( page.locator( '#examples a.title' ) ).toHaveCount( EXAMPLES.length );
	for ( const example of EXAMPLES ) {

		// The thumbnail decoded from under the sub-path too.
		const thumbnail = page.locator( `#examples a.thumb[href="./${example.name}/"] img` );
		await thumbnail.scrollIntoViewIfNeeded(); // lazy: a visitor's scrolling loads it
		await expect.poll( () => thumbnail.evaluate( ( img: HTMLImageElement ) => img.naturalWidth ), example.name ).toBe( 320 );
		const href = await page.locator( `#examples a.title[href="./${example.name}/"]` ).evaluate( ( a: HTMLAnchorElement ) => a.href );
		expect( href ).toBe( `${origin}${SUB_PATH}${example.name}/` );
		expect( ( await page.request.get( href ) ).status(), href ).toBe( 200 );

	}

	for ( const rel of [ 'icon', 'apple-touch-icon', 'manifest' ] ) {

		const href = await page.locator( `link[rel="${rel}"]` ).evaluate( ( link: HTMLLinkElement ) => link.href );
		expect( href.startsWith( `${origin}${SUB_PATH}` ), `${rel}: ${href}` ).toBe( true );
		expect( ( await page.request.get( href ) ).status(), href ).toBe( 200 );

	}

	const manifest = await ( await page.request.get( `${origin}${SUB_PATH}manifest.webmanifest` ) )
		.json() as { icons: Array<{ src: string }> };
	for ( const icon of manifest.icons ) expect( ( await page.request.get( `${origin}${SUB_PATH}${icon.src}` ) ).status(), icon.src )
		.toBe( 200 );
	expect( failed ).toEqual( [] );

} );

test( 'the built index links the API reference, which has a page for LocalCubemap of each entry', async ( { page } ) => {

	const failed = watchFailedRequests( page );
	await page.goto( `${origin}${SUB_PATH}` );
	const href = await page.locator( 'a[href="./api/"]' ).evaluate( ( a: HTMLAnchorElement ) => a.href );
	expect( href ).toBe( `${origin}${SUB_PATH}api/` );
	await page.goto( href );
	await expect( page.locator( 'body' ) ).toContainText( 'three-local-cubemap/webgpu' );
	for ( const entry of [ 'three-local-cubemap', 'three-local-cubemap_webgpu' ] ) {

		const response = await page.request.get( `${href}classes/${entry}.LocalCubemap.html` );
		expect( response.status(), entry ).toBe( 200 );
		// The doc comments made it: capture()'s description.
		expect( await response.text(), entry ).toContain( 'Bakes the cubemap from C' );

	}

	// Control: a class neither entry exports has no page.
	expect( ( await page.request.get( `${href}classes/three-local-cubemap.CaptureMemory.html` ) ).status() ).toBe( 404 );
	expect( failed ).toEqual( [] );

} );

/** The files a baked example fetches: each probe or group JSON under public/probes/<name>/ and the images it names. */
function bakedFiles( example: ExampleEntry ): string[] {

	return ( example.baked ?? [] ).flatMap( ( file ) => {

		const json = JSON.parse( readFileSync( resolve( ROOT, 'public/probes', example.name, file ), 'utf8' ) ) as ProbeFile;
		const dir = file.slice( 0, file.lastIndexOf( '/' ) + 1 );
		const images = ( json.probes ?? [ json ] ).flatMap( ( probe ) => probe.cube ? [ probe.cube ] : probe.faces ?? [] );
		return [ file, ...images.map( ( image ) => dir + image ) ];

	} );

}

interface ProbeFile { cube?: string; faces?: string[]; probes?: ProbeFile[] }

/**
 * Stops a page at its first painted loading step: every example's first step() waits for two animation
 * frames, and these never come. A baked example has downloaded its files by then and has not begun
 * its PMREM or its shaders; the Ice Cave and the WebGPU example stop before they build and capture.
 */
const STOP_AT_FIRST_STEP = `
	window.__stoppedAtFirstStep = false;
	window.requestAnimationFrame = () => { window.__stoppedAtFirstStep = true; return 0; };
`;

test( 'every built example page loads its scripts and its baked probe files from the sub-path', async ( { browser } ) => {

	test.setTimeout( 60_000 * EXAMPLES.length );
	for ( const example of EXAMPLES ) {

		// A page of its own, stopped before its heavy start-up: rendering is the test below's, for two examples.
		const page = await browser.newPage();
		const failed = watchFailedRequests( page );
		const problems = await watchPage( page );
		await page.addInitScript( STOP_AT_FIRST_STEP );
		const responses: Array<{ url: string; type: string }> = [];
		page.on( 'response', ( response ) => responses.push( { url: response.url(), type: response.headers()[ 'content-type' ] ?? '' } ) );
		const pageUrl = `${origin}${SUB_PATH}${example.name}/?test`;
		const files = bakedFiles( example ).map( ( file ) => `${origin}${SUB_PATH}probes/${example.name}/${file}` );
		await page.goto( pageUrl, { waitUntil: 'commit' } );
		await page.waitForFunction( () => ( window as { __stoppedAtFirstStep?: boolean } ).__stoppedAtFirstStep === true, null,
			{ polling: 100, timeout: 50_000 } );
		await page.close();

		expect( failed, `${example.name}: failed requests` ).toEqual( [] );
		expect( problems.errors, `${example.name}: console errors` ).toEqual( [] );
		const outside = responses.filter( ( r ) => ! r.url.startsWith( `${origin}${SUB_PATH}` ) );
		expect( outside, `${example.name}: requests outside the sub-path` ).toEqual( [] );
		// A missing file that a server answered with an index.html (an SPA fallback) would be HTML too.
		const html = responses.filter( ( r ) => r.url !== pageUrl && r.type.startsWith( 'text/html' ) );
		expect( html, `${example.name}: files answered with HTML` ).toEqual( [] );
		expect( responses.some( ( r ) => r.url.endsWith( '.js' ) && r.type === 'text/javascript' ), `${example.name}: its script` ).toBe( true );
		const fetched = responses.map( ( r ) => r.url );
		for ( const file of files ) expect( fetched, `${example.name}: its baked file` ).toContain( file );

	}

} );

/** The examples rendered from the built site: a baked one on WebGLRenderer, and the WebGPU entry's bundle. */
const RENDERED = [ 'reflections', 'webgpu' ];

for ( const example of EXAMPLES.filter( ( e ) => RENDERED.includes( e.name ) ) ) {

	test( `built example ${example.name} renders from the sub-path`, async ( { page } ) => {

		// The same page size and patience as the dev-server pixel test (examples.spec.ts) of this example.
		if ( example.loadTimeout ) test.setTimeout( example.loadTimeout + 60_000 );
		if ( example.viewport ) await page.setViewportSize( example.viewport );
		const failed = watchFailedRequests( page );
		const warnings = watchLibraryWarnings( page );
		const problems = await watchPage( page );
		await page.goto( `${origin}${SUB_PATH}${example.name}/?test` );
		await page.waitForFunction( () => window.__exampleReady === true || document.querySelector( '.fatal' ) !== null, null,
			{ timeout: example.loadTimeout ?? 90_000 } );
		expect( problems.errors, 'console and WebGL errors' ).toEqual( [] );
		expect( warnings, 'warnings of three.js or three-local-cubemap' ).toEqual( [] );
		expect( failed, 'requests outside the built site' ).toEqual( [] );

		const png = decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) );
		const image = PNG.sync.read( png );
		const colours = new Set<number>();
		for ( let i = 0; i < image.data.length; i += 4 * 97 ) colours.add( ( image.data[ i ] << 16 ) | ( image.data[ i
			+ 1 ] << 8 ) | image.data[ i + 2 ] );
		expect( colours.size, 'distinct colours in a sample of the canvas (a blank one has 1)' ).toBeGreaterThan( 100 );

		// The bundle is the same code as the dev server's: the same image as the golden (which
		// only examples.spec.ts rewrites).
		if ( UPDATE_GOLDEN ) return;
		const result = compareGolden( `example-${example.name}`, png, 12, 'test-results/built-site-golden' );
		expect( result.problem ).toBeUndefined();
		expect( result.fraction, `${result.differing} of ${result.total} pixels differ from the golden` )
			.toBeLessThanOrEqual( example.pixelBudget );

	} );

}
