// Multiview against per-eye stereo, StereoReflector on WebGPURenderer (WebGL2 backend) in the
// emulated headset: the same scene (a mirror, a marker, `clutter` boxes seen directly and
// reflected) in a session with multiview (both eyes in one draw, main pass and reflection pass)
// and one without (three draws each eye; the mirror renders one pass per eye). Each mode against
// its own mirror-less scene, and multiview over per-eye; CPU time of the browser's processes per
// frame, rounds interleaved. SwiftShader rasterises on the CPU, so this counts draw-call overhead
// and pixels alike; a headset's GPU would show the draw-call saving alone.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { test, type Page } from '@playwright/test';
import { cpuNanoseconds, descendants, HAS_PROC } from './cpuTime.js';
import { median } from './report.js';

const rounds = Number( process.env.BENCH_ROUNDS ?? 3 );
const frames = Number( process.env.BENCH_FRAMES ?? 8 );
const clutter = Number( process.env.BENCH_MULTIVIEW_CLUTTER ?? 400 );
const outDir = resolve( process.env.BENCH_OUT ?? join( import.meta.dirname, 'results' ) );

test( 'multiview vs per-eye stereo reflections (WebGPURenderer)', async ( { browser } ) => {

	const open = async ( multiview: boolean ): Promise<Page> => {

		const page = await browser.newPage( { viewport: { width: 512, height: 256 } } );
		page.on( 'pageerror', ( error ) => console.error( 'page error:', error.message ) );
		await page.goto( `/tests/browser/pages/webgpu-multiview.html?multiview=${multiview ? 1 : 0}` );
		await page.waitForFunction( () => window.__mvTestReady === true, null, { timeout: 120_000 } );
		return page;

	};

	const pages = { multiview: await open( true ), perEye: await open( false ) };
	const cases = [
		{ name: 'multiview-plain', page: pages.multiview, placement: 'none' },
		{ name: 'multiview-mirror', page: pages.multiview, placement: 'front' },
		{ name: 'per-eye-plain', page: pages.perEye, placement: 'none' },
		{ name: 'per-eye-mirror', page: pages.perEye, placement: 'front' },
	] as const;

	const cpu = new Map<string, number[]>();
	const wall = new Map<string, number[]>();
	const info = new Map<string, unknown>();
	for ( let round = 0; round < rounds; round ++ ) {

		for ( const c of cases ) {

			// Only the measured page is in a session: an idle session still runs its frame loop (and the polyfill's composite).
			const other = c.page === pages.multiview ? pages.perEye : pages.multiview;
			await other.evaluate( () => window.__mvTest.exit() );
			if ( ! await c.page.evaluate( () => window.__mvTest.inSession() ) ) await c.page.evaluate( () => window.__mvTest.enter() );
			await c.page.evaluate( ( [ placement, n ] ) => window.__mvTest.build( placement as 'front', n as number ), [ c.placement, clutter ] );
			await c.page.evaluate( () => window.__mvTest.frames( 2 ) ); // compile
			const pids = HAS_PROC ? descendants( process.pid ) : [];
			const before = HAS_PROC ? cpuNanoseconds( pids ) : 0;
			const run = await c.page.evaluate( ( n ) => window.__mvTest.measure( n ), frames );
			const cpuMs = HAS_PROC ? ( cpuNanoseconds( pids ) - before ) / 1e6 / ( frames + 1 ) : NaN;
			cpu.set( c.name, [ ...( cpu.get( c.name ) ?? [] ), cpuMs ] );
			wall.set( c.name, [ ...( wall.get( c.name ) ?? [] ), run.wallMs ] );
			info.set( c.name, await c.page.evaluate( () => window.__mvTest.info() ) );
			console.log( `round ${round + 1}/${rounds} ${c.name}: ${cpuMs.toFixed( 2 )} ms/frame CPU, ${run.wallMs.toFixed( 2 )} ms/frame wall, ` +
				`${run.drawCalls} draw calls` );

		}

	}

	const clock = HAS_PROC ? cpu : wall;
	const ms = ( name: string ) => median( clock.get( name ) as number[] );
	const results = {
		date: new Date().toISOString(), clock: HAS_PROC ? 'cpu' : 'wall', rounds, frames, clutter,
		msPerFrame: Object.fromEntries( cases.map( ( c ) => [ c.name, ms( c.name ) ] ) ),
		mirrorInfo: { multiview: info.get( 'multiview-mirror' ), perEye: info.get( 'per-eye-mirror' ) },
		ratios: {
			'multiview mirror / multiview plain': ms( 'multiview-mirror' ) / ms( 'multiview-plain' ),
			'per-eye mirror / per-eye plain': ms( 'per-eye-mirror' ) / ms( 'per-eye-plain' ),
			'multiview plain / per-eye plain': ms( 'multiview-plain' ) / ms( 'per-eye-plain' ),
			'multiview mirror / per-eye mirror': ms( 'multiview-mirror' ) / ms( 'per-eye-mirror' ),
		},
	};
	for ( const [ what, ratio ] of Object.entries( results.ratios ) ) console.log( `${what}: ${ratio.toFixed( 3 )}` );
	mkdirSync( outDir, { recursive: true } );
	writeFileSync( join( outDir, 'multiview.json' ), JSON.stringify( results, null, 2 ) + '\n' );

} );
