import { LocalCubemapError } from '../errors.js';
/**
 * A KTX2 writer and reader for the one kind of file a probe bake needs: an uncompressed cube of
 * VK_FORMAT_R16G16B16A16_SFLOAT texels (linear radiance, coverage in alpha), six faces, a mip chain,
 * optionally zlib-supercompressed (scheme 3, per level). Written after the Khronos KTX 2.0
 * specification; the unit tests check both directions against three's ktx-parse. Ours, not
 * three's KTX2Loader: that loader turns an uncompressed cube into a 2D DataTexture of its first
 * face (r170 and r187), and it reads no zlib.
 */

/** VK_FORMAT_R16G16B16A16_SFLOAT. */
export const VK_FORMAT_R16G16B16A16_SFLOAT = 97;
export const KTX2_SUPERCOMPRESSION_NONE = 0;
export const KTX2_SUPERCOMPRESSION_ZLIB = 3;

const IDENTIFIER = [ 0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a ];
const TEXEL_BYTES = 8;
const HEADER_BYTES = 80; // identifier 12 + header 36 + index 32
const LEVEL_ENTRY_BYTES = 24;

/** One mip level: the six faces' texels (+x, -x, +y, -y, +z, -z; row 0 first; RGBA half floats). */
export interface KTX2CubeLevel {
	size: number;
	faces: Uint16Array[];
}

export interface KTX2Cube {
	/** Face size of level 0. */
	size: number;
	/** Level 0 first. */
	levels: KTX2CubeLevel[];
	supercompression: number;
	/** The file's key/value data (KTXwriter and the like). */
	keyValue: Record<string, string>;
}

function fail( where: string, message: string ): never {

	throw new LocalCubemapError( where, message );

}

/** The data format descriptor of RGBA16 SFLOAT: one basic block, RGBSDA, BT.709 primaries, linear. */
function dataFormatDescriptor( supercompressed: boolean ): Uint8Array {

	const samples = 4, blockSize = 24 + 16 * samples;
	const out = new Uint8Array( 4 + blockSize );
	const view = new DataView( out.buffer );
	view.setUint32( 0, out.length, true ); // dfdTotalSize
	view.setUint32( 4, 0, true ); // vendorId 0 (Khronos), descriptorType 0 (basic)
	view.setUint16( 8, 2, true ); // versionNumber (KDF 1.3)
	view.setUint16( 10, blockSize, true );
	out[ 12 ] = 1; // colorModel KHR_DF_MODEL_RGBSDA
	out[ 13 ] = 1; // colorPrimaries KHR_DF_PRIMARIES_BT709
	out[ 14 ] = 1; // transferFunction KHR_DF_TRANSFER_LINEAR
	out[ 15 ] = 0; // flags: straight alpha
	// texelBlockDimension 0..3: 1 × 1 × 1 × 1 (stored minus one) = zeros.
	out[ 20 ] = supercompressed ? 0 : TEXEL_BYTES; // bytesPlane0: 0 ("unsized") once supercompressed
	const channels = [ 0, 1, 2, 15 ]; // R, G, B, A
	for ( let s = 0; s < samples; s ++ ) {

		const at = 28 + 16 * s;
		view.setUint16( at, 16 * s, true ); // bitOffset
		out[ at + 2 ] = 15; // bitLength - 1
		out[ at + 3 ] = channels[ s ] | 0x80 | 0x40; // channel | KHR_DF_SAMPLE_DATATYPE_FLOAT | SIGNED
		// samplePosition 0..3: zeros
		view.setUint32( at + 8, 0xbf800000, true ); // sampleLower: -1.0f
		view.setUint32( at + 12, 0x3f800000, true ); // sampleUpper: 1.0f

	}

	return out;

}

function keyValueData( entries: Record<string, string> ): Uint8Array {

	const encoder = new TextEncoder();
	const parts: Uint8Array[] = [];
	for ( const key of Object.keys( entries ).sort() ) {

		const k = encoder.encode( key ), v = encoder.encode( entries[ key ] );
		const length = k.length + 1 + v.length + 1; // key NUL value NUL
		const entry = new Uint8Array( 4 + length + ( ( 4 - ( length % 4 ) ) % 4 ) );
		new DataView( entry.buffer ).setUint32( 0, length, true );
		entry.set( k, 4 );
		entry.set( v, 4 + k.length + 1 );
		parts.push( entry );

	}

	return concat( parts );

}

function concat( parts: readonly Uint8Array[] ): Uint8Array {

	const out = new Uint8Array( parts.reduce( ( n, p ) => n + p.length, 0 ) );
	let offset = 0;
	for ( const part of parts ) {

		out.set( part, offset );
		offset += part.length;

	}

	return out;

}

async function pipe( data: Uint8Array, stream: CompressionStream | DecompressionStream ): Promise<Uint8Array> {

	return new Uint8Array( await new Response( new Blob( [ data as BlobPart ] ).stream().pipeThrough( stream ) ).arrayBuffer() );

}

/** The zlib stream (RFC 1950) KTX2's scheme 3 holds. */
const deflate = ( data: Uint8Array ) => pipe( data, new CompressionStream( 'deflate' ) );
const inflate = ( data: Uint8Array ) => pipe( data, new DecompressionStream( 'deflate' ) );

const align = ( n: number, to: number ) => Math.ceil( n / to ) * to;

/** Writes a cube (levels largest first, each six faces of size² RGBA half floats) as a KTX2 file. */
export async function encodeKTX2Cube( levels: readonly KTX2CubeLevel[],
	options: { zlib?: boolean; keyValue?: Record<string, string> } = {} ): Promise<Uint8Array> {

	const where = 'ktx2';
	if ( levels.length === 0 ) fail( where, 'a cube needs at least one mip level' );
	const size = levels[ 0 ].size;
	if ( ! Number.isInteger( size ) || size < 1 ) fail( where, `level 0 size must be a positive integer, got ${size}` );
	if ( levels.length > Math.floor( Math.log2( size ) ) + 1 ) fail( where,
		`${levels.length} mip levels is more than a ${size}² cube has (${Math.floor( Math.log2( size ) ) + 1})` );
	const raw = levels.map( ( level, i ) => {

		const expected = Math.max( 1, size >> i );
		if ( level.size !== expected ) fail( where, `mip level ${i} is ${level.size}², expected ${expected}²` );
		if ( level.faces.length !== 6 ) fail( where, `mip level ${i} has ${level.faces.length} faces, a cube has 6` );
		const bytes = new Uint8Array( 6 * expected * expected * TEXEL_BYTES );
		level.faces.forEach( ( face, f ) => {

			if ( face.length !== expected * expected * 4 ) fail( where,
				`mip level ${i} face ${f} has ${face.length} values, expected ${expected * expected * 4}` );
			bytes.set( new Uint8Array( face.buffer, face.byteOffset, face.byteLength ), f * expected * expected * TEXEL_BYTES );

		} );
		return bytes;

	} );

	// Half floats are little-endian in the file; so are they in memory on every platform WebGL runs on.
	const zlib = options.zlib ?? false;
	const stored = zlib ? await Promise.all( raw.map( deflate ) ) : raw;
	const dfd = dataFormatDescriptor( zlib );
	const kvd = keyValueData( { KTXwriter: 'three-local-cubemap', ...options.keyValue } );
	const dfdOffset = HEADER_BYTES + LEVEL_ENTRY_BYTES * levels.length;
	const kvdOffset = dfdOffset + dfd.length;
	// Level data: smallest level first in the file, each aligned to the texel size (uncompressed) or not at all.
	const alignment = zlib ? 1 : TEXEL_BYTES;
	let offset = align( kvdOffset + kvd.length, alignment );
	const offsets: number[] = new Array( levels.length );
	for ( let i = levels.length - 1; i >= 0; i -- ) {

		offset = align( offset, alignment );
		offsets[ i ] = offset;
		offset += stored[ i ].length;

	}

	const out = new Uint8Array( offset );
	const view = new DataView( out.buffer );
	out.set( IDENTIFIER, 0 );
	const header = [ VK_FORMAT_R16G16B16A16_SFLOAT, 2, size, size, 0, 0, 6, levels.length,
		zlib ? KTX2_SUPERCOMPRESSION_ZLIB : KTX2_SUPERCOMPRESSION_NONE ];
	header.forEach( ( value, i ) => view.setUint32( 12 + 4 * i, value, true ) );
	view.setUint32( 48, dfdOffset, true );
	view.setUint32( 52, dfd.length, true );
	view.setUint32( 56, kvd.length ? kvdOffset : 0, true );
	view.setUint32( 60, kvd.length, true );
	view.setBigUint64( 64, 0n, true ); // no supercompression global data
	view.setBigUint64( 72, 0n, true );
	for ( let i = 0; i < levels.length; i ++ ) {

		const at = HEADER_BYTES + LEVEL_ENTRY_BYTES * i;
		view.setBigUint64( at, BigInt( offsets[ i ] ), true );
		view.setBigUint64( at + 8, BigInt( stored[ i ].length ), true );
		view.setBigUint64( at + 16, BigInt( raw[ i ].length ), true );
		out.set( stored[ i ], offsets[ i ] );

	}

	out.set( dfd, dfdOffset );
	out.set( kvd, kvdOffset );
	return out;

}

/**
 * Reads a KTX2 cube of RGBA16 SFLOAT texels (uncompressed or zlib), every field checked: anything
 * else (another vkFormat, a 2D texture, an array, a supercompression it does not read, a level
 * out of the file) is an Error that names the problem, prefixed with `where`.
 */
export async function decodeKTX2Cube( where: string, data: Uint8Array ): Promise<KTX2Cube> {

	if ( data.length < HEADER_BYTES || IDENTIFIER.some( ( byte, i ) => data[ i ] !== byte ) ) fail( where,
		'not a KTX2 file (no «KTX 20» identifier)' );
	const view = new DataView( data.buffer, data.byteOffset, data.byteLength );
	const u32 = ( at: number ) => view.getUint32( at, true );
	const u64 = ( at: number ) => Number( view.getBigUint64( at, true ) );
	const [ vkFormat, typeSize, width, height, depth, layers, faceCount, levelCount, supercompression ] = Array.from( { length: 9 },
		( _, i ) => u32( 12 + 4 * i ) );
	if ( vkFormat !== VK_FORMAT_R16G16B16A16_SFLOAT ) fail( where,
		`vkFormat is ${vkFormat}, expected ${VK_FORMAT_R16G16B16A16_SFLOAT} (VK_FORMAT_R16G16B16A16_SFLOAT: linear RGBA half floats)` );
	if ( typeSize !== 2 ) fail( where, `typeSize is ${typeSize}, RGBA16 SFLOAT has 2` );
	if ( faceCount !== 6 ) fail( where, `faceCount is ${faceCount}, a cubemap has 6` );
	if ( depth !== 0 || layers !== 0 ) fail( where,
		`a probe is one cube, not a 3D texture or an array (pixelDepth ${depth}, layerCount ${layers})` );
	if ( width !== height || width < 1 ) fail( where, `cube faces must be square, got ${width} × ${height}` );
	const fullChain = Math.floor( Math.log2( width ) ) + 1;
	if ( levelCount < 1 || levelCount > fullChain ) fail( where,
		`levelCount is ${levelCount}; a ${width}² cube with its mip levels in the file has 1 to ${fullChain}` );
	if ( supercompression !== KTX2_SUPERCOMPRESSION_NONE && supercompression !== KTX2_SUPERCOMPRESSION_ZLIB ) {

		fail( where, `supercompressionScheme ${supercompression} is not read here (0 none or 3 zlib)` );

	}

	if ( HEADER_BYTES + LEVEL_ENTRY_BYTES * levelCount > data.length ) fail( where, 'the file ends inside its level index' );
	const levels: KTX2CubeLevel[] = [];
	for ( let i = 0; i < levelCount; i ++ ) {

		const at = HEADER_BYTES + LEVEL_ENTRY_BYTES * i;
		const offset = u64( at ), length = u64( at + 8 ), uncompressed = u64( at + 16 );
		const size = Math.max( 1, width >> i );
		const expected = 6 * size * size * TEXEL_BYTES;
		if ( offset + length > data.length ) fail( where,
			`mip level ${i} (${length} bytes at ${offset}) lies beyond the end of the file (${data.length} bytes)` );
		if ( uncompressed !== expected ) fail( where, `mip level ${i} holds ${uncompressed} bytes, six ${size}² RGBA16 faces are ${expected}` );
		let bytes = data.subarray( offset, offset + length );
		if ( supercompression === KTX2_SUPERCOMPRESSION_ZLIB ) {

			try {

				bytes = await inflate( bytes );

			} catch ( error ) {

				fail( where, `mip level ${i} is not a valid zlib stream (${( error as Error ).message})` );

			}

		}

		if ( bytes.length !== expected ) fail( where, `mip level ${i} inflates to ${bytes.length} bytes, expected ${expected}` );
		// A copy: aligned for Uint16Array, and not a view that keeps the whole file alive.
		const texels = new Uint16Array( expected / 2 );
		new Uint8Array( texels.buffer ).set( bytes );
		const faceLength = size * size * 4;
		levels.push( { size, faces: Array.from( { length: 6 }, ( _, f ) => texels.subarray( f * faceLength, ( f + 1 ) * faceLength ) ) } );

	}

	const keyValue: Record<string, string> = {};
	const kvdOffset = u32( 56 ), kvdLength = u32( 60 );
	const decoder = new TextDecoder();
	for ( let at = kvdOffset; kvdLength > 0 && at + 4 <= kvdOffset + kvdLength && at + 4 <= data.length; ) {

		const length = u32( at );
		const entry = data.subarray( at + 4, Math.min( data.length, at + 4 + length ) );
		const nul = entry.indexOf( 0 );
		if ( nul > 0 ) keyValue[ decoder.decode( entry.subarray( 0, nul ) ) ] = decoder.decode( entry.subarray( nul + 1 ) ).replace( /\0$/, '' );
		at += 4 + align( length, 4 );

	}

	return { size: width, levels, supercompression, keyValue };

}
