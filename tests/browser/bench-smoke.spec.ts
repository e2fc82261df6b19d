// `npm run bench` runs to the end on a tiny size and writes its JSON and SVG. The numbers are
// not asserted: speed is for the benchmark's ratios, never a test's pass or fail.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { expect, test } from '@playwright/test';
import { BENCH_PAGES } from '../bench/variants.js';

/**
 * One variant of each kind of scene (with the baselines and minimal references they are measured
 * against), one on WebGPURenderer, and the multiview comparison, to keep CI's budget; `npm run
 * bench` runs them all.
 */
const SMOKE = [ 'local-reflections-shadows', 'xr-combined', 'glass-local-refraction', 'spheres-package', 'spheres-group-4', 'webgpu-spheres-package' ];

test( 'npm run bench completes on a tiny size and writes bench.json and bench.svg', async () => {

	test.setTimeout( 10 * 60_000 );
	const out = mkdtempSync( join( tmpdir(), 'bench-smoke-' ) );
	try {

		execFileSync( 'npm', [ 'run', 'bench' ], {
			cwd: resolve( import.meta.dirname, '../..' ),
			env: {
				...process.env, BENCH_SIZE: 'tiny', BENCH_OUT: out, BENCH_PORT: String( 5300 + ( process.pid % 200 ) ),
				BENCH_VARIANTS: SMOKE.join( ',' ), BENCH_ROUNDS: '1', BENCH_FRAMES: '2', BENCH_MULTIVIEW_CLUTTER: '20',
			},
			stdio: 'pipe',
		} );
		const report = JSON.parse( readFileSync( join( out, 'bench.json' ), 'utf8' ) );
		// Every (non-diagnostic) page that holds a smoke variant, whole: its baseline and minimal references come along.
		const expected = BENCH_PAGES.filter( ( p ) => ! p.diagnostic && p.variants.some( ( v ) => SMOKE.includes( v ) ) ).flatMap( ( p ) => p.variants.map( ( v ) => `${p.name}/${v}` ) );
		expect( expected.length ).toBeGreaterThan( SMOKE.length );
		expect( report.results.map( ( r: { page: string; name: string } ) => `${r.page}/${r.name}` ) ).toEqual( expected );
		for ( const r of report.results ) {

			expect( r.repetitions.length ).toBeGreaterThan( 0 );
			expect( Number.isFinite( r.medianMs ) && r.medianMs > 0 ).toBe( true );
			expect( Number.isFinite( r.ratio ) ).toBe( true );

		}

		expect( report.machine.cores ).toBeGreaterThan( 0 );
		expect( existsSync( join( out, 'bench.svg' ) ) ).toBe( true );
		expect( readFileSync( join( out, 'bench.svg' ), 'utf8' ) ).toContain( '<svg' );

	} finally {

		rmSync( out, { recursive: true, force: true } );

	}

} );
