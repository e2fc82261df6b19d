import { describe, expect, it } from 'vitest';
import { directionTexel, faceDirection, renderTargetToImageFaces } from '../../src/core/files/cubeFaces.js';

describe( 'cube faces: render target → images', () => {

	it( 'directionTexel inverts faceDirection on every texel', () => {

		const size = 8;
		for ( let face = 0; face < 6; face ++ ) for ( let row = 0; row < size; row ++ ) for ( let column = 0; column < size; column ++ ) {

			const [ x, y, z ] = faceDirection( face, column, row, size );
			expect( directionTexel( x * 3, y * 3, z * 3, size ) ).toEqual( { face, column, row } );

		}

	} );

	it( 'moves each texel so that the mirrored lookup of the images finds what the render target had', () => {

		const size = 4;
		// Each render-target texel holds its own (face, column, row).
		const faces = Array.from( { length: 6 }, ( _, face ) => {

			const data = new Array<number>( size * size * 3 );
			for ( let row = 0; row < size; row ++ ) for ( let column = 0; column < size; column ++ ) data.splice( ( row * size + column ) * 3, 3,
				face, column, row );
			return data;

		} );
		const images = renderTargetToImageFaces<number[]>( faces, size, ( n ) => new Array<number>( n ).fill( - 1 ), 3 );
		for ( let face = 0; face < 6; face ++ ) for ( let row = 0; row < size; row ++ ) for ( let column = 0; column < size; column ++ ) {

			// three samples the images at (-x, y, z) for the world direction (x, y, z).
			const [ x, y, z ] = faceDirection( face, column, row, size );
			const at = directionTexel( - x, y, z, size );
			const k = ( at.row * size + at.column ) * 3;
			expect( images[ at.face ].slice( k, k + 3 ) ).toEqual( [ face, column, row ] );

		}

		// The x faces swap, the others stay, every face mirrored left-right.
		expect( images[ 0 ].slice( 0, 3 ) ).toEqual( [ 1, size - 1, 0 ] );
		expect( images[ 2 ].slice( 0, 3 ) ).toEqual( [ 2, size - 1, 0 ] );

	} );

	it( 'wants six faces', () => {

		expect( () => renderTargetToImageFaces<number[]>( [[]], 1, ( n ) => new Array<number>( n ) ) ).toThrow( /expected 6 faces, got 1/ );

	} );

} );
