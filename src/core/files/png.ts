import { LocalCubemapError } from '../errors.js';
/**
 * A PNG encoder for 8-bit RGBA pixels, exact: a canvas would premultiply the alpha and lose the
 * colour of every transparent texel (a probe's sky behind a window has coverage 0 but a colour
 * that reflections show). Deflate comes from the platform's CompressionStream (browsers, Node 18+).
 */

const SIGNATURE = [ 137, 80, 78, 71, 13, 10, 26, 10 ];

let crcTable: Uint32Array | null = null;

function crc32( bytes: Uint8Array, start: number, end: number ): number {

	const table = crcTable ??= Uint32Array.from( { length: 256 }, ( _, n ) => {

		let c = n;
		for ( let k = 0; k < 8; k ++ ) c = c & 1 ? 0xedb88320 ^ ( c >>> 1 ) : c >>> 1;
		return c >>> 0;

	} );
	let crc = 0xffffffff;
	for ( let i = start; i < end; i ++ ) crc = table[ ( crc ^ bytes[ i ] ) & 0xff ] ^ ( crc >>> 8 );
	return ( crc ^ 0xffffffff ) >>> 0;

}

function chunk( type: string, data: Uint8Array ): Uint8Array {

	const out = new Uint8Array( 12 + data.length );
	const view = new DataView( out.buffer );
	view.setUint32( 0, data.length );
	for ( let i = 0; i < 4; i ++ ) out[ 4 + i ] = type.charCodeAt( i );
	out.set( data, 8 );
	view.setUint32( 8 + data.length, crc32( out, 4, 8 + data.length ) );
	return out;

}

function paeth( a: number, b: number, c: number ): number {

	const p = a + b - c;
	const pa = Math.abs( p - a ), pb = Math.abs( p - b ), pc = Math.abs( p - c );
	return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;

}

/** Each row with the PNG filter (none, sub, up, average, paeth) of the smallest absolute sum: the usual heuristic. */
function filterRows( rgba: Uint8Array, width: number, height: number ): Uint8Array {

	const stride = width * 4;
	const out = new Uint8Array( ( stride + 1 ) * height );
	const candidate = new Uint8Array( stride );
	for ( let y = 0; y < height; y ++ ) {

		const row = y * stride;
		let best = - 1, bestSum = Infinity;
		for ( let filter = 0; filter < 5; filter ++ ) {

			let sum = 0;
			for ( let i = 0; i < stride; i ++ ) {

				const x = rgba[ row + i ];
				const a = i >= 4 ? rgba[ row + i - 4 ] : 0;
				const b = y > 0 ? rgba[ row - stride + i ] : 0;
				const c = i >= 4 && y > 0 ? rgba[ row - stride + i - 4 ] : 0;
				const predicted = filter === 0 ? 0 : filter === 1 ? a : filter === 2 ? b : filter === 3 ? ( a + b ) >> 1 : paeth( a, b, c );
				const value = ( x - predicted ) & 0xff;
				candidate[ i ] = value;
				sum += value < 128 ? value : 256 - value;

			}

			if ( sum < bestSum ) {

				bestSum = sum;
				best = filter;
				out[ y * ( stride + 1 ) ] = filter;
				out.set( candidate, y * ( stride + 1 ) + 1 );

			}

		}

		if ( best < 0 ) throw new LocalCubemapError( 'png', 'no filter chosen' );

	}

	return out;

}

async function deflate( data: Uint8Array ): Promise<Uint8Array> {

	// 'deflate' is the zlib format (RFC 1950) that PNG's IDAT holds.
	const stream = new Blob( [ data as BlobPart ] ).stream().pipeThrough( new CompressionStream( 'deflate' ) );
	return new Uint8Array( await new Response( stream ).arrayBuffer() );

}

/** Encodes width × height RGBA pixels (row 0 = the image's top row) as a PNG file. */
export async function encodePNG( rgba: Uint8Array, width: number, height: number ): Promise<Uint8Array> {

	if ( ! Number.isInteger( width ) || ! Number.isInteger( height ) || width < 1 || height < 1 ) {

		throw new LocalCubemapError( 'png', `width and height must be positive integers, got ${width} × ${height}` );

	}

	if ( rgba.length !== width * height * 4 ) {

		throw new LocalCubemapError( 'png', `expected ${width * height * 4} bytes for ${width} × ${height} RGBA, got ${rgba.length}` );

	}

	const header = new Uint8Array( 13 );
	const view = new DataView( header.buffer );
	view.setUint32( 0, width );
	view.setUint32( 4, height );
	header[ 8 ] = 8; // bits per channel
	header[ 9 ] = 6; // RGBA
	const parts = [
		Uint8Array.from( SIGNATURE ),
		chunk( 'IHDR', header ),
		chunk( 'IDAT', await deflate( filterRows( rgba, width, height ) ) ),
		chunk( 'IEND', new Uint8Array( 0 ) ),
	];
	const out = new Uint8Array( parts.reduce( ( n, p ) => n + p.length, 0 ) );
	let offset = 0;
	for ( const part of parts ) {

		out.set( part, offset );
		offset += part.length;

	}

	return out;

}
