import { describe, expect, it } from 'vitest';
import { Box3, DataUtils, Matrix4, Vector3 } from 'three';
import { PNG } from 'pngjs';
import { LocalCubemap, LocalCubemapGroup } from '../../src/index.js';
import { faceFileNames, probeJSON } from '../../src/core/files/probeFile.js';
import { parseGroupJSON, parseProbeJSON } from '../../src/core/files/probeParse.js';
import { measureRadiance, quantizeFaces, resolveToFilesOptions, toHalfFloats } from '../../src/webgl/probe/probeBake.js';
import { encodePNG } from '../../src/core/files/png.js';

const box = new Box3( new Vector3( - 2, 0, - 1 ), new Vector3( 2, 3, 1 ) );

describe( 'probe.toJSON() and group.toJSON()', () => {

	it( 'write every setting a load needs, and parse back to the same probe', () => {

		const probe = new LocalCubemap( {
			position: new Vector3( 3, 1, - 1 ), box, boxMatrix: new Matrix4().makeRotationY( 0.4 ).setPosition( 3, 0, - 1 ),
			influence: box.clone().expandByScalar( 0.5 ), blendDistance: 0.5, priority: 2, near: 0.1, far: 40, resolution: 32,
		} );
		probe.distanceRoughness = 0.75;
		const json = JSON.parse( JSON.stringify( probe ) ); // JSON.stringify calls toJSON()
		expect( json ).toMatchObject( {
			format: 'three-local-cubemap/probe', version: 1, position: [ 3, 1, - 1 ], box: { min: [ - 2, 0, - 1 ], max: [ 2, 3, 1 ] },
			influence: { min: [ - 2.5, - 0.5, - 1.5 ], max: [ 2.5, 3.5, 1.5 ] }, blendDistance: 0.5, priority: 2, near: 0.1, far: 40,
			resolution: 32, distanceRoughness: 0.75, faces: faceFileNames(), captured: null,
		} );
		const parsed = parseProbeJSON( 'test', json );
		expect( parsed.boxMatrix.equals( probe.boxMatrix ) ).toBe( true );
		expect( parsed.position.equals( probe.position ) ).toBe( true );
		expect( parsed.influence!.equals( probe.influence! ) ).toBe( true );
		expect( [ parsed.blendDistance, parsed.priority, parsed.near, parsed.far, parsed.resolution,
			parsed.distanceRoughness ] ).toEqual( [ 0.5, 2, 0.1, 40, 32, 0.75 ] );
		// A probe whose influence is its box writes null (and reads back as such).
		expect( new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box, resolution: 8 } ).toJSON().influence ).toBeNull();
		probe.dispose();

	} );

	it( 'a group writes its probes in group order, each with its own face names', () => {

		const a = new LocalCubemap( { position: new Vector3( - 1, 1, 0 ), box, priority: 1, resolution: 16 } );
		const b = new LocalCubemap( { position: new Vector3( 1, 1, 0 ), box, resolution: 16 } );
		const group = new LocalCubemapGroup( [ b, a ], { maxProbesPerMaterial: 3 } );
		const parsed = parseGroupJSON( 'test', JSON.parse( JSON.stringify( group ) ) );
		expect( parsed.maxProbesPerMaterial ).toBe( 3 );
		expect( parsed.probes.map( ( p ) => p.position.x ) ).toEqual( [ 1, - 1 ] );
		expect( parsed.probes[ 1 ].faces ).toEqual( faceFileNames( 'probe1-' ) );
		group.dispose();

	} );

	it( 'files of another version or encoding are refused by name', () => {

		const json = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box, resolution: 8 } ).toJSON();
		expect( () => parseProbeJSON( 'w', { ...json, radiance: { encoding: 'rgbe', max: 4, clipped: 0 } } ) ).toThrow( /radiance.encoding "rgbe" is not supported/ );
		expect( () => parseProbeJSON( 'w', { ...json, distanceRoughness: 2 } ) ).toThrow( /distanceRoughness must be from 0 to 1, got 2/ );
		expect( () => parseProbeJSON( 'w', { ...json, imageFormat: 'exr' } ) ).toThrow( /imageFormat "exr" is not supported \(this version reads "png".*and "ktx2"/ );

	} );

	it( 'a KTX2 entry names its cube and mip levels; the encoding must match the format', () => {

		const probe = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box, resolution: 8 } );
		const json = probeJSON( probe, 64, [ 'cube.ktx2' ], { imageFormat: 'ktx2', levels: 7, radiance: { encoding: 'rgba16f', max: 20, clipped: 0, above: 0.1 } } );
		expect( json ).toMatchObject( { imageFormat: 'ktx2', cube: 'cube.ktx2', levels: 7, resolution: 64 } );
		expect( json.faces ).toBeUndefined();
		const parsed = parseProbeJSON( 'w', json );
		expect( [ parsed.imageFormat, parsed.faces, parsed.levels ] ).toEqual( [ 'ktx2', [ 'cube.ktx2' ], 7 ] );
		// Files written before the formats (no imageFormat) are PNG.
		const png = parseProbeJSON( 'w', probe.toJSON() );
		expect( [ png.imageFormat, png.levels ] ).toEqual( [ 'png', 1 ] );
		expect( () => parseProbeJSON( 'w', { ...json, levels: 8 } ) ).toThrow( /levels must be an integer from 1 to 7 \(a 64² cube's mip chain\), got 8/ );
		expect( () => parseProbeJSON( 'w', { ...json, cube: undefined } ) ).toThrow( /imageFormat "ktx2" needs cube, the KTX2 file's URL/ );
		expect( () => parseProbeJSON( 'w', { ...json, radiance: { encoding: 'srgb8', max: 1, clipped: 0 } } ) ).toThrow( /radiance.encoding "srgb8" is not supported with imageFormat "ktx2" \(it stores "rgba16f"\)/ );
		probe.dispose();

	} );

} );

describe( 'baked faces', () => {

	it( 'PNG: exact bytes, the colour of transparent texels included (no premultiplying)', async () => {

		const width = 7, height = 5;
		const rgba = Uint8Array.from( { length: width * height * 4 }, ( _, i ) => ( i * 37 + ( i >> 3 ) * 11 ) & 0xff );
		for ( let i = 3; i < rgba.length; i += 16 ) rgba[ i ] = 0; // some texels fully transparent
		const png = PNG.sync.read( Buffer.from( await encodePNG( rgba, width, height ) ) );
		expect( [ png.width, png.height ] ).toEqual( [ width, height ] );
		expect( Array.from( png.data ) ).toEqual( Array.from( rgba ) );
		await expect( encodePNG( rgba, width, height + 1 ) ).rejects.toThrow( /expected 168 bytes for 7 × 6 RGBA, got 140/ );

	} );

	it( 'quantize: sRGB-encoded radiance, linear alpha, and the clipping above 1 measured', () => {

		const face = new Float32Array( [ 0, 0.5, 1, 0.25, 0.0031308, 2, 0.214, 1 ] );
		const { faces, radiance } = quantizeFaces( [ face ] );
		expect( Array.from( faces[ 0 ] ) ).toEqual( [ 0, 188, 255, 64, 10, 255, 127, 255 ] );
		expect( radiance ).toEqual( { encoding: 'srgb8', max: 2, clipped: 0.5, above: 0.5 } );
		// What 'auto' decides by: the largest channel, and the share of texels above 1 (+ half an 8-bit step).
		expect( measureRadiance( [ face, new Float32Array( [ 1.001, 0, 0, 1, 0.2, 0.2, 0.2, 0 ] ) ] ) ).toEqual( { max: 2, above: 0.25 } );

	} );

} );

describe( 'toFiles() options', () => {

	it( 'a string is the prefix; unknown keys and formats are refused by name', () => {

		expect( resolveToFilesOptions( 'W', 'probe0-' ) ).toEqual( { prefix: 'probe0-' } );
		expect( resolveToFilesOptions( 'W', { format: 'ktx2', zlib: false } ) ).toEqual( { format: 'ktx2', zlib: false } );
		expect( () => resolveToFilesOptions( 'W', { format: 'exr' as never } ) ).toThrow( /W: toFiles\(\): format must be 'auto', 'png' or 'ktx2', got the string 'exr'/ );
		expect( () => resolveToFilesOptions( 'W', { formats: 'png' } as never ) ).toThrow( /formats/ );
		expect( () => resolveToFilesOptions( 'W', { zlib: 1 as never } ) ).toThrow( /zlib must be a boolean/ );
		expect( () => resolveToFilesOptions( 'W', { mantissaBits: 11 } ) ).toThrow( /mantissaBits must be an integer from 1 to 10 \(a half float has 10\), got number 11/ );

	} );

	it( 'mantissaBits rounds the radiance to nearest, within 2^-(bits+1), never to infinity; the coverage stays exact', () => {

		const values = Float32Array.from( { length: 4000 }, ( _,
			i ) => ( i % 4 === 3 ? ( i % 13 ) / 13 : ( i * 0.731 % 97 ) * ( i % 2 ? 1 : - 0.5 ) ) );
		values[ 0 ] = 65504;
		values[ 3 ] = 0.3; // an alpha
		const exact = toHalfFloats( values );
		const rounded = toHalfFloats( values, 7 );
		let worst = 0;
		for ( let i = 0; i < values.length; i ++ ) {

			const a = DataUtils.fromHalfFloat( exact[ i ] ), b = DataUtils.fromHalfFloat( rounded[ i ] );
			if ( i % 4 === 3 ) expect( rounded[ i ] ).toBe( exact[ i ] );
			else if ( Math.abs( a ) > 1e-4 ) {

				worst = Math.max( worst, Math.abs( b - a ) / Math.abs( a ) );
				expect( rounded[ i ] & 0x7 ).toBe( 0 );

			}

		}

		expect( worst ).toBeLessThanOrEqual( 2 ** - 8 );
		expect( worst ).toBeGreaterThan( 2 ** - 11 ); // it does round
		expect( DataUtils.fromHalfFloat( rounded[ 0 ] ) ).toBe( 65280 ); // rounded down, not to Infinity
		expect( Array.from( toHalfFloats( values, 10 ) ) ).toEqual( Array.from( exact ) );

	} );

} );
