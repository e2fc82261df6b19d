// Picture statistics of a rendered frame: does it have detail and contrast, and is little of it
// clipped to white? Not a golden comparison: a floor a dull or washed-out image falls under.
import { PNG } from 'pngjs';

export interface ImageStats {
	width: number;
	height: number;
	/** Mean over the pixels of |∂L/∂x| + |∂L/∂y| (forward differences), L = Rec. 709 luma of the 8-bit values, 0–255. */
	meanGradient: number;
	/** Share of pixels whose three channels are all ≥ 245: clipped to white (the measure issue 13 quoted). */
	clippedWhite: number;
	/** Standard deviation of L over the pixels, 0–255. */
	lumaStd: number;
	meanLuma: number;
}

export interface Region {
	x: number;
	y: number;
	width: number;
	height: number;
}

/** Luma of every pixel of a region of a decoded PNG. */
function lumaOf( png: PNG, region: Region ): Float32Array {

	const luma = new Float32Array( region.width * region.height );
	for ( let y = 0; y < region.height; y ++ ) for ( let x = 0; x < region.width; x ++ ) {

		const i = ( ( region.y + y ) * png.width + region.x + x ) * 4;
		luma[ y * region.width + x ] = 0.2126 * png.data[ i ] + 0.7152 * png.data[ i + 1 ] + 0.0722 * png.data[ i + 2 ];

	}

	return luma;

}

export function imageStats( png: PNG, region: Region = { x: 0, y: 0, width: png.width, height: png.height } ): ImageStats {

	const { width, height } = region;
	const luma = lumaOf( png, region );
	let gradient = 0, clipped = 0, sum = 0, sumSquares = 0;
	for ( let y = 0; y < height; y ++ ) for ( let x = 0; x < width; x ++ ) {

		const l = luma[ y * width + x ];
		sum += l;
		sumSquares += l * l;
		if ( x + 1 < width ) gradient += Math.abs( luma[ y * width + x + 1 ] - l );
		if ( y + 1 < height ) gradient += Math.abs( luma[ ( y + 1 ) * width + x ] - l );
		const i = ( ( region.y + y ) * png.width + region.x + x ) * 4;
		if ( png.data[ i ] >= 245 && png.data[ i + 1 ] >= 245 && png.data[ i + 2 ] >= 245 ) clipped ++;

	}

	const n = width * height;
	const mean = sum / n;
	return {
		width, height,
		meanGradient: gradient / n,
		clippedWhite: clipped / n,
		lumaStd: Math.sqrt( Math.max( 0, sumSquares / n - mean * mean ) ),
		meanLuma: mean,
	};

}

/** The floors of issue 13: detail (gradient), contrast (std), little clipped white. */
export const PICTURE_FLOORS = { meanGradient: 5, clippedWhite: 0.01, lumaStd: 45 };

/** What fails the floors, in words; empty when the picture passes. */
export function pictureProblems( stats: ImageStats, floors = PICTURE_FLOORS ): string[] {

	const problems: string[] = [];
	if ( ! ( stats.meanGradient >= floors.meanGradient ) ) problems.push( `mean luminance gradient ${stats.meanGradient.toFixed( 2 )} < ` +
		`${floors.meanGradient}` );
	if ( ! ( stats.clippedWhite < floors.clippedWhite ) ) problems.push( `${( stats.clippedWhite * 100 ).toFixed( 2 )}% of pixels clipped ` +
		`to white (≥ ${floors.clippedWhite * 100}%)` );
	if ( ! ( stats.lumaStd >= floors.lumaStd ) ) problems.push( `luminance standard deviation ${stats.lumaStd.toFixed( 1 )} < ` +
		`${floors.lumaStd}` );
	return problems;

}

/**
 * A washed-out copy: box-blurred, its contrast cut to `keep` and lifted towards white by `lift`
 * (haze and over-exposure: the negative control the floors must reject).
 */
export function washOut( png: PNG, radius = 3, keep = 0.45, lift = 150 ): PNG {

	const out = new PNG( { width: png.width, height: png.height } );
	const { width, height } = png;
	for ( let y = 0; y < height; y ++ ) for ( let x = 0; x < width; x ++ ) {

		const sum = [ 0, 0, 0 ];
		let n = 0;
		for ( let dy = - radius; dy <= radius; dy ++ ) for ( let dx = - radius; dx <= radius; dx ++ ) {

			const sx = Math.min( width - 1, Math.max( 0, x + dx ) ), sy = Math.min( height - 1, Math.max( 0, y + dy ) );
			const i = ( sy * width + sx ) * 4;
			sum[ 0 ] += png.data[ i ];
			sum[ 1 ] += png.data[ i + 1 ];
			sum[ 2 ] += png.data[ i + 2 ];
			n ++;

		}

		const o = ( y * width + x ) * 4;
		for ( let c = 0; c < 3; c ++ ) out.data[ o + c ] = Math.min( 255, Math.round( ( sum[ c ] / n ) * keep + lift ) );
		out.data[ o + 3 ] = 255;

	}

	return out;

}
