// The benchmark run, one page of at most four variants at a time (more thrash SwiftShader's
// routine cache): every variant prepared, then rounds whose order rotates, each variant's turn two
// untimed warm-up frames and then the timed frames (each finished by a one-pixel readPixels).
// Ratios are taken round by round on the same page, their median and spread reported.
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { join, resolve } from 'node:path';
import { test, type Browser, type Page } from '@playwright/test';
import { BENCH_PAGES, VARIANTS, type BenchPageSpec, type BenchVariant } from './variants.js';
import { chart, comparisons, formatRatio, summarisePage, table, targets, type Clock, type VariantResult, type VariantRounds } from './report.js';
import type { BenchRun } from './bench.js';
import { cpuNanoseconds, descendants, gpuProcess, HAS_PROC } from './cpuTime.js';

const tiny = process.env.BENCH_SIZE === 'tiny';
const width = tiny ? 160 : 1280;
const height = tiny ? 90 : 720;
/** The spheres scene's square canvas (512² as in issue 11). */
const spheresSize = Number( process.env.BENCH_SPHERES_SIZE ?? ( tiny ? 128 : 512 ) );
const rounds = Number( process.env.BENCH_ROUNDS ?? ( tiny ? 1 : 7 ) );
const frames = Number( process.env.BENCH_FRAMES ?? ( tiny ? 2 : 8 ) );
/** Untimed frames after every switch of variant. */
const warmFrames = Number( process.env.BENCH_WARM_FRAMES ?? 2 );
const outDir = resolve( process.env.BENCH_OUT ?? join( import.meta.dirname, 'results' ) );
/** BENCH_PAGES=a,b runs those pages (diagnostic ones too); BENCH_VARIANTS=a,b the pages that hold them (not diagnostic ones). */
const onlyPages = process.env.BENCH_PAGES?.split( ',' ).filter( Boolean );
const onlyVariants = process.env.BENCH_VARIANTS?.split( ',' ).filter( Boolean );
for ( const name of onlyPages ?? [] ) if ( ! BENCH_PAGES.some( ( p ) => p.name === name ) ) throw new Error( `BENCH_PAGES: no page ${name}` );
for ( const name of onlyVariants ?? [] ) if ( ! VARIANTS.some( ( v ) => v.name === name ) ) throw new Error( `BENCH_VARIANTS: no variant ${name}` );
const selectedPages = BENCH_PAGES.filter( ( p ) => onlyPages ? onlyPages.includes( p.name )
	: onlyVariants ? ! p.diagnostic && p.variants.some( ( v ) => onlyVariants.includes( v ) ) : ! p.diagnostic );

type PageKind = 'desktop' | 'xr' | 'spheres' | 'spheres-webgpu';
const pageKind = ( v: BenchVariant ): PageKind => ( v.renderer === 'webgpu' ? 'spheres-webgpu' : v.spheres ? 'spheres' : v.xr ? 'xr' : 'desktop' );
const variantNamed = ( name: string ): BenchVariant => VARIANTS.find( ( v ) => v.name === name )!;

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
		[ 'webgpu-spheres-minimal', 'webgpu-spheres-package', 'same' ],
		[ 'webgpu-spheres-package-shadow', 'webgpu-spheres-minimal-shadow', 'same' ],
		[ 'webgpu-spheres-minimal-shadow', 'webgpu-spheres-minimal', 'different' ],
		[ 'webgpu-spheres-package-shadow', 'spheres-package-shadow', 'same', SAME_ACROSS_RENDERERS ],
		[ 'webgpu-spheres-plain', 'spheres-plain', 'same', SAME_ACROSS_RENDERERS ],
		[ 'webgpu-spheres-package', 'spheres-package', 'same', SAME_ACROSS_RENDERERS ],
		[ 'webgpu-spheres-package', 'webgpu-spheres-plain', 'different' ],
	];
	// A piece switched off must be a no-op here, or its row would time another image.
	for ( const v of VARIANTS ) if ( v.without ) pairs.push( [ v.name, v.spheres === 'package' ? 'spheres-package' : 'spheres-package-shadow', 'same' ] );
	for ( const [ a, b, expect, sameBelow = 1.0 ] of pairs ) {

		const ta = thumbnails.get( a ), tb = thumbnails.get( b );
		if ( ! ta || ! tb ) continue;
		const d = imageDifference( ta, tb );
		const ok = expect === 'same' ? d < sameBelow : d > 4.0;
		lines.push( `image ${a} vs ${b}: mean |difference| ${d.toFixed( 2 )} / 255 (expected ${expect === 'same' ? `< ${sameBelow}` : '> 4'})` );
		if ( ! ok ) throw new Error( `bench self-check: ${a} and ${b} should draw ${expect === 'same' ? 'the same image' : 'different images'}, mean |difference| ${d.toFixed( 2 )} / 255` );

	}

	return lines;

}

/** A fresh browser page for one bench page's variants (all of one kind). */
async function openPage( browser: Browser, spec: BenchPageSpec ): Promise<Page> {

	const kinds = new Set( spec.variants.map( ( name ) => pageKind( variantNamed( name ) ) ) );
	if ( kinds.size !== 1 || spec.variants.length > 4 ) throw new Error( `bench page ${spec.name}: at most four variants of one kind` );
	const kind = [ ...kinds ][ 0 ];
	const [ w, h ] = kind.startsWith( 'spheres' ) ? [ spheresSize, spheresSize ] : [ width, height ];
	const page = await browser.newPage( { viewport: { width: w, height: h } } );
	page.on( 'pageerror', ( error ) => console.error( 'page error:', error.message ) );
	const probe = tiny ? '&probeResolution=32' : '';
	await page.goto( kind === 'spheres-webgpu'
		? `/tests/bench/bench-webgpu.html?width=${w}&height=${h}${probe}`
		: `/tests/bench/bench.html?width=${w}&height=${h}${kind === 'xr' ? '&xr' : ''}${kind === 'spheres' ? `&scene=spheres${probe}` : ''}` );
	await page.waitForFunction( () => window.bench !== undefined );
	return page;

}

/** CPU nanoseconds so far of the GPU process and of every browser process. */
function cpuNow( pids: number[], gpu: number | null ): { gpu: number; browser: number } {

	return { gpu: gpu === null ? NaN : cpuNanoseconds( [ gpu ] ), browser: cpuNanoseconds( pids ) };

}

/** Every round of one page: the rounds' order rotates, so no variant always follows the same one. */
async function runPage( page: Page, spec: BenchPageSpec, thumbnails: Map<string, number[]> ): Promise<Map<string, VariantRounds>> {

	const runs = new Map<string, VariantRounds>();
	const n = spec.variants.length;
	for ( let round = 0; round < rounds; round ++ ) {

		for ( let k = 0; k < n; k ++ ) {

			const name = spec.variants[ ( round + k ) % n ];
			await page.evaluate( ( v ) => window.bench.prepare( v ), name );
			await page.evaluate( ( [ v, f ] ) => window.bench.warm( v as string, f as number ), [ name, warmFrames ] );
			const pids = HAS_PROC ? descendants( process.pid ) : [];
			const gpu = HAS_PROC ? gpuProcess( pids ) : null;
			const before = HAS_PROC ? cpuNow( pids, gpu ) : { gpu: NaN, browser: NaN };
			const run = await page.evaluate( ( [ v, f ] ) => window.bench.run( v as string, f as number, 1 ), [ name, frames ] ) as BenchRun;
			const after = HAS_PROC ? cpuNow( pids, gpu ) : { gpu: NaN, browser: NaN };
			await page.evaluate( ( v ) => window.bench.release( v ), name );
			const entry = runs.get( name ) ?? { gpu: [], browser: [], wall: [], budget: run.budget };
			entry.gpu.push( ( after.gpu - before.gpu ) / 1e6 / frames );
			entry.browser.push( ( after.browser - before.browser ) / 1e6 / frames );
			entry.wall.push( run.repetitions[ 0 ] );
			runs.set( name, entry );
			if ( run.thumbnail ) thumbnails.set( name, run.thumbnail );
			console.log( `${spec.name} round ${round + 1}/${rounds} ${name}: ${entry.wall.at( - 1 )!.toFixed( 2 )} ms/frame wall, ${entry.gpu.at( - 1 )!.toFixed( 2 )} GPU process, ${entry.browser.at( - 1 )!.toFixed( 2 )} browser CPU, load ${loadavg()[ 0 ].toFixed( 1 )}` );

		}

	}

	return runs;

}

test( 'benchmark', async ( { browser } ) => {

	const thumbnails = new Map<string, number[]>();
	const results: VariantResult[] = [];
	const loads: number[] = [ loadavg()[ 0 ] ];
	let gpu = '';
	let clock: Clock = 'wall';
	for ( const spec of selectedPages ) {

		const page = await openPage( browser, spec );
		if ( ! gpu ) {

			gpu = await page.evaluate( () => {

				const gl = document.createElement( 'canvas' ).getContext( 'webgl2' )!;
				const info = gl.getExtension( 'WEBGL_debug_renderer_info' );
				return info ? String( gl.getParameter( info.UNMASKED_RENDERER_WEBGL ) ) : String( gl.getParameter( gl.RENDERER ) );

			} );
			// The GPU process's CPU time where /proc shows it: SwiftShader draws there, and CPU time
			// waits for no other process (wall time does, on a loaded machine).
			clock = HAS_PROC && gpuProcess( descendants( process.pid ) ) !== null ? 'gpu' : HAS_PROC ? 'browser' : 'wall';

		}

		const runs = await runPage( page, spec, thumbnails );
		await page.close();
		loads.push( loadavg()[ 0 ] );
		results.push( ...summarisePage( spec.name, spec.variants, runs, clock ) );

	}

	const imageChecks = checkImages( thumbnails );
	const goals = targets( results );
	const sideBySide = comparisons( results );
	const machine = { cpu: cpus()[ 0 ]?.model ?? 'unknown', cores: cpus().length, gpu, browser: browser.version(), node: process.version };
	const load = { min: Math.min( ...loads ), max: Math.max( ...loads ) };
	const report = {
		date: new Date().toISOString(), machine, loadAverage: load, clock, width, height, spheresSize, rounds, framesPerMeasurement: frames,
		warmUpFramesPerSwitch: warmFrames,
		pages: selectedPages, results, targets: goals, comparisons: sideBySide, imageChecks,
	};

	mkdirSync( outDir, { recursive: true } );
	writeFileSync( join( outDir, 'bench.json' ), JSON.stringify( report, null, 2 ) + '\n' );
	writeFileSync( join( outDir, 'bench.svg' ), chart( results, `${clock} clock, per-round ratios to each page's baseline · ${width}×${height} (spheres ${spheresSize}²) · ${machine.gpu.slice( 0, 60 )}` ) );
	console.log( `\n${table( results, clock )}\n` );
	console.log( `load average (1 min) ${load.min.toFixed( 1 )}–${load.max.toFixed( 1 )} on ${machine.cores} cores; ratios on the ${clock} clock` );
	for ( const v of results.filter( ( r ) => r.toReferenceByClock ) ) {

		console.log( `${v.name} ÷ ${v.reference}: ${( [ 'gpu', 'browser', 'wall' ] as Clock[] ).map( ( c ) => `${c} ${formatRatio( v.toReferenceByClock![ c ] )}` ).join( ' · ' )}` );

	}

	for ( const line of imageChecks ) console.log( line );
	for ( const c of sideBySide ) console.log( `${c.what}: ${c.ratio.toFixed( 3 )}` );
	for ( const g of goals ) console.log( `${g.verdict.padEnd( 9 )} ${g.what}: ${g.measured.toFixed( 3 )} (spread ${g.spread.toFixed( 3 )}, target ${g.limit})` );
	console.log( `\nwritten: ${join( outDir, 'bench.json' )}, bench.svg` );

} );
