// `npm run bench` runs to the end on a tiny size and writes its JSON and SVG. The numbers are
// not asserted: speed is for the benchmark's ratios, never a test's pass or fail.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { expect, test } from '@playwright/test';
import { BENCH_PAGES } from '../bench/variants.js';

/**
 * Three pages, one of each kind of scene the bench drives: the Ice Cave in an emulated headset
 * (probe, reflector, multiview), the spheres with their minimal reference on WebGLRenderer, and on
 * WebGPURenderer. A page is run whole (its baseline and references come along); `npm run bench`
 * runs them all.
 */
const SMOKE_PAGES = [ 'cave-xr', 'spheres-reflections', 'webgpu-reflections' ];

test( 'npm run bench completes on a tiny size and writes bench.json and bench.svg', async () => {

	test.setTimeout( 10 * 60_000 );
	const out = mkdtempSync( join( tmpdir(), 'bench-smoke-' ) );
	try {

		execFileSync( 'npm', [ 'run', 'bench' ], {
			cwd: resolve( import.meta.dirname, '../..' ),
			env: {
				...process.env, BENCH_SIZE: 'tiny', BENCH_OUT: out, BENCH_PORT: String( 5300 + ( process.pid % 200 ) ),
				BENCH_PAGES: SMOKE_PAGES.join( ',' ), BENCH_ROUNDS: '1', BENCH_FRAMES: '2', BENCH_MULTIVIEW_CLUTTER: '20',
			},
			stdio: 'pipe',
		} );
		const report = JSON.parse( readFileSync( join( out, 'bench.json' ), 'utf8' ) );
		const expected = BENCH_PAGES.filter( ( p ) => SMOKE_PAGES.includes( p.name ) ).flatMap( ( p ) => p.variants.map( ( v ) => `${p.name}/${v}` ) );
		expect( expected.length ).toBeGreaterThan( SMOKE_PAGES.length );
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
