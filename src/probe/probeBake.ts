import { FloatType, HalfFloatType, UnsignedByteType, type WebGLCubeRenderTarget, type WebGLRenderer } from 'three';
import { renderTargetToImageFaces } from './cubeFaces.js';
import { encodePNG } from '../utils/png.js';
import { fail } from '../utils/validation.js';

/** One file of a bake: its name (relative to the probe or group file) and its bytes. */
export interface BakedFile {
	name: string;
	data: Blob;
}

/** What the bake learnt of the radiance it wrote. */
export interface BakedRadiance {
	encoding: 'srgb8';
	/** The largest linear radiance of any channel captured. */
	max: number;
	/** The fraction of texels with a channel above 1 (clipped by the 8-bit faces). */
	clipped: number;
}

/**
 * The captured cube as stored, face by face (+x … -z, row 0 first), linear RGBA floats
 * (alpha = coverage). Reads a float cube as FLOAT (what WebGL2 guarantees for float colour
 * buffers), an 8-bit one as UNSIGNED_BYTE.
 */
export function readCubeFaces( renderer: WebGLRenderer, target: WebGLCubeRenderTarget ): Float32Array[] {

	const gl = renderer.getContext() as WebGL2RenderingContext;
	const size = target.width;
	const type = target.texture.type;
	const float = type === HalfFloatType || type === FloatType;
	if ( ! float && type !== UnsignedByteType ) fail( 'LocalCubemap', `toFiles(): cannot read a cube of texel type ${type}; capture with HalfFloatType, FloatType or UnsignedByteType` );
	const previous = renderer.getRenderTarget();
	const previousFace = renderer.getActiveCubeFace();
	const previousLevel = renderer.getActiveMipmapLevel();
	const faces: Float32Array[] = [];
	try {

		for ( let face = 0; face < 6; face ++ ) {

			renderer.setRenderTarget( target, face );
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
				if ( v > 1 + 0.5 / 255 ) over = true;
				bytes[ i + c ] = Math.round( linearToSRGB( Math.min( 1, Math.max( 0, v || 0 ) ) ) * 255 );

			}

			bytes[ i + 3 ] = Math.round( Math.min( 1, Math.max( 0, face[ i + 3 ] || 0 ) ) * 255 );
			if ( over ) clipped ++;
			texels ++;

		}

		return bytes;

	} );

	return { faces: out, radiance: { encoding: 'srgb8', max, clipped: texels ? clipped / texels : 0 } };

}

/** Six 8-bit faces (row 0 = the top row) as PNG files with the given names. */
export async function encodeFaces( faces: readonly Uint8Array[], size: number, names: readonly string[] ): Promise<BakedFile[]> {

	return Promise.all( faces.map( async ( face, i ) => ( {
		name: names[ i ],
		data: new Blob( [ await encodePNG( face, size, size ) as BlobPart ], { type: 'image/png' } ),
	} ) ) );

}

/**
 * A captured cube as six PNG faces a CubeTexture of images samples like the render target (the
 * texels moved as src/probe/cubeFaces.ts says). Warns when radiance above 1 was clipped.
 */
export async function bakeCubeFaces( renderer: WebGLRenderer, target: WebGLCubeRenderTarget, names: readonly string[], label: string ): Promise<{ files: BakedFile[]; radiance: BakedRadiance }> {

	const { faces, radiance } = quantizeFaces( readCubeFaces( renderer, target ) );
	if ( radiance.clipped > 0 ) {

		console.warn( `three-local-cubemap: ${label}: toFiles(): ${( radiance.clipped * 100 ).toFixed( 2 )} % of the texels have radiance above 1 (up to ${radiance.max.toFixed( 2 )}), clipped by the 8-bit PNG faces; reflections of those parts load darker than captured (an HDR format is not written yet)` );

	}

	const images = renderTargetToImageFaces<Uint8Array>( faces, target.width, ( n ) => new Uint8Array( n ) );
	return { files: await encodeFaces( images, target.width, names ), radiance };

}
