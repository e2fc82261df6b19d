#!/usr/bin/env node
// `npx three-local-cubemap bake scene.glb`: bakes the probes of a glTF file (docs/gltf.md) offline,
// in a headless Chromium, as a page would capture them, and writes the files toFiles() writes
// (probe.json or group.json with the cubes) for LocalCubemap.load / LocalCubemapGroup.load, or with
// --embed a copy of the .glb carrying them (EXT_local_cubemap_bake) that the plugin loads with no capture.
// Exit status: 0 baked, 1 the bake failed (the message says why), 2 bad arguments or input file,
// 3 no Chromium or no Playwright to drive it.
import { createReadStream, existsSync, mkdirSync, realpathSync, statSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { createRequire } from 'node:module';
import { basename, dirname, extname, join, resolve, sep } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const PACKAGE = resolve( dirname( fileURLToPath( import.meta.url ) ), '..' );
const USAGE = `usage: three-local-cubemap bake <scene.glb|scene.gltf> [options]

  --out <dir>          where the files go (default: <scene>-probes/ beside the scene)
  --embed              write a .glb with the baked cubes inside instead (--out <file.glb>, default: <scene>-baked.glb
                       beside the scene); the plugin loads its probes with no capture
  --files <dir>        with --embed, also write the probe files there
  --resolution <n>     face size of every probe (default: each probe's extras.localCubemap.resolution, else 256)
  --format <f>         auto (default: KTX2 where radiance exceeds 1), png or ktx2
  --background <css>   the scene's background colour during the capture (a page's scene.background), e.g. '#8ec5f0'
  --chromium <path>    the Chromium to drive (default: $CHROMIUM_PATH, /usr/bin/chromium, Playwright's own)
  --quiet              no progress bar`;

class UsageError extends Error {}
class NoBrowserError extends Error {}

export function parseArguments( argv ) {

	const [ command, ...rest ] = argv;
	if ( command === undefined || command === '--help' || command === '-h' ) throw new UsageError( '' );
	if ( command !== 'bake' ) throw new UsageError( `unknown command "${command}" (the one command is bake)` );
	const options = { scene: null, out: null, resolution: undefined, format: 'auto', background: null, chromium: null, quiet: false,
		embed: false, files: null };
	const takes = { '--out': 'out', '--resolution': 'resolution', '--format': 'format', '--background': 'background',
		'--chromium': 'chromium', '--files': 'files' };
	for ( let i = 0; i < rest.length; i ++ ) {

		const arg = rest[ i ];
		if ( arg === '--quiet' ) options.quiet = true;
		else if ( arg === '--embed' ) options.embed = true;
		else if ( arg in takes ) {

			if ( rest[ i + 1 ] === undefined ) throw new UsageError( `${arg} needs a value` );
			options[ takes[ arg ] ] = rest[ ++ i ];

		} else if ( arg.startsWith( '--' ) ) throw new UsageError( `unknown option ${arg}` );
		else if ( options.scene === null ) options.scene = arg;
		else throw new UsageError( `one scene at a time (got ${options.scene} and ${arg})` );

	}

	if ( options.scene === null ) throw new UsageError( 'bake needs a scene: three-local-cubemap bake scene.glb' );
	if ( options.resolution !== undefined ) {

		const n = Number( options.resolution );
		const why = `--resolution must be an integer from 1 to 4096, got ${options.resolution}`;
		if ( ! Number.isInteger( n ) || n < 1 || n > 4096 ) throw new UsageError( why );
		options.resolution = n;

	}

	const format = options.format;
	if ( ! [ 'auto', 'png', 'ktx2' ].includes( format ) ) throw new UsageError( `--format must be auto, png or ktx2, got ${format}` );
	if ( options.embed && format === 'png' ) throw new UsageError( '--embed stores KTX2 cubes (linear radiance): drop --format png' );
	if ( options.files !== null && ! options.embed ) throw new UsageError( '--files goes with --embed (without it, --out names the files\' folder)' );
	if ( options.embed && options.out !== null && extname( options.out ).toLowerCase() !== '.glb' ) {

		throw new UsageError( `with --embed, --out names the .glb to write, got ${options.out}` );

	}

	return options;

}

/** The Chromium to drive: --chromium, $CHROMIUM_PATH, Debian's, Playwright's own (as the package's tests find it). */
export function findChromium( given, playwright ) {

	const named = given ?? process.env.CHROMIUM_PATH;
	if ( named ) {

		if ( ! existsSync( named ) ) throw new NoBrowserError( `no Chromium at ${named} (${given ? '--chromium' : 'CHROMIUM_PATH'})` );
		return named;

	}

	if ( existsSync( '/usr/bin/chromium' ) ) return '/usr/bin/chromium';
	let bundled = '';
	try {

		bundled = playwright.chromium.executablePath();

	} catch {

		// Playwright throws when it has no browser of its own.

	}

	if ( bundled && existsSync( bundled ) ) return bundled;
	throw new NoBrowserError( 'no Chromium found: run `npx playwright install chromium`, or name one with --chromium <path> ' +
		'(or CHROMIUM_PATH)' );

}

/** Playwright's browser driver, from the project that runs the command or from beside this package. */
async function loadPlaywright() {

	for ( const from of [ join( process.cwd(), 'package.json' ), join( PACKAGE, 'package.json' ) ] ) {

		for ( const name of [ 'playwright-core', 'playwright', '@playwright/test' ] ) {

			try {

				const module = await import( pathToFileURL( createRequire( from ).resolve( name ) ).href );
				return module.chromium ? module : module.default;

			} catch {

				// Not there: try the next.

			}

		}

	}

	throw new NoBrowserError( 'the bake drives Chromium with Playwright, which is not installed: npm install --save-dev playwright-core ' +
		'(then npx playwright install chromium, or --chromium <path>)' );

}

function threeDirectory() {

	for ( const from of [ join( process.cwd(), 'package.json' ), join( PACKAGE, 'package.json' ) ] ) {

		try {

			return dirname( dirname( createRequire( from ).resolve( 'three' ) ) ); // …/three/build/three.cjs

		} catch {

			// Not there: try the next.

		}

	}

	throw new UsageError( 'three is not installed (npm install three): the bake renders with the project\'s three.js' );

}

const TYPES = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.html': 'text/html', '.glb': 'model/gltf-binary',
	'.gltf': 'model/gltf+json', '.bin': 'application/octet-stream', '.png': 'image/png', '.jpg': 'image/jpeg', '.ktx2': 'image/ktx2' };

const PAGE = `<!doctype html><html><head><meta charset="utf-8"><title>bake</title>
<script type="importmap">{ "imports": { "three": "/three/build/three.module.js", "three/examples/jsm/": "/three/examples/jsm/",
"three-local-cubemap": "/package/dist/three-local-cubemap.js" } }</script>
<script type="module" src="/package/bin/bake-page.js"></script></head><body></body></html>`;

/** Serves the page, three, this package and the scene's folder (a .gltf's buffers and images beside it). */
function serve( scene ) {

	const roots = { '/three/': threeDirectory(), '/package/': PACKAGE, '/scene/': dirname( scene ) };
	const server = createServer( ( request, response ) => {

		const path = decodeURIComponent( new URL( request.url, 'http://localhost' ).pathname );
		if ( path === '/' ) return response.writeHead( 200, { 'content-type': 'text/html' } ).end( PAGE );
		const prefix = Object.keys( roots ).find( ( p ) => path.startsWith( p ) );
		const file = prefix && resolve( roots[ prefix ], path.slice( prefix.length ) );
		if ( ! file || ! file.startsWith( roots[ prefix ] + sep ) || ! existsSync( file ) || ! statSync( file ).isFile() ) {

			return response.writeHead( 404 ).end();

		}

		response.writeHead( 200, { 'content-type': TYPES[ extname( file ) ] ?? 'application/octet-stream' } );
		createReadStream( file ).pipe( response );

	} );
	return new Promise( ( done ) => server.listen( 0, '127.0.0.1', () => done( server ) ) );

}

function progressBar( quiet ) {

	const tty = process.stderr.isTTY;
	let last = - 1;
	return ( fraction, step ) => {

		if ( quiet ) return;
		const percent = Math.round( fraction * 100 );
		if ( tty ) {

			const filled = Math.round( fraction * 30 );
			const bar = `${'#'.repeat( filled )}${'-'.repeat( 30 - filled )}`;
			process.stderr.write( `\r  [${bar}] ${String( percent ).padStart( 3 )}% ${step.padEnd( 16 )}` );
			if ( fraction >= 1 ) process.stderr.write( '\n' );

		} else if ( Math.floor( percent / 10 ) > Math.floor( last / 10 ) || fraction >= 1 ) process.stderr.write( `  ${percent}% ${step}\n` );

		last = percent;

	};

}

function writeFiles( folder, files ) {

	mkdirSync( folder, { recursive: true } );
	for ( const file of files ) writeFileSync( join( folder, file.name ), Buffer.from( file.base64, 'base64' ) );

}

export async function bake( options ) {

	const scene = resolve( options.scene );
	if ( ! existsSync( scene ) || ! statSync( scene ).isFile() ) throw new UsageError( `no scene file at ${scene}` );
	if ( ! [ '.glb', '.gltf' ].includes( extname( scene ).toLowerCase() ) ) throw new UsageError( `${scene} is not a .glb or .gltf file` );
	if ( ! existsSync( join( PACKAGE, 'dist', 'three-local-cubemap.js' ) ) ) {

		throw new UsageError( `the package is not built (${join( PACKAGE, 'dist' )} is missing): npm run build` );

	}

	const stem = join( dirname( scene ), basename( scene, extname( scene ) ) );
	const out = resolve( options.out ?? ( options.embed ? `${stem}-baked.glb` : `${stem}-probes` ) );
	if ( options.embed && out === scene ) throw new UsageError( `--out ${options.out} is the scene itself: --embed writes a copy` );
	const playwright = await loadPlaywright();
	const executablePath = findChromium( options.chromium, playwright );
	const server = await serve( scene );
	let browser = null;
	try {

		browser = await playwright.chromium.launch( { executablePath, args: [ '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
			'--ignore-gpu-blocklist', '--no-sandbox' ] } );
		const page = await browser.newPage();
		const errors = [];
		page.on( 'pageerror', ( error ) => errors.push( error.message ) );
		const progress = progressBar( options.quiet );
		await page.exposeFunction( 'reportBakeProgress', progress );
		await page.goto( `http://127.0.0.1:${server.address().port}/` );
		await page.waitForFunction( () => typeof window.bakeScene === 'function', null, { timeout: 60_000 } ).catch( () => {

			throw new Error( `the bake page did not start${errors.length ? `: ${errors.join( '; ' )}` : ''}` );

		} );
		const url = `/scene/${encodeURIComponent( basename( scene ) )}`;
		const format = options.embed ? 'ktx2' : options.format;
		const result = await page.evaluate( ( o ) => window.bakeScene( o ),
			{ url, resolution: options.resolution, format, background: options.background } );
		const folder = options.embed ? options.files && resolve( options.files ) : out;
		if ( folder ) writeFiles( folder, result.files );
		if ( options.embed ) {

			// Only --embed needs glTF-Transform: imported here, not at the top.
			const { embedBake } = await import( './embed.mjs' );
			const glb = await embedBake( scene, result.files, result.nodes );
			mkdirSync( dirname( out ), { recursive: true } );
			writeFileSync( out, glb );
			return { out, ...result, bytes: glb.byteLength };

		}

		return { out, ...result };

	} finally {

		await browser?.close();
		server.close();

	}

}

async function main() {

	let options;
	try {

		options = parseArguments( process.argv.slice( 2 ) );
		const started = Date.now();
		const { out, files, probes, group, bytes: glb } = await bake( options );
		const bytes = files.reduce( ( sum, f ) => sum + Math.floor( f.base64.length * 3 / 4 ), 0 );
		const seconds = ( ( Date.now() - started ) / 1000 ).toFixed( 1 );
		const load = group ? 'LocalCubemapGroup.load( \'…/group.json\' )' : 'LocalCubemap.load( \'…/probe.json\' )';
		const baked = `baked ${probes.length} probe${probes.length > 1 ? 's' : ''} (${probes.join( ', ' )}) in ${seconds} s: `;
		if ( options.embed ) {

			console.log( `${baked}${out} (${( glb / 1024 ).toFixed( 0 )} kB, the cubes inside); load it with LocalCubemapGLTFPlugin: no capture` );

		} else console.log( `${baked}${files.length} files, ${( bytes / 1024 ).toFixed( 0 )} kB, in ${out}; load with ${load}` );
		return 0;

	} catch ( error ) {

		if ( error instanceof UsageError ) {

			if ( error.message ) console.error( `three-local-cubemap: ${error.message}` );
			console.error( USAGE );
			return 2;

		}

		const message = String( error?.message ?? error ).replace( /^page\.evaluate: /, '' );
		console.error( `three-local-cubemap bake: ${error instanceof NoBrowserError ? '' : 'failed: '}${message}` );
		return error instanceof NoBrowserError ? 3 : 1;

	}

}

// Run as the command (npx links it from node_modules/.bin), not when a test imports it.
if ( process.argv[ 1 ] && realpathSync( process.argv[ 1 ] ) === fileURLToPath( import.meta.url ) ) process.exitCode = await main();
