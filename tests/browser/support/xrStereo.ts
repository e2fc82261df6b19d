// The CPU side of the stereo reflection tests: mirror a point across a plane, project it with an
// eye's camera into canvas pixels, and find where a colour shows up in an eye's half of the canvas.
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { decodeDataUrl } from './golden.js';
import { watchPage, type PageProblems } from './page.js';

export interface EyeCamera {
	/** Column-major 4×4, as three's Matrix4.toArray(). */
	projection: number[];
	/** World → eye. */
	view: number[];
	/** x, y (from the bottom), width, height in canvas pixels. */
	viewport: number[];
}

export type Vec3 = [ number, number, number ];

export const CANVAS = { width: 512, height: 256 };

/** p − 2 (n·p + d) n for the plane (nx, ny, nz, d). */
export function mirrorAcross( p: readonly number[], plane: readonly number[] ): Vec3 {

	const s = 2 * ( plane[ 0 ] * p[ 0 ] + plane[ 1 ] * p[ 1 ] + plane[ 2 ] * p[ 2 ] + plane[ 3 ] );
	return [ p[ 0 ] - s * plane[ 0 ], p[ 1 ] - s * plane[ 1 ], p[ 2 ] - s * plane[ 2 ] ];

}

function transform( m: readonly number[], v: readonly number[] ): number[] {

	return [ 0, 1, 2, 3 ].map( ( r ) => m[ r ] * v[ 0 ] + m[ 4 + r ] * v[ 1 ] + m[ 8 + r ] * v[ 2 ] + m[ 12 + r ] * v[ 3 ] );

}

/** Canvas pixel (x from the left, y from the top, pixel centres at .5) where the eye sees world point p. */
export function projectToCanvas( p: readonly number[], eye: EyeCamera, canvasHeight = CANVAS.height ): { x: number; y: number } {

	const clip = transform( eye.projection, transform( eye.view, [ p[ 0 ], p[ 1 ], p[ 2 ], 1 ] ) );
	const ndcX = clip[ 0 ] / clip[ 3 ], ndcY = clip[ 1 ] / clip[ 3 ];
	const [ vx, vy, vw, vh ] = eye.viewport;
	return { x: vx + ( ndcX + 1 ) / 2 * vw, y: canvasHeight - ( vy + ( ndcY + 1 ) / 2 * vh ) };

}

export function decodeCanvas( dataUrl: string ): PNG {

	return PNG.sync.read( decodeDataUrl( dataUrl ) );

}

export interface Blob { x: number; y: number; count: number }

/**
 * Centroid (pixel centres) of the pixels matching `match` inside columns [x0, x1) and rows
 * [y0, y1) of the image. count 0 when none match.
 */
export function centroid( png: PNG, region: { x0: number; x1: number; y0: number; y1: number },
	match: ( r: number, g: number, b: number ) => boolean ): Blob {

	let sx = 0, sy = 0, count = 0;
	const y0 = Math.max( 0, Math.floor( region.y0 ) ), y1 = Math.min( png.height, Math.ceil( region.y1 ) );
	const x0 = Math.max( 0, Math.floor( region.x0 ) ), x1 = Math.min( png.width, Math.ceil( region.x1 ) );
	for ( let y = y0; y < y1; y ++ ) for ( let x = x0; x < x1; x ++ ) {

		const i = ( y * png.width + x ) * 4;
		if ( match( png.data[ i ], png.data[ i + 1 ], png.data[ i + 2 ] ) ) {

			sx += x + 0.5;
			sy += y + 0.5;
			count ++;

		}

	}

	return count === 0 ? { x: NaN, y: NaN, count } : { x: sx / count, y: sy / count, count };

}

export const isRed = ( r: number, g: number, b: number ) => r > 140 && g < 70 && b < 70;

/** How far the red blob of one eye's whole image is from where the eye sees world point p: column and row, in pixels. */
export interface BlobMiss { dx: number; dy: number; count: number; expected: { x: number; y: number } }

export function redBlobMiss( png: PNG, p: readonly number[], eye: EyeCamera ): BlobMiss {

	const expected = projectToCanvas( p, eye, png.height );
	const blob = centroid( png, { x0: 0, x1: png.width, y0: 0, y1: png.height }, isRed );
	return { dx: Math.abs( blob.x - expected.x ), dy: Math.abs( blob.y - expected.y ), count: blob.count, expected };

}

export const isGreen = ( r: number, g: number, b: number ) => g > 140 && r < 90 && b < 90;

/** Opens the StereoReflector test page at the canvas size (iwer sizes the canvas to the window in XR). */
export async function openStereoPage( page: Page ): Promise<PageProblems> {

	await page.setViewportSize( CANVAS );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/xr-stereo.html' );
	await page.waitForFunction( () => window.__xrTestReady === true );
	return problems;

}
