import { LocalCubemapError } from '../errors.js';
/**
 * Texel bookkeeping between the two kinds of cubemap three.js samples. A cube render target
 * (what capture() renders) is sampled as is: the texel at GL direction d holds the world seen
 * along d. A CubeTexture made of six images (what a loader gives) is sampled with x mirrored
 * (three's flipEnvMap): the texel at GL direction (-x, y, z) holds the world along (x, y, z). Baking
 * to image files therefore moves every texel; this file says where, from WebGL's cube-face table.
 */

/** GL direction of texel centre (column, row) of face f (0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z); row 0 is the first row in memory. */
export function faceDirection( face: number, column: number, row: number, size: number ): [ number, number, number ] {

	const sc = 2 * ( column + 0.5 ) / size - 1;
	const tc = 2 * ( row + 0.5 ) / size - 1;
	switch ( face ) {

		case 0: return [ 1, - tc, - sc ];
		case 1: return [ - 1, - tc, sc ];
		case 2: return [ sc, 1, tc ];
		case 3: return [ sc, - 1, - tc ];
		case 4: return [ sc, - tc, 1 ];
		default: return [ - sc, - tc, - 1 ];

	}

}

/** The face and texel a GL direction falls on (the inverse of faceDirection, nearest texel). */
export function directionTexel( x: number, y: number, z: number, size: number ): { face: number; column: number; row: number } {

	const ax = Math.abs( x ), ay = Math.abs( y ), az = Math.abs( z );
	let face: number, sc: number, tc: number;
	if ( ax >= ay && ax >= az ) {

		face = x > 0 ? 0 : 1;
		sc = x > 0 ? - z / ax : z / ax;
		tc = - y / ax;

	} else if ( ay >= az ) {

		face = y > 0 ? 2 : 3;
		sc = x / ay;
		tc = y > 0 ? z / ay : - z / ay;

	} else {

		face = z > 0 ? 4 : 5;
		sc = z > 0 ? x / az : - x / az;
		tc = - y / az;

	}

	const index = ( c: number ) => Math.min( size - 1, Math.max( 0, Math.floor( ( c + 1 ) / 2 * size ) ) );
	return { face, column: index( sc ), row: index( tc ) };

}

/**
 * Six render-target faces (rows as read back: row 0 first, RGBA, `channels` values a texel) to six
 * image faces a CubeTexture of images samples the same way (row 0 = the image's top row).
 */
export function renderTargetToImageFaces<T extends ArrayLike<number> & { length: number }>(
	faces: readonly T[], size: number, create: ( length: number ) => T & { [ index: number ]: number }, channels = 4,
): T[] {

	if ( faces.length !== 6 ) throw new LocalCubemapError( 'cubeFaces', `expected 6 faces, got ${faces.length}` );
	const out = faces.map( () => create( size * size * channels ) );
	for ( let face = 0; face < 6; face ++ ) for ( let row = 0; row < size; row ++ ) for ( let column = 0; column < size; column ++ ) {

		const [ gx, gy, gz ] = faceDirection( face, column, row, size );
		// Sampled along world (-gx, gy, gz) by three, this texel must show what the render target shows there.
		const from = directionTexel( - gx, gy, gz, size );
		const source = faces[ from.face ];
		const i = ( row * size + column ) * channels;
		const j = ( from.row * size + from.column ) * channels;
		for ( let c = 0; c < channels; c ++ ) out[ face ][ i + c ] = source[ j + c ];

	}

	return out;

}
