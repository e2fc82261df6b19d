// Pixel tests of every example: deterministic frames, no console or WebGL errors, no warnings of
// three.js or of this package (a user would be puzzled by them), golden image; an example with a
// bake loads it (its golden is the bake's picture). One example also captures live (?capture) to
// check its committed files still match its scene, the same comparison rejecting its bake with C
// moved (a live capture per example would cost CI minutes for no new kind of failure). Every
// opening measures the start-up (first frame, longest task) for the table printed at the end.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { EXAMPLES, type ExampleEntry } from '../../examples/shared/catalogue.js';
import { GOLDEN_DIR, compareGolden, decodeDataUrl } from './support/golden.js';
import { openExample } from './support/page.js';
import { watchLibraryWarnings } from './support/warnings.js';
import { formatStartupTable, measureStartup, readStartup, type StartupRow } from './support/startup.js';

/** Bake and live capture agree when at most this share of pixels differ by more than SAME_LEVELS / 255. */
const SAME_LEVELS = 1;
const SAME_FRACTION = 0.001;
/** A moved C must differ on clearly more. */
const CONTROL_FRACTION = 0.02;
/** The example whose committed bake is compared with a live capture (and rejected with C moved). */
const BAKE_CHECKED = 'reflections';

/** How long a page may take to its test frames when its entry does not say: a shared CPU rasterizer compiles slowly. */
const DEFAULT_PATIENCE = 180_000;

const startupRows: StartupRow[] = [];

test.afterAll( () => {

	if ( startupRows.length === 0 ) return;
	const table = formatStartupTable( startupRows );
	console.log( `\nStart-up (a budget, not asserted: first frame ≤ 3 s from a bake, no task over 200 ms)\n${table}` );
	mkdirSync( 'test-results', { recursive: true } );
	writeFileSync( 'test-results/examples-startup.json', JSON.stringify( startupRows, null, '\t' ) );

} );

interface Difference { total: number; over: number; max: number; mean: number }

/** Per pixel, the largest channel difference of two same-sized PNGs: how many exceed SAME_LEVELS, the largest, the mean. */
function compareImages( a: Buffer, b: Buffer ): Difference {

	const pa = PNG.sync.read( a ), pb = PNG.sync.read( b );
	expect( [ pa.width, pa.height ] ).toEqual( [ pb.width, pb.height ] );
	let over = 0, max = 0, sum = 0;
	for ( let i = 0; i < pa.data.length; i += 4 ) {

		const d = Math.max( Math.abs( pa.data[ i ] - pb.data[ i ] ), Math.abs( pa.data[ i + 1 ] - pb.data[ i + 1 ] ),
			Math.abs( pa.data[ i + 2 ] - pb.data[ i + 2 ] ) );
		if ( d > SAME_LEVELS ) over ++;
		max = Math.max( max, d );
		sum += d;

	}

	const total = pa.width * pa.height;
	return { total, over, max, mean: sum / total };

}

const formatDifference = ( d: Difference ) =>
	`${d.over} of ${d.total} pixels over ${SAME_LEVELS}/255, largest ${d.max}/255, mean ${d.mean.toFixed( 3 )}/255`;

/** Serves the example's first baked file with its (first) probe's C moved 0.25 m in x. */
async function moveBakedC( page: Page, example: ExampleEntry ): Promise<void> {

	const file = example.baked![ 0 ];
	await page.route( `**/probes/${example.name}/${file}`, async ( route ) => {

		const json = await ( await route.fetch() ).json();
		const probe = json.probes ? json.probes[ 0 ] : json;
		probe.position[ 0 ] += 0.25;
		await route.fulfill( { contentType: 'application/json', body: JSON.stringify( json ) } );

	} );

}

/** The test images of the baked page, kept for the bake-vs-live comparison of the same example. */
const bakedImages = new Map<string, Buffer>();

/** Opens an example in test mode, measuring its start-up; the image, the problems and the start-up row. */
async function openMeasured( page: Page, example: ExampleEntry, query: string, mode: string ) {

	// Each opening may take the example's whole patience (a test opens up to three pages).
	const patience = example.loadTimeout ?? DEFAULT_PATIENCE;
	test.setTimeout( test.info().timeout + patience + 60_000 );
	if ( example.viewport ) await page.setViewportSize( example.viewport );
	const warnings = watchLibraryWarnings( page );
	await measureStartup( page );
	const problems = await openExample( page, example.name, query, patience );
	const image = decodeDataUrl( await page.evaluate( () => window.__exampleImage ?? '' ) );
	const startup = await readStartup( page );
	const steps = await page.evaluate( () => ( window.__example?.startup ?? [] ) as Array<{ step: string; ms: number }> );
	startupRows.push( { example: example.name, mode, ...startup, steps } );
	// A budget, not a timing assertion: only that the measurement exists.
	expect( startup.firstFrameMs, 'the first frame was measured' ).toBeGreaterThan( 0 );
	expect( startup.observed, 'the Long Tasks API observed the start-up' ).toBe( true );
	// The loading screen had a frame of its own before the scene's first, and went with it.
	expect( startup.loadingPaintedMs, 'the loading screen was painted' ).not.toBeNull();
	expect( startup.loadingPaintedMs! ).toBeLessThan( startup.firstFrameMs! );
	expect( startup.loadingGone, 'the loading screen is gone once the scene is drawn' ).toBe( true );
	expect( problems.errors, 'console and WebGL errors' ).toEqual( [] );
	expect( warnings, 'warnings of three.js or three-local-cubemap' ).toEqual( [] );
	return image;

}

for ( const example of EXAMPLES ) {

	test( `example ${example.name} matches its golden image`, async ( { page } ) => {

		const image = await openMeasured( page, example, '', example.baked ? 'baked' : 'live' );
		if ( example.baked ) bakedImages.set( example.name, image );
		const result = compareGolden( `example-${example.name}`, image );
		expect( result.problem ).toBeUndefined();
		expect( result.fraction, `${result.differing} of ${result.total} pixels differ` ).toBeLessThanOrEqual( example.pixelBudget );

	} );

	if ( example.name !== BAKE_CHECKED ) continue;

	test( `example ${example.name}: its committed bake renders as a live capture (?capture), a moved C does not`, async ( { page, browser } ) => {

		expect( example.baked, `${example.name} loads a bake` ).toBeDefined();
		const live = await openMeasured( page, example, 'capture', 'capture' );
		// A page of its own for each further opening: the start-up measure is installed per page.
		const freshPage = () => browser.newPage( {
			baseURL: test.info().project.use.baseURL, viewport: example.viewport ?? { width: 640, height: 480 },
		} );
		const baked = bakedImages.get( example.name ) ?? await openMeasured( await freshPage(), example, '', 'baked' );
		const same = compareImages( baked, live );
		console.log( `${example.name}: bake vs live ${formatDifference( same )}` );
		expect( same.over, `${same.over} pixels differ by more than ${SAME_LEVELS}/255 (largest ${same.max}/255)` )
			.toBeLessThanOrEqual( same.total * SAME_FRACTION );

		// The control: the same bake with one probe's C moved 0.25 m (still inside its box) is rejected.
		const controlPage = await freshPage();
		await moveBakedC( controlPage, example );
		const moved = await openMeasured( controlPage, example, '', 'moved C' );
		await controlPage.close();
		const control = compareImages( moved, live );
		console.log( `${example.name}: bake with C moved vs live ${formatDifference( control )}` );
		expect( control.over ).toBeGreaterThan( control.total * CONTROL_FRACTION );

	} );

}

test( 'the index shows every example: its thumbnail, what it shows, links to its modes', async ( { page } ) => {

	await page.goto( '/' ); // the root URL `npm start` prints
	await expect( page ).toHaveURL( /\/examples\/$/ );
	await expect( page.locator( '#examples li' ) ).toHaveCount( EXAMPLES.length );
	for ( const example of EXAMPLES ) {

		const card = page.locator( '#examples li' ).filter( { has: page.locator( `a.title[href="./${example.name}/"]` ) } );
		await expect( card ).toHaveCount( 1 );
		await expect( card.locator( '.summary' ) ).toHaveText( example.summary );
		// The thumbnail is the golden image made small (npm run thumbnails): it loads, 320 wide.
		const img = card.locator( `a.thumb[href="./${example.name}/"] img` );
		await img.scrollIntoViewIfNeeded(); // lazy: a visitor's scrolling loads it
		await expect.poll( () => img.evaluate( ( i: HTMLImageElement ) => i.naturalWidth ), example.name ).toBe( 320 );
		const modes = await card.locator( '.modes a' ).evaluateAll( ( links ) => links.map( ( a ) => a.getAttribute( 'href' ) ) );
		const expected = [ ...( example.baked ? [ 'capture' ] : [] ), ...( example.modes ?? [] ).map( ( m ) => m.query ) ];
		expect( modes ).toEqual( expected.map( ( query ) => `./${example.name}/?${query}` ) );

	}

	// The modes the issue names are there: live capture, the emulated headset, the lake.
	const all = await page.locator( '#examples .modes a' ).evaluateAll( ( links ) => links.map( ( a ) => a.getAttribute( 'href' ) ) );
	for ( const href of [ './reflections/?capture', './house/?emulate', './webgpu/?scene=lake' ] ) expect( all ).toContain( href );

} );

test( 'every thumbnail is its golden image made small (npm run thumbnails is up to date)', async () => {

	for ( const example of EXAMPLES ) {

		const golden = PNG.sync.read( readFileSync( resolve( GOLDEN_DIR, `example-${example.name}.png` ) ) );
		const thumbnail = PNG.sync.read( readFileSync( resolve( import.meta.dirname, `../../public/thumbnails/${example.name}.png` ) ) );
		const factor = golden.width / thumbnail.width;
		expect( [ thumbnail.width, thumbnail.height ], example.name ).toEqual( [ 320, golden.height / factor ] );
		// A pixel of the thumbnail is the mean of its block of the golden (checked at a few places).
		for ( const [ u, v ] of [[ 0.25, 0.25 ], [ 0.5, 0.5 ], [ 0.8, 0.7 ]] ) {

			const x = Math.floor( u * thumbnail.width ), y = Math.floor( v * thumbnail.height );
			let sum = 0;
			for ( let dy = 0; dy < factor; dy ++ ) {

				for ( let dx = 0; dx < factor; dx ++ ) sum += golden.data[ ( ( y * factor + dy ) * golden.width + x * factor + dx ) * 4 ];

			}

			expect( Math.abs( thumbnail.data[ ( y * thumbnail.width + x ) * 4 ] - sum / ( factor * factor ) ), `${example.name} at ${x}, ${y}` )
				.toBeLessThanOrEqual( 1 );

		}

	}

} );

test( 'every example links the shared favicon, icons and web app manifest', async ( { request } ) => {

	// The pages' HTML only (opening them would start every example's renderer).
	for ( const path of [ '/examples/', ...EXAMPLES.map( ( example ) => `/examples/${example.name}/` ) ] ) {

		const html = await ( await request.get( path ) ).text();
		const links = [[ 'icon', '/favicon.png' ], [ 'apple-touch-icon', '/icon-180.png' ], [ 'manifest', '/manifest.webmanifest' ]];
		for ( const [ rel, href ] of links ) {

			expect( html, `${path} links ${href}` ).toContain( `<link rel="${rel}" href="${href}">` );

		}

	}

	const manifest = await ( await request.get( '/manifest.webmanifest' ) ).json() as { icons: Array<{ src: string; sizes: string }> };
	for ( const icon of manifest.icons ) {

		const response = await request.get( `/${icon.src}` );
		expect( response.headers()[ 'content-type' ], icon.src ).toBe( 'image/png' );
		const size = Number( icon.sizes.split( 'x' )[ 0 ] );
		const png = ( await response.body() ).subarray( 16, 24 ); // IHDR width and height
		expect( [ png.readUInt32BE( 0 ), png.readUInt32BE( 4 ) ], icon.src ).toEqual( [ size, size ] );

	}

} );
