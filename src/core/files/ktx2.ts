import {
	KHR_DF_CHANNEL_RGBSDA_ALPHA, KHR_DF_CHANNEL_RGBSDA_BLUE, KHR_DF_CHANNEL_RGBSDA_GREEN, KHR_DF_CHANNEL_RGBSDA_RED,
	KHR_DF_FLAG_ALPHA_STRAIGHT, KHR_DF_KHR_DESCRIPTORTYPE_BASICFORMAT, KHR_DF_MODEL_RGBSDA, KHR_DF_PRIMARIES_BT709,
	KHR_DF_SAMPLE_DATATYPE_FLOAT, KHR_DF_SAMPLE_DATATYPE_SIGNED, KHR_DF_TRANSFER_LINEAR, KHR_DF_VENDORID_KHRONOS, KHR_DF_VERSION,
	createDefaultContainer, read, write, type KTX2Container, type KTX2DataFormatDescriptorBasicFormat,
} from 'ktx-parse';
import { LocalCubemapError } from '../errors.js';
/**
 * A KTX2 writer and reader for the one kind of file a probe bake needs: an uncompressed cube of
 * VK_FORMAT_R16G16B16A16_SFLOAT texels (linear radiance, coverage in alpha), six faces, a mip chain,
 * optionally zlib-supercompressed (scheme 3, per level). ktx-parse (the KTX2 container library of
 * glTF-Transform and three's KTX2 tooling) lays out the container; this file gives it the texels,
 * the data format descriptor and the zlib streams, and checks every field of what it reads. Ours,
 * not three's KTX2Loader: that loader turns an uncompressed cube into a 2D DataTexture of its first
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
/** The bits of the float -1.0 and 1.0, read as int32 (a DFD float sample's bounds). */
const FLOAT_MINUS_ONE_BITS = 0xbf800000 | 0, FLOAT_ONE_BITS = 0x3f800000;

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
function dataFormatDescriptor( supercompressed: boolean ): KTX2DataFormatDescriptorBasicFormat {

	const channels = [ KHR_DF_CHANNEL_RGBSDA_RED, KHR_DF_CHANNEL_RGBSDA_GREEN, KHR_DF_CHANNEL_RGBSDA_BLUE, KHR_DF_CHANNEL_RGBSDA_ALPHA ];
	return {
		vendorId: KHR_DF_VENDORID_KHRONOS,
		descriptorType: KHR_DF_KHR_DESCRIPTORTYPE_BASICFORMAT,
		versionNumber: KHR_DF_VERSION,
		colorModel: KHR_DF_MODEL_RGBSDA,
		colorPrimaries: KHR_DF_PRIMARIES_BT709,
		transferFunction: KHR_DF_TRANSFER_LINEAR,
		flags: KHR_DF_FLAG_ALPHA_STRAIGHT,
		texelBlockDimension: [ 0, 0, 0, 0 ], // 1 × 1 × 1 × 1, stored minus one
		bytesPlane: [ supercompressed ? 0 : TEXEL_BYTES, 0, 0, 0, 0, 0, 0, 0 ], // 0 ("unsized") once supercompressed
		samples: channels.map( ( channel, s ) => ( {
			bitOffset: 16 * s,
			bitLength: 15, // minus one
			channelType: channel | KHR_DF_SAMPLE_DATATYPE_FLOAT | KHR_DF_SAMPLE_DATATYPE_SIGNED,
			samplePosition: [ 0, 0, 0, 0 ],
			// -1.0f and 1.0f: a float sample's bounds are float bits, which ktx-parse writes as int32.
			sampleLower: FLOAT_MINUS_ONE_BITS,
			sampleUpper: FLOAT_ONE_BITS,
		} ) ),
	};

}

async function pipe( data: Uint8Array, stream: CompressionStream | DecompressionStream ): Promise<Uint8Array> {

	return new Uint8Array( await new Response( new Blob( [ data as BlobPart ] ).stream().pipeThrough( stream ) ).arrayBuffer() );

}

/** The zlib stream (RFC 1950) KTX2's scheme 3 holds. */
const deflate = ( data: Uint8Array ) => pipe( data, new CompressionStream( 'deflate' ) );
const inflate = ( data: Uint8Array ) => pipe( data, new DecompressionStream( 'deflate' ) );

/** Checks a cube's levels (largest first, each six faces of size² RGBA half floats); the bytes of each level. */
function levelBytes( where: string, levels: readonly KTX2CubeLevel[] ): Uint8Array[] {

	if ( levels.length === 0 ) fail( where, 'a cube needs at least one mip level' );
	const size = levels[ 0 ].size;
	if ( ! Number.isInteger( size ) || size < 1 ) fail( where, `level 0 size must be a positive integer, got ${size}` );
	const fullChain = Math.floor( Math.log2( size ) ) + 1;
	if ( levels.length > fullChain ) fail( where, `${levels.length} mip levels is more than a ${size}² cube has (${fullChain})` );
	return levels.map( ( level, i ) => {

		const expected = Math.max( 1, size >> i ), values = expected * expected * 4;
		if ( level.size !== expected ) fail( where, `mip level ${i} is ${level.size}², expected ${expected}²` );
		if ( level.faces.length !== 6 ) fail( where, `mip level ${i} has ${level.faces.length} faces, a cube has 6` );
		const bytes = new Uint8Array( 6 * values * 2 );
		level.faces.forEach( ( face, f ) => {

			if ( face.length !== values ) fail( where, `mip level ${i} face ${f} has ${face.length} values, expected ${values}` );
			bytes.set( new Uint8Array( face.buffer, face.byteOffset, face.byteLength ), f * values * 2 );

		} );
		return bytes;

	} );

}

/** Writes a cube (levels largest first, each six faces of size² RGBA half floats) as a KTX2 file. */
export async function encodeKTX2Cube(
	levels: readonly KTX2CubeLevel[], options: { zlib?: boolean; keyValue?: Record<string, string> } = {},
): Promise<Uint8Array> {

	const raw = levelBytes( 'ktx2', levels );
	// Half floats are little-endian in the file; so are they in memory on every platform WebGL runs on.
	const zlib = options.zlib ?? false;
	const stored = zlib ? await Promise.all( raw.map( deflate ) ) : raw;
	const container = createDefaultContainer();
	Object.assign( container, {
		vkFormat: VK_FORMAT_R16G16B16A16_SFLOAT, typeSize: 2, pixelWidth: levels[ 0 ].size, pixelHeight: levels[ 0 ].size,
		faceCount: 6, levelCount: levels.length, supercompressionScheme: zlib ? KTX2_SUPERCOMPRESSION_ZLIB : KTX2_SUPERCOMPRESSION_NONE,
		levels: stored.map( ( data, i ) => ( { levelData: data, uncompressedByteLength: raw[ i ].length } ) ),
		dataFormatDescriptor: [ dataFormatDescriptor( zlib ) ],
		keyValue: { KTXwriter: 'three-local-cubemap', ...options.keyValue },
	} );
	return write( container, { keepWriter: true } );

}

/**
 * Checks the header's fields before ktx-parse reads the file: its read() trusts them (a levelCount
 * past the index reads the descriptor as levels), so a wrong one must fail here, by name.
 */
function checkHeader( where: string, data: Uint8Array ): void {

	if ( data.length < HEADER_BYTES || IDENTIFIER.some( ( byte, i ) => data[ i ] !== byte ) ) fail( where, 'not a KTX2 file (no «KTX 20» identifier)' );
	const view = new DataView( data.buffer, data.byteOffset, data.byteLength );
	const [ vkFormat, typeSize, width, height, depth, layers, faceCount, levelCount, supercompression ] = Array.from(
		{ length: 9 }, ( _, i ) => view.getUint32( 12 + 4 * i, true ),
	);
	if ( vkFormat !== VK_FORMAT_R16G16B16A16_SFLOAT ) {

		fail( where, `vkFormat is ${vkFormat}, expected ${VK_FORMAT_R16G16B16A16_SFLOAT} (VK_FORMAT_R16G16B16A16_SFLOAT: linear RGBA half floats)` );

	}

	if ( typeSize !== 2 ) fail( where, `typeSize is ${typeSize}, RGBA16 SFLOAT has 2` );
	if ( faceCount !== 6 ) fail( where, `faceCount is ${faceCount}, a cubemap has 6` );
	if ( depth !== 0 || layers !== 0 ) fail( where, `a probe is one cube, not a 3D texture or an array (pixelDepth ${depth}, layerCount ${layers})` );
	if ( width !== height || width < 1 ) fail( where, `cube faces must be square, got ${width} × ${height}` );
	const fullChain = Math.floor( Math.log2( width ) ) + 1;
	if ( levelCount < 1 || levelCount > fullChain ) fail( where, `levelCount is ${levelCount}; a ${width}² cube with its mip levels in the file has 1 to ${fullChain}` );
	if ( supercompression !== KTX2_SUPERCOMPRESSION_NONE && supercompression !== KTX2_SUPERCOMPRESSION_ZLIB ) {

		fail( where, `supercompressionScheme ${supercompression} is not read here (0 none or 3 zlib)` );

	}

	if ( HEADER_BYTES + LEVEL_ENTRY_BYTES * levelCount > data.length ) fail( where, 'the file ends inside its level index' );

}

/** The container ktx-parse reads from a file whose header passed checkHeader(). */
function readCubeContainer( where: string, data: Uint8Array ): KTX2Container {

	checkHeader( where, data );
	try {

		return read( data );

	} catch ( error ) {

		fail( where, `not a KTX2 file, or one cut short (${( error as Error ).message})` );

	}

}

/**
 * Reads a KTX2 cube of RGBA16 SFLOAT texels (uncompressed or zlib), every field checked: anything
 * else (another vkFormat, a 2D texture, an array, a supercompression it does not read, a level
 * out of the file) is an Error that names the problem, prefixed with `where`.
 */
export async function decodeKTX2Cube( where: string, data: Uint8Array ): Promise<KTX2Cube> {

	const container = readCubeContainer( where, data );
	const width = container.pixelWidth, zlib = container.supercompressionScheme === KTX2_SUPERCOMPRESSION_ZLIB;
	const levels: KTX2CubeLevel[] = [];
	for ( let i = 0; i < container.levelCount; i ++ ) {

		const { levelData, uncompressedByteLength: uncompressed } = container.levels[ i ];
		const size = Math.max( 1, width >> i );
		const expected = 6 * size * size * TEXEL_BYTES;
		// ktx-parse's level is a view of the file's buffer, which may go on past the file itself.
		const offset = levelData.byteOffset - data.byteOffset, length = levelData.byteLength;
		if ( offset + length > data.length ) fail( where, `mip level ${i} (${length} bytes at ${offset}) lies beyond the end of the file (${data.length} bytes)` );
		if ( uncompressed !== expected ) fail( where, `mip level ${i} holds ${uncompressed} bytes, six ${size}² RGBA16 faces are ${expected}` );
		let bytes: Uint8Array = levelData;
		if ( zlib ) {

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
	const decoder = new TextDecoder();
	for ( const [ key, value ] of Object.entries( container.keyValue ) ) {

		keyValue[ key ] = typeof value === 'string' ? value : decoder.decode( value ).replace( /\0$/, '' );

	}

	return { size: width, levels, supercompression: container.supercompressionScheme, keyValue };

}
