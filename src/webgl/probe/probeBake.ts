import { DataUtils, FloatType, HalfFloatType, UnsignedByteType, type WebGLCubeRenderTarget, type WebGLRenderer } from 'three';
import { renderTargetToImageFaces } from '../../core/files/cubeFaces.js';
import { bakedFileNames } from '../../core/files/probeFile.js';
import { maxMipLevel } from '../../core/utils/mipmaps.js';
import { assertKnownKeys, describeValue, fail } from '../../core/utils/validation.js';
import type { ToFilesOptions } from './LocalCubemap.js';

// The KTX2 and PNG writers are imported when a bake writes files (toFiles()), not with the module:
// an app that never bakes does not carry them.

/** One file of a bake: its name (relative to the probe or group file) and its bytes. */
export interface BakedFile {
	name: string;
	data: Blob;
}

/**
 * How a bake stores the cube: `png`, six 8-bit sRGB faces (radiance clipped to 0..1, coverage in
 * alpha; small); `ktx2`, one KTX2 file of linear half floats with the mip chain (radiance as
 * captured); `auto` (default), KTX2 when any texel's radiance is above 1 (what PNG would clip),
 * else PNG.
 */
export type BakeFormat = 'auto' | 'png' | 'ktx2';
const BAKE_FORMATS: readonly BakeFormat[] = [ 'auto', 'png', 'ktx2' ];

/** toFiles()' options checked (a string is the prefix). */
export function resolveToFilesOptions( where: string, options: ToFilesOptions | string ): ToFilesOptions {

	const resolved = typeof options === 'string' ? { prefix: options } : options;
	if ( ! resolved || typeof resolved !== 'object' ) fail( where, `toFiles() options must be an object { prefix, format, zlib, mantissaBits }, got ${describeValue( options )}` );
	assertKnownKeys( where, 'toFiles() options', resolved, [ 'prefix', 'format', 'zlib', 'mantissaBits' ] );
	if ( resolved.prefix !== undefined && typeof resolved.prefix !== 'string' ) fail( where, `toFiles(): prefix must be a string, got ${describeValue( resolved.prefix )}` );
	if ( resolved.format !== undefined && ! BAKE_FORMATS.includes( resolved.format ) ) fail( where, `toFiles(): format must be 'auto', 'png' or 'ktx2', got ${describeValue( resolved.format )}` );
	if ( resolved.zlib !== undefined && typeof resolved.zlib !== 'boolean' ) fail( where, `toFiles(): zlib must be a boolean, got ${describeValue( resolved.zlib )}` );
	const bits = resolved.mantissaBits;
	if ( bits !== undefined && ! ( Number.isInteger( bits ) && bits >= 1 && bits <= 10 ) ) fail( where, `toFiles(): mantissaBits must be an integer from 1 to 10 (a half float has 10), got ${describeValue( bits )}` );
	return resolved;

}

/** What the bake learnt of the radiance it wrote. */
export interface BakedRadiance {
	/** srgb8: 8-bit sRGB PNG faces; rgba16f: linear half floats (KTX2). */
	encoding: 'srgb8' | 'rgba16f';
	/** The largest linear radiance of any channel captured. */
	max: number;
	/** The fraction of texels the file clipped at 1 (a channel above 1 in PNG faces; 0 in KTX2). */
	clipped: number;
	/** The fraction of texels with a channel above 1 in the capture. */
	above?: number;
	/** KTX2 written with fewer mantissa bits of radiance than a half float's 10 (toFiles' mantissaBits). */
	mantissaBits?: number;
}

/** A channel above this is clipped by 8-bit faces (half a step above 1). */
const CLIP = 1 + 0.5 / 255;

/** The largest radiance of six faces of linear RGBA and the fraction of texels with a channel above 1. */
export function measureRadiance( faces: readonly Float32Array[] ): { max: number; above: number } {

	let max = 0, above = 0, texels = 0;
	for ( const face of faces ) for ( let i = 0; i < face.length; i += 4 ) {

		const m = Math.max( face[ i ], face[ i + 1 ], face[ i + 2 ] );
		if ( m > max ) max = m;
		if ( m > CLIP ) above ++;
		texels ++;

	}

	return { max, above: texels ? above / texels : 0 };

}

/**
 * The captured cube as stored, face by face (+x … -z, row 0 first), linear RGBA floats
 * (alpha = coverage). Reads a float cube as FLOAT (what WebGL2 guarantees for float colour
 * buffers), an 8-bit one as UNSIGNED_BYTE.
 */
export function readCubeFaces( renderer: WebGLRenderer, target: WebGLCubeRenderTarget, level = 0 ): Float32Array[] {

	const gl = renderer.getContext() as WebGL2RenderingContext;
	const size = Math.max( 1, target.width >> level );
	const type = target.texture.type;
	const float = type === HalfFloatType || type === FloatType;
	if ( ! float && type !== UnsignedByteType ) fail( 'LocalCubemap',
		`toFiles(): cannot read a cube of texel type ${type}; capture with HalfFloatType, FloatType or UnsignedByteType` );
	const previous = renderer.getRenderTarget();
	const previousFace = renderer.getActiveCubeFace();
	const previousLevel = renderer.getActiveMipmapLevel();
	const faces: Float32Array[] = [];
	try {

		for ( let face = 0; face < 6; face ++ ) {

			renderer.setRenderTarget( target, face, level );
			const out = new Float32Array( size * size * 4 );
			if ( float ) {

				gl.readPixels( 0, 0, size, size, gl.RGBA, gl.FLOAT, out );

			} else {

				const bytes = new Uint8Array( size * size * 4 );
				gl.readPixels( 0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, bytes );
				for ( let i = 0; i < bytes.length; i ++ ) out[ i ] = bytes[ i ] / 255;

			}

			faces.push( out );

		}

	} finally {

		renderer.setRenderTarget( previous, previousFace, previousLevel );

	}

	return faces;

}

function linearToSRGB( c: number ): number {

	return c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow( c, 1 / 2.4 ) - 0.055;

}

/** Linear RGBA floats → 8-bit: sRGB-encoded radiance (clamped to 0..1), linear alpha. */
export function quantizeFaces( faces: readonly Float32Array[] ): { faces: Uint8Array[]; radiance: BakedRadiance } {

	let max = 0, clipped = 0, texels = 0;
	const out = faces.map( ( face ) => {

		const bytes = new Uint8Array( face.length );
		for ( let i = 0; i < face.length; i += 4 ) {

			let over = false;
			for ( let c = 0; c < 3; c ++ ) {

				const v = face[ i + c ];
				if ( v > max ) max = v;
				if ( v > CLIP ) over = true;
				bytes[ i + c ] = Math.round( linearToSRGB( Math.min( 1, Math.max( 0, v || 0 ) ) ) * 255 );

			}

			bytes[ i + 3 ] = Math.round( Math.min( 1, Math.max( 0, face[ i + 3 ] || 0 ) ) * 255 );
			if ( over ) clipped ++;
			texels ++;

		}

		return bytes;

	} );

	const fraction = texels ? clipped / texels : 0;
	return { faces: out, radiance: { encoding: 'srgb8', max, clipped: fraction, above: fraction } };

}

/** Six 8-bit faces (row 0 = the top row) as PNG files with the given names. */
export async function encodeFaces( faces: readonly Uint8Array[], size: number, names: readonly string[] ): Promise<BakedFile[]> {

	const { encodePNG } = await import( '../../core/files/png.js' );
	return Promise.all( faces.map( async ( face, i ) => ( {
		name: names[ i ],
		data: new Blob( [ await encodePNG( face, size, size ) as BlobPart ], { type: 'image/png' } ),
	} ) ) );

}

/**
 * Linear RGBA floats → RGBA half floats (the capture's own values when it is half float). With
 * `mantissaBits` below 10 the radiance (not the coverage) is rounded to that many mantissa bits:
 * a relative error of at most 2^-(bits+1), and runs of equal low bits that zlib packs.
 */
export function toHalfFloats( face: Float32Array, mantissaBits = 10 ): Uint16Array {

	const out = new Uint16Array( face.length );
	const drop = 10 - mantissaBits;
	const mask = ~ ( ( 1 << drop ) - 1 ) & 0xffff, half = drop > 0 ? 1 << ( drop - 1 ) : 0;
	for ( let i = 0; i < face.length; i ++ ) {

		const h = DataUtils.toHalfFloat( face[ i ] );
		if ( drop === 0 || i % 4 === 3 || ( h & 0x7c00 ) === 0x7c00 ) {

			out[ i ] = h;
			continue;

		}

		// Half floats of one sign order as their bit patterns: rounding the pattern rounds the value
		// (a carry moves into the exponent); never up into infinity.
		const rounded = ( ( h & 0x7fff ) + half ) & mask;
		out[ i ] = ( h & 0x8000 ) | ( ( rounded & 0x7c00 ) === 0x7c00 ? ( h & 0x7fff & mask ) : rounded );

	}

	return out;

}

export interface BakedCube {
	format: 'png' | 'ktx2';
	/** The image files (six faces, or one cube), named as `bakedFileNames` says. */
	files: BakedFile[];
	radiance: BakedRadiance;
	/** Mip levels in the file (KTX2: the capture's chain; PNG: 1, the loader rebuilds them). */
	levels: number;
}

/**
 * A captured cube as files a CubeTexture samples like the render target (the texels moved as
 * src/core/files/cubeFaces.ts says): six PNG faces, or a KTX2 cube of half floats with every mip level
 * the capture made (the shadow's soft lookup reads them; a half-float cube cannot rebuild its
 * mips on a GPU without half-float rendering). `auto` picks KTX2 when radiance above 1 would clip.
 * Warns when a PNG bake clips.
 */
export async function bakeCube( renderer: WebGLRenderer, target: WebGLCubeRenderTarget,
	options: { format: BakeFormat; prefix: string; zlib: boolean; mantissaBits: number }, label: string ): Promise<BakedCube> {

	const { format, prefix, zlib, mantissaBits } = options;
	const faces = readCubeFaces( renderer, target );
	const { max, above } = measureRadiance( faces );
	const chosen = format === 'auto' ? ( max > CLIP ? 'ktx2' : 'png' ) : format;
	if ( chosen === 'ktx2' ) {

		const count = maxMipLevel( target.texture ) + 1;
		const levels = Array.from( { length: count }, ( _, level ) => {

			const size = Math.max( 1, target.width >> level );
			const read = level === 0 ? faces : readCubeFaces( renderer, target, level );
			const image = renderTargetToImageFaces<Float32Array>( read, size, ( n ) => new Float32Array( n ) );
			return { size, faces: image.map( ( face ) => toHalfFloats( face, mantissaBits ) ) };

		} );
		const { encodeKTX2Cube } = await import( '../../core/files/ktx2.js' );
		const data = await encodeKTX2Cube( levels, { zlib } );
		return {
			format: 'ktx2', levels: count,
			files: [ { name: bakedFileNames( 'ktx2', prefix )[ 0 ], data: new Blob( [ data as BlobPart ], { type: 'image/ktx2' } ) } ],
			radiance: { encoding: 'rgba16f', max, clipped: 0, above, ...( mantissaBits < 10 ? { mantissaBits } : {} ) },
		};

	}

	const { faces: bytes, radiance } = quantizeFaces( faces );
	if ( radiance.clipped > 0 ) {

		console.warn( `three-local-cubemap: ${label}: toFiles(): ${( radiance.clipped * 100 ).toFixed( 2 )} % of the texels have radiance ` +
			`above 1 (up to ${radiance.max.toFixed( 2 )}), clipped by the 8-bit PNG faces; reflections of those parts load darker than captured ` +
				'(toFiles( renderer, { format: \'ktx2\' } ) or \'auto\' keeps them)' );

	}

	const images = renderTargetToImageFaces<Uint8Array>( bytes, target.width, ( n ) => new Uint8Array( n ) );
	return { format: 'png', levels: 1, files: await encodeFaces( images, target.width, bakedFileNames( 'png', prefix ) ), radiance };

}
