// The benchmark run: every variant side by side in one run, several rounds, medians, ratios.
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { join, resolve } from 'node:path';
import { test, type Page } from '@playwright/test';
import { VARIANTS } from './variants.js';
import { chart, summarise, table, targets } from './report.js';
import type { BenchRun } from './bench.js';

const tiny = process.env.BENCH_SIZE === 'tiny';
const width = tiny ? 160 : 1280;
const height = tiny ? 90 : 720;
const rounds = Number( process.env.BENCH_ROUNDS ?? ( tiny ? 1 : 3 ) );
const frames = Number( process.env.BENCH_FRAMES ?? ( tiny ? 2 : 8 ) );
const outDir = resolve( process.env.BENCH_OUT ?? join( import.meta.dirname, 'results' ) );
/** BENCH_VARIANTS=a,b runs only those (their baselines come along). */
const only = process.env.BENCH_VARIANTS?.split( ',' ).filter( Boolean );
const selected = only ? VARIANTS.filter( ( v ) => only.includes( v.name ) || VARIANTS.some( ( w ) => only.includes( w.name ) && w.baseline === v.name ) ) : VARIANTS;

test( 'benchmark', async ( { browser } ) => {

	const open = async ( xr: boolean ): Promise<Page> => {

		const page = await browser.newPage( { viewport: { width, height } } );
		page.on( 'pageerror', ( error ) => console.error( 'page error:', error.message ) );
		await page.goto( `/tests/bench/bench.html?width=${width}&height=${height}${xr ? '&xr' : ''}` );
		await page.waitForFunction( () => window.bench !== undefined );
		return page;

	};

	const pages = { desktop: await open( false ), xr: selected.some( ( v ) => v.xr ) ? await open( true ) : null };
	const gpu = await pages.desktop.evaluate( () => {

		const gl = document.createElement( 'canvas' ).getContext( 'webgl2' )!;
		const info = gl.getExtension( 'WEBGL_debug_renderer_info' );
		return info ? String( gl.getParameter( info.UNMASKED_RENDERER_WEBGL ) ) : String( gl.getParameter( gl.RENDERER ) );

	} );

	const runs = new Map<string, { repetitions: number[]; budget: BenchRun[ 'budget' ] }>();
	// Rounds interleave the variants, so slow drift of the machine hits all of them alike.
	for ( let round = 0; round < rounds; round ++ ) {

		for ( const variant of selected ) {

			const page = variant.xr ? pages.xr! : pages.desktop;
			const run = await page.evaluate( ( [ name, n ] ) => window.bench.run( name as string, n as number, 1 ), [ variant.name, frames ] ) as BenchRun;
			const entry = runs.get( variant.name ) ?? { repetitions: [], budget: run.budget };
			entry.repetitions.push( ...run.repetitions );
			runs.set( variant.name, entry );
			console.log( `round ${round + 1}/${rounds} ${variant.name}: ${run.repetitions.map( ( ms ) => ms.toFixed( 2 ) ).join( ', ' )} ms/frame, ${run.budget.drawCallsPerEye} draw calls per eye` );

		}

	}

	const results = summarise( runs );
	const goals = targets( results );
	const machine = { cpu: cpus()[ 0 ]?.model ?? 'unknown', cores: cpus().length, gpu, browser: browser.version(), node: process.version };
	const report = { date: new Date().toISOString(), machine, width, height, rounds, framesPerMeasurement: frames, results, targets: goals };

	mkdirSync( outDir, { recursive: true } );
	writeFileSync( join( outDir, 'bench.json' ), JSON.stringify( report, null, 2 ) + '\n' );
	writeFileSync( join( outDir, 'bench.svg' ), chart( results, `Frame time relative to the baseline · ${width}×${height} · ${machine.gpu.slice( 0, 60 )}` ) );
	console.log( `\n${table( results )}\n` );
	for ( const g of goals ) console.log( `${g.met ? 'met    ' : 'NOT MET'} ${g.what}: ${g.measured.toFixed( 2 )} (target ${g.limit})` );
	console.log( `\nwritten: ${join( outDir, 'bench.json' )}, bench.svg` );

} );
