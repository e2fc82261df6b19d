// The benchmark run: every variant side by side in one run, several rounds, medians, ratios.
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { join, resolve } from 'node:path';
import { test, type Page } from '@playwright/test';
import { VARIANTS, type BenchVariant } from './variants.js';
import { chart, comparisons, summarise, table, targets } from './report.js';
import type { BenchRun } from './bench.js';
import { cpuNanoseconds, descendants, HAS_PROC } from './cpuTime.js';

const tiny = process.env.BENCH_SIZE === 'tiny';
const width = tiny ? 160 : 1280;
const height = tiny ? 90 : 720;
/** The spheres scene's square canvas (512² as in issue 11). */
const spheresSize = Number( process.env.BENCH_SPHERES_SIZE ?? ( tiny ? 128 : 512 ) );
const rounds = Number( process.env.BENCH_ROUNDS ?? ( tiny ? 1 : 3 ) );
const frames = Number( process.env.BENCH_FRAMES ?? ( tiny ? 2 : 8 ) );
const outDir = resolve( process.env.BENCH_OUT ?? join( import.meta.dirname, 'results' ) );
/** BENCH_VARIANTS=a,b runs only those (their baselines and minimal references come along). */
const only = process.env.BENCH_VARIANTS?.split( ',' ).filter( Boolean );
const selected = only ? VARIANTS.filter( ( v ) => only.includes( v.name )
	|| VARIANTS.some( ( w ) => only.includes( w.name ) && ( w.baseline === v.name || w.reference === v.name ) ) ) : VARIANTS;

type PageKind = 'desktop' | 'xr' | 'spheres' | 'spheres-webgpu';
const pageKind = ( v: BenchVariant ): PageKind => ( v.renderer === 'webgpu' ? 'spheres-webgpu' : v.spheres ? 'spheres' : v.xr ? 'xr'
	: 'desktop' );

/** Mean absolute difference (0–255) of two thumbnails. */
function imageDifference( a: number[], b: number[] ): number {

	let sum = 0;
	for ( let i = 0; i < a.length; i ++ ) sum += Math.abs( a[ i ] - b[ i ] );
	return sum / a.length;

}

/** Mean |difference| below which the two renderers draw "the same" spheres. */
const SAME_ACROSS_RENDERERS = 2.0;

/**
 * A reference that renders something else than the package would make its ratio meaningless:
 * the package must draw what its minimal reference draws, and each technique must change the image.
 */
function checkImages( thumbnails: Map<string, number[]> ): string[] {

	const lines: string[] = [];
	// Across the two renderers 'same' allows more: their PMREMs and shading differ in the last bits.
	const pairs: Array<[ string, string, 'same' | 'different', number? ]> = [
		[ 'spheres-package', 'spheres-minimal', 'same' ],
		[ 'spheres-package-shadow', 'spheres-minimal-shadow', 'same' ],
		[ 'spheres-minimal', 'spheres-plain', 'different' ],
		[ 'spheres-minimal-shadow', 'spheres-minimal', 'different' ],
		[ 'spheres-group-4', 'spheres-minimal-blend-4', 'same' ],
		[ 'spheres-group-4', 'spheres-group-2', 'different' ],
		[ 'webgpu-spheres-plain', 'spheres-plain', 'same', SAME_ACROSS_RENDERERS ],
		[ 'webgpu-spheres-package', 'spheres-package', 'same', SAME_ACROSS_RENDERERS ],
		[ 'webgpu-spheres-package', 'webgpu-spheres-plain', 'different' ],
	];
	for ( const [ a, b, expect, sameBelow = 1.0 ] of pairs ) {

		const ta = thumbnails.get( a ), tb = thumbnails.get( b );
		if ( ! ta || ! tb ) continue;
		const d = imageDifference( ta, tb );
		const ok = expect === 'same' ? d < sameBelow : d > 4.0;
		lines.push( `image ${a} vs ${b}: mean |difference| ${d.toFixed( 2 )} / 255 (expected ${expect === 'same' ? `< ${sameBelow}` : '> 4'})` );
		if ( ! ok ) throw new Error( `bench self-check: ${a} and ${b} should draw ` +
			`${expect === 'same' ? 'the same image' : 'different images'}, mean |difference| ${d.toFixed( 2 )} / 255` );

	}

	return lines;

}

test( 'benchmark', async ( { browser } ) => {

	const open = async ( kind: PageKind ): Promise<Page> => {

		const [ w, h ] = kind.startsWith( 'spheres' ) ? [ spheresSize, spheresSize ] : [ width, height ];
		const page = await browser.newPage( { viewport: { width: w, height: h } } );
		page.on( 'pageerror', ( error ) => console.error( 'page error:', error.message ) );
		const probe = tiny ? '&probeResolution=32' : '';
		await page.goto( kind === 'spheres-webgpu'
			? `/tests/bench/bench-webgpu.html?width=${w}&height=${h}${probe}`
			: `/tests/bench/bench.html?width=${w}&height=${h}${kind === 'xr' ? '&xr' : ''}${kind === 'spheres' ? `&scene=spheres${probe}` : ''}` );
		await page.waitForFunction( () => window.bench !== undefined );
		return page;

	};

	const pages = new Map<PageKind, Page>();
	for ( const kind of new Set( selected.map( pageKind ) ) ) pages.set( kind, await open( kind ) );
	const gpu = await [ ...pages.values() ][ 0 ].evaluate( () => {

		const gl = document.createElement( 'canvas' ).getContext( 'webgl2' )!;
		const info = gl.getExtension( 'WEBGL_debug_renderer_info' );
		return info ? String( gl.getParameter( info.UNMASKED_RENDERER_WEBGL ) ) : String( gl.getParameter( gl.RENDERER ) );

	} );

	const runs = new Map<string, { repetitions: number[]; wall: number[]; budget: BenchRun[ 'budget' ] }>();
	const thumbnails = new Map<string, number[]>();
	const clock = HAS_PROC ? 'cpu' : 'wall';
	// Rounds interleave the variants, so slow drift of the machine hits all of them alike.
	for ( let round = 0; round < rounds; round ++ ) {

		for ( const variant of selected ) {

			const page = pages.get( pageKind( variant ) )!;
			await page.evaluate( ( name ) => window.bench.prepare( name ), variant.name );
			const pids = HAS_PROC ? descendants( process.pid ) : [];
			const before = HAS_PROC ? cpuNanoseconds( pids ) : 0;
			const run = await page.evaluate( ( [ name, n ] ) => window.bench.run( name as string, n as number, 1 ),
				[ variant.name, frames ] ) as BenchRun;
			const cpuMs = HAS_PROC ? ( cpuNanoseconds( pids ) - before ) / 1e6 / frames : NaN;
			await page.evaluate( ( name ) => window.bench.release( name ), variant.name );
			const entry = runs.get( variant.name ) ?? { repetitions: [], wall: [], budget: run.budget };
			entry.repetitions.push( clock === 'cpu' ? cpuMs : run.repetitions[ 0 ] );
			entry.wall.push( ...run.repetitions );
			runs.set( variant.name, entry );
			if ( run.thumbnail ) thumbnails.set( variant.name, run.thumbnail );
			console.log( `round ${round + 1}/${rounds} ${variant.name}: ${run.repetitions.map( ( ms ) => ms.toFixed( 2 ) ).join( ', ' )} ` +
				`ms/frame wall, ${cpuMs.toFixed( 2 )} ms/frame CPU, ${run.budget.drawCallsPerEye} draw calls per eye` );

		}

	}

	const imageChecks = checkImages( thumbnails );
	const results = summarise( runs );
	const goals = targets( results );
	const sideBySide = comparisons( results );
	const machine = { cpu: cpus()[ 0 ]?.model ?? 'unknown', cores: cpus().length, gpu, browser: browser.version(), node: process.version };
	const report = { date: new Date().toISOString(), machine, clock, width, height, spheresSize, rounds, framesPerMeasurement: frames,
		results, targets: goals, comparisons: sideBySide, imageChecks };

	mkdirSync( outDir, { recursive: true } );
	writeFileSync( join( outDir, 'bench.json' ), JSON.stringify( report, null, 2 ) + '\n' );
	writeFileSync( join( outDir, 'bench.svg' ),
		chart( results, `${clock === 'cpu' ? 'CPU' : 'Wall'} time per frame relative to the baseline · ${width}×${height} (spheres ` +
			`${spheresSize}²) · ${machine.gpu.slice( 0, 60 )}` ) );
	console.log( `\n${table( results, clock )}\n` );
	for ( const line of imageChecks ) console.log( line );
	for ( const c of sideBySide ) console.log( `${c.what}: ${c.ratio.toFixed( 3 )}` );
	for ( const g of goals ) console.log( `${g.met ? 'met    ' : 'NOT MET'} ${g.what}: ${g.measured.toFixed( 2 )} (target ${g.limit})` );
	console.log( `\nwritten: ${join( outDir, 'bench.json' )}, bench.svg` );

} );
