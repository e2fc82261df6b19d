// Golden-image comparison: a per-pixel threshold and a budget of differing pixels.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { PNG } from 'pngjs';

export const GOLDEN_DIR = resolve( import.meta.dirname, '../../golden' );
/** `npm run test:update` sets this: goldens are rewritten, on purpose only. */
export const UPDATE_GOLDEN = process.env.UPDATE_GOLDEN === '1';

export interface GoldenResult {
	differing: number;
	total: number;
	fraction: number;
	updated: boolean;
	/** Why the comparison could not be made (size mismatch, missing golden). */
	problem?: string;
}

export function decodeDataUrl( dataUrl: string ): Buffer {

	const prefix = 'data:image/png;base64,';
	if ( ! dataUrl.startsWith( prefix ) ) throw new Error( 'expected a PNG data URL' );
	return Buffer.from( dataUrl.slice( prefix.length ), 'base64' );

}

/**
 * Compares a PNG with tests/golden/<name>.png. A pixel differs when any channel differs by
 * more than `threshold` (0–255). Writes actual and diff images beside the test output on failure.
 */
export function compareGolden( name: string, png: Buffer, threshold = 12, outputDir = 'test-results/golden' ): GoldenResult {

	const goldenPath = join( GOLDEN_DIR, `${name}.png` );
	const actual = PNG.sync.read( png );
	const total = actual.width * actual.height;

	if ( UPDATE_GOLDEN ) {

		mkdirSync( dirname( goldenPath ), { recursive: true } );
		writeFileSync( goldenPath, png );
		return { differing: 0, total, fraction: 0, updated: true };

	}

	if ( ! existsSync( goldenPath ) ) {

		return { differing: total, total, fraction: 1, updated: false,
			problem: `no golden image ${goldenPath}; run npm run test:update and look at it` };

	}

	const golden = PNG.sync.read( readFileSync( goldenPath ) );
	if ( golden.width !== actual.width || golden.height !== actual.height ) {

		return { differing: total, total, fraction: 1, updated: false,
			problem: `size ${actual.width}x${actual.height} differs from the golden ${golden.width}x${golden.height}` };

	}

	const diff = new PNG( { width: actual.width, height: actual.height } );
	let differing = 0;
	for ( let i = 0; i < actual.data.length; i += 4 ) {

		const d = Math.max(
			Math.abs( actual.data[ i ] - golden.data[ i ] ),
			Math.abs( actual.data[ i + 1 ] - golden.data[ i + 1 ] ),
			Math.abs( actual.data[ i + 2 ] - golden.data[ i + 2 ] ),
		);
		const bad = d > threshold;
		if ( bad ) differing ++;
		diff.data[ i ] = bad ? 255 : golden.data[ i ] >> 2;
		diff.data[ i + 1 ] = bad ? 0 : golden.data[ i + 1 ] >> 2;
		diff.data[ i + 2 ] = bad ? 0 : golden.data[ i + 2 ] >> 2;
		diff.data[ i + 3 ] = 255;

	}

	if ( differing > 0 ) {

		mkdirSync( outputDir, { recursive: true } );
		writeFileSync( join( outputDir, `${name}-actual.png` ), png );
		writeFileSync( join( outputDir, `${name}-diff.png` ), PNG.sync.write( diff ) );

	}

	return { differing, total, fraction: differing / total, updated: false };

}
