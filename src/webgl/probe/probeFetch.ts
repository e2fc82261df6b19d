import {
	CompressedCubeTexture, CubeTexture, HalfFloatType, LinearFilter, LinearMipmapLinearFilter, LinearSRGBColorSpace,
	RGBAFormat, SRGBColorSpace,
} from 'three';
import { fail } from '../../core/utils/validation.js';

/** A URL resolved against the page (relative file names in a probe file resolve against the file). */
function absolute( url: string, base?: string ): string {

	const page = typeof document !== 'undefined' ? document.baseURI : ( globalThis.location?.href ?? undefined );
	try {

		return new URL( url, base ?? page ).href;

	} catch {

		return url;

	}

}

async function fetchOk( where: string, what: string, url: string ): Promise<Response> {

	let response: Response;
	try {

		response = await fetch( url );

	} catch ( error ) {

		fail( where, `could not fetch ${what} ${url}: ${( error as Error ).message}` );

	}

	if ( ! response.ok ) fail( where, `could not fetch ${what} ${url}: HTTP ` +
		`${response.status}${response.statusText ? ' ' + response.statusText : ''}` );
	if ( ( response.headers.get( 'content-type' ) ?? '' ).toLowerCase().startsWith( 'text/html' ) ) fail( where, htmlPage( what, url ) );
	return response;

}

/** A dev server (Vite's dev and preview servers) answers a file it does not have with its index.html, status 200. */
function htmlPage( what: string, url: string ): string {

	return `${what} ${url} came back as an HTML page, not the file: the path is likely wrong (a dev server such as Vite's answers ` +
		'a missing file with index.html); check that the files toFiles() wrote are served at that URL (in Vite, under public/)';

}

/** An HTML page served without its content type (or as text/plain) is told by its first characters. */
function looksLikeHTML( text: string ): boolean {

	return /^\s*<(!doctype html|html[\s>])/i.test( text );

}

/** The probe or group file at `url`, parsed as JSON (its absolute URL beside it, to resolve the faces). */
export async function fetchProbeFile( where: string, url: string ): Promise<{ json: unknown; url: string }> {

	if ( typeof url !== 'string' || url.length === 0 ) fail( where, `url must be a non-empty string, got ${JSON.stringify( url )}` );
	const resolved = absolute( url );
	const text = await ( await fetchOk( where, 'the probe file', resolved ) ).text();
	if ( looksLikeHTML( text ) ) fail( where, htmlPage( 'the probe file', resolved ) );
	try {

		return { json: JSON.parse( text ), url: resolved };

	} catch {

		// Not the parser's message: it quotes the file, which may be binary.
		fail( where, `${resolved} is not JSON; a probe file is the .json a bake wrote (toFiles()), not an image` );

	}

}

const FACE_LABELS = [ '+x', '-x', '+y', '-y', '+z', '-z' ];

/**
 * The six faces of a baked probe as one CubeTexture of images (sRGB, mipmapped; three samples it
 * mirrored in x, as every CubeTexture of images). Decoded without premultiplying and without
 * colour conversion: the bytes of the file, transparent texels' colours included.
 */
export async function loadCubeFaces( where: string, baseUrl: string, faces: readonly string[], resolution: number ): Promise<CubeTexture> {

	const images = await Promise.all( faces.map( async ( face, i ) => {

		const url = absolute( face, baseUrl );
		const blob = await ( await fetchOk( where, `face ${FACE_LABELS[ i ]}`, url ) ).blob();
		let image: ImageBitmap;
		try {

			image = await createImageBitmap( blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' } );

		} catch ( error ) {

			fail( where, `face ${FACE_LABELS[ i ]} ${url} is not an image this browser decodes (${( error as Error ).message}); expected a PNG` );

		}

		if ( image.width !== resolution || image.height !== resolution ) {

			const size = `${image.width} × ${image.height}`;
			image.close();
			fail( where, `face ${FACE_LABELS[ i ]} ${url} is ${size}, the file says resolution ${resolution}` );

		}

		return image;

	} ) );

	const texture = new CubeTexture( images as unknown as HTMLImageElement[] );
	texture.name = 'LocalCubemap (loaded)';
	texture.colorSpace = SRGBColorSpace;
	texture.generateMipmaps = true;
	texture.minFilter = LinearMipmapLinearFilter;
	texture.magFilter = LinearFilter;
	texture.needsUpdate = true;
	// The bitmaps are the texture's: freed with it.
	texture.addEventListener( 'dispose', () => images.forEach( ( image ) => image.close() ) );
	return texture;

}

/**
 * A baked KTX2 cube (RGBA16 SFLOAT, six faces, its mip chain) as one half-float cube texture that
 * samples like the PNG faces' CubeTexture (three mirrors it in x too: the file holds image faces).
 * Linear radiance, coverage in alpha, the mips as baked (none rebuilt: a half-float cube needs
 * half-float rendering for that, which WebGL2 does not promise). Checked against the JSON.
 */
export async function loadCubeKTX2( where: string, baseUrl: string, cube: string, resolution: number,
	levels: number ): Promise<CubeTexture> {

	const url = absolute( cube, baseUrl );
	const bytes = new Uint8Array( await ( await fetchOk( where, 'the KTX2 cube', url ) ).arrayBuffer() );
	// The KTX2 reader comes with the first KTX2 load, not with the module (most apps never load one).
	const { decodeKTX2Cube } = await import( '../../core/files/ktx2.js' );
	const file = await decodeKTX2Cube( `${where}: cube ${url}`, bytes );
	if ( file.size !== resolution ) fail( where, `cube ${url} is ${file.size}², the file says resolution ${resolution}` );
	if ( file.levels.length !== levels ) fail( where, `cube ${url} holds ${file.levels.length} mip levels, the file says ${levels}` );
	const faces = Array.from( { length: 6 }, ( _, face ) => ( {
		width: file.size, height: file.size,
		mipmaps: file.levels.map( ( level ) => ( { data: level.faces[ face ], width: level.size, height: level.size } ) ),
	} ) );
	const texture = new CompressedCubeTexture( faces as never, RGBAFormat as never, HalfFloatType );
	// The mips are the faces' own (three reads them there for a compressed cube); none at the top.
	texture.mipmaps = [];
	texture.name = 'LocalCubemap (loaded, KTX2)';
	texture.colorSpace = LinearSRGBColorSpace;
	texture.generateMipmaps = false;
	texture.minFilter = levels > 1 ? LinearMipmapLinearFilter : LinearFilter;
	texture.magFilter = LinearFilter;
	texture.needsUpdate = true;
	return texture as unknown as CubeTexture;

}
