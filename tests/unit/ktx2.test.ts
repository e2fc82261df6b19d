// The KTX2 cube writer and reader (src/core/files/ktx2.ts), checked against an independent
// implementation: three's bundled ktx-parse reads what we write, and we read what it writes.
import { inflateSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { DataUtils } from 'three';
import * as ktxParse from 'three/examples/jsm/libs/ktx-parse.module.js';

const { read, write } = ktxParse;
import { decodeKTX2Cube, encodeKTX2Cube, VK_FORMAT_R16G16B16A16_SFLOAT, type KTX2CubeLevel } from '../../src/core/files/ktx2.js';

/** A cube of `levels` mip levels from size `size`, every texel a different half float (HDR values, specials). */
function cube( size: number, levels: number, seed = 1 ): KTX2CubeLevel[] {

	let state = seed;
	const random = () => ( state = ( state * 1103515245 + 12345 ) % 2147483648 ) / 2147483648;
	const specials = [ 0, - 0, 1, 65504, 6.1e-5, 5.96e-8, 1000, 20.5, 0.5 / 255 ];
	return Array.from( { length: levels }, ( _, level ) => {

		const s = Math.max( 1, size >> level );
		return {
			size: s,
			faces: Array.from( { length: 6 }, ( __, face ) => Uint16Array.from( { length: s * s * 4 }, ( ___, i ) => {

				const value = ( i + face ) % 7 === 0 ? specials[ ( i + level ) % specials.length ] : ( i % 4 === 3 ? random() : random() * 40 );
				return DataUtils.toHalfFloat( value );

			} ) ),
		};

	} );

}

const bytesOf = ( level: KTX2CubeLevel ) => {

	const out = new Uint8Array( level.faces.length * level.faces[ 0 ].byteLength );
	level.faces.forEach( ( face, f ) => out.set( new Uint8Array( face.buffer, face.byteOffset, face.byteLength ), f * face.byteLength ) );
	return out;

};

describe( 'KTX2 cube: RGBA16 SFLOAT, six faces, a mip chain', () => {

	for ( const zlib of [ false, true ] ) {

		it( `round-trips every half float bit for bit (${zlib ? 'zlib' : 'uncompressed'})`, async () => {

			const levels = cube( 16, 5 );
			const file = await encodeKTX2Cube( levels, { zlib } );
			const back = await decodeKTX2Cube( 'test', file );
			expect( back.size ).toBe( 16 );
			expect( back.supercompression ).toBe( zlib ? 3 : 0 );
			expect( back.levels.map( ( l ) => l.size ) ).toEqual( [ 16, 8, 4, 2, 1 ] );
			back.levels.forEach( ( level, i ) => level.faces.forEach( ( face, f ) => expect( Array.from( face ) )
				.toEqual( Array.from( levels[ i ].faces[ f ] ) ) ) );
			// Values above 1 stay (the reason for the format), as do the specials.
			const values = new Set( Array.from( back.levels[ 0 ].faces[ 0 ], ( h ) => DataUtils.fromHalfFloat( h ) ) );
			for ( const value of [ 65504, 1000, 20.5 ] ) expect( values.has( value ) ).toBe( true );
			expect( back.keyValue.KTXwriter ).toBe( 'three-local-cubemap' );

		} );

	}

	it( 'writes the header, index, data format descriptor and levels as ktx-parse reads them', async () => {

		const levels = cube( 8, 4 );
		for ( const zlib of [ false, true ] ) {

			const container = read( await encodeKTX2Cube( levels, { zlib } ) );
			expect( [ container.vkFormat, container.typeSize, container.pixelWidth, container.pixelHeight, container.pixelDepth,
				container.layerCount, container.faceCount, container.levels.length, container.supercompressionScheme ] )
				.toEqual( [ VK_FORMAT_R16G16B16A16_SFLOAT, 2, 8, 8, 0, 0, 6, 4, zlib ? 3 : 0 ] );
			const dfd = container.dataFormatDescriptor[ 0 ];
			// RGBSDA, BT.709, linear, straight alpha, one texel a block, 8 bytes a texel (0 once supercompressed).
			expect( [ dfd.colorModel, dfd.colorPrimaries, dfd.transferFunction, dfd.flags, dfd.versionNumber ] ).toEqual( [ 1, 1, 1, 0, 2 ] );
			expect( dfd.texelBlockDimension ).toEqual( [ 0, 0, 0, 0 ] );
			expect( dfd.bytesPlane[ 0 ] ).toBe( zlib ? 0 : 8 );
			expect( dfd.samples.map( ( s ) => [ s.bitOffset, s.bitLength, s.channelType ] ) )
				.toEqual( [[ 0, 15, 0xc0 ], [ 16, 15, 0xc1 ], [ 32, 15, 0xc2 ], [ 48, 15, 0xcf ]] );
			expect( container.keyValue.KTXwriter ).toBe( 'three-local-cubemap' );
			container.levels.forEach( ( level, i ) => {

				expect( level.uncompressedByteLength ).toBe( 6 * levels[ i ].size ** 2 * 8 );
				const data = zlib ? new Uint8Array( inflateSync( level.levelData ) ) : level.levelData;
				expect( Buffer.from( data ).equals( Buffer.from( bytesOf( levels[ i ] ) ) ) ).toBe( true );

			} );

		}

	} );

	it( 'reads a cube ktx-parse wrote', async () => {

		const levels = cube( 4, 3, 7 );
		// r187's ktx-parse makes a container with a function, r170's with a class.
		const container = ktxParse.createDefaultContainer?.() ?? new ktxParse.KTX2Container!();
		Object.assign( container, { vkFormat: VK_FORMAT_R16G16B16A16_SFLOAT, typeSize: 2, pixelWidth: 4, pixelHeight: 4, faceCount: 6,
			levelCount: 3 } );
		container.levels = levels.map( ( level ) => ( { levelData: bytesOf( level ), uncompressedByteLength: bytesOf( level ).length } ) );
		const back = await decodeKTX2Cube( 'test', write( container ) );
		back.levels.forEach( ( level, i ) => level.faces.forEach( ( face, f ) => expect( Array.from( face ) )
			.toEqual( Array.from( levels[ i ].faces[ f ] ) ) ) );

	} );

	it( 'refuses other files by name', async () => {

		const good = await encodeKTX2Cube( cube( 8, 4 ) );
		const patched = ( at: number, value: number ) => {

			const copy = good.slice();
			new DataView( copy.buffer ).setUint32( at, value, true );
			return copy;

		};

		const message = async ( data: Uint8Array ) => decodeKTX2Cube( 'W', data ).then( () => 'resolved', ( error: Error ) => error.message );
		expect( await message( new TextEncoder()
			.encode( '\x89PNG not a ktx2 file at all, but long enough to hold a header of eighty bytes ....' ) ) ).toMatch( /^three-local-cubemap: W: not a KTX2 file/ );
		expect( await message( patched( 12, 37 ) ) ).toMatch( /W: vkFormat is 37, expected 97 \(VK_FORMAT_R16G16B16A16_SFLOAT/ );
		expect( await message( patched( 36, 1 ) ) ).toMatch( /faceCount is 1, a cubemap has 6/ );
		expect( await message( patched( 24, 4 ) ) ).toMatch( /cube faces must be square, got 8 × 4/ );
		expect( await message( patched( 32, 2 ) ) ).toMatch( /a probe is one cube, not a 3D texture or an array \(pixelDepth 0, layerCount 2\)/ );
		expect( await message( patched( 40, 5 ) ) ).toMatch( /levelCount is 5; a 8² cube with its mip levels in the file has 1 to 4/ );
		expect( await message( patched( 44, 2 ) ) ).toMatch( /supercompressionScheme 2 is not read here/ );
		expect( await message( good.subarray( 0, good.length - 100 ) ) )
			.toMatch( /mip level 0 \(3072 bytes at \d+\) lies beyond the end of the file/ );
		expect( await message( patched( 80 + 16, 100 ) ) ).toMatch( /mip level 0 holds 100 bytes, six 8² RGBA16 faces are 3072/ );
		const zlib = await encodeKTX2Cube( cube( 8, 1 ), { zlib: true } );
		zlib[ zlib.length - 20 ] ^= 0xff;
		expect( await message( zlib ) ).toMatch( /mip level 0 (is not a valid zlib stream|inflates to)/ );
		// The writer checks its input too.
		await expect( encodeKTX2Cube( [ { size: 8, faces: cube( 8, 1 )[ 0 ].faces.slice( 0, 5 ) } ] ) )
			.rejects.toThrow( /mip level 0 has 5 faces, a cube has 6/ );
		await expect( encodeKTX2Cube( [ cube( 8, 1 )[ 0 ], cube( 8, 1 )[ 0 ] ] ) ).rejects.toThrow( /mip level 1 is 8², expected 4²/ );

	} );

} );
