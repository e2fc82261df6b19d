// Draws the site's icons in code (no downloaded assets): an isometric cube, its three visible
// faces in the ice-blue shades of the demo, on the examples' dark background.
// `node scripts/make-icons.mjs` rewrites public/favicon.png and public/icon-*.png.
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { PNG } from 'pngjs';

const OUT = resolve( import.meta.dirname, '../public' );
const BACKGROUND = [ 17, 17, 17 ];
const FACES = [[ 200, 236, 255 ], [ 110, 170, 220 ], [ 50, 95, 150 ]]; // top, left, right

function inside( x, y, polygon ) {

	let hit = false;
	for ( let i = 0, j = polygon.length - 1; i < polygon.length; j = i ++ ) {

		const [ xi, yi ] = polygon[ i ], [ xj, yj ] = polygon[ j ];
		if ( ( yi > y ) !== ( yj > y ) && x < ( xj - xi ) * ( y - yi ) / ( yj - yi ) + xi ) hit = ! hit;

	}

	return hit;

}

function drawIcon( size ) {

	const png = new PNG( { width: size, height: size } );
	// The cube's hexagon in unit coordinates (0..1), centred, with a margin for maskable icons.
	const c = [ 0.5, 0.5 ], r = 0.34, h = r * Math.sqrt( 3 ) / 2;
	const top = [[ c[ 0 ], c[ 1 ] - r ], [ c[ 0 ] + h, c[ 1 ] - r / 2 ], c, [ c[ 0 ] - h, c[ 1 ] - r / 2 ]];
	const left = [[ c[ 0 ] - h, c[ 1 ] - r / 2 ], c, [ c[ 0 ], c[ 1 ] + r ], [ c[ 0 ] - h, c[ 1 ] + r / 2 ]];
	const right = [ c, [ c[ 0 ] + h, c[ 1 ] - r / 2 ], [ c[ 0 ] + h, c[ 1 ] + r / 2 ], [ c[ 0 ], c[ 1 ] + r ]];
	const SAMPLES = 4; // supersampling per axis, for smooth edges

	for ( let y = 0; y < size; y ++ ) {

		for ( let x = 0; x < size; x ++ ) {

			const sum = [ 0, 0, 0 ];
			for ( let sy = 0; sy < SAMPLES; sy ++ ) {

				for ( let sx = 0; sx < SAMPLES; sx ++ ) {

					const u = ( x + ( sx + 0.5 ) / SAMPLES ) / size, v = ( y + ( sy + 0.5 ) / SAMPLES ) / size;
					const colour = inside( u, v, top ) ? FACES[ 0 ] : inside( u, v, left ) ? FACES[ 1 ] : inside( u, v, right ) ? FACES[ 2 ] : BACKGROUND;
					for ( let k = 0; k < 3; k ++ ) sum[ k ] += colour[ k ];

				}

			}

			const i = ( y * size + x ) * 4;
			for ( let k = 0; k < 3; k ++ ) png.data[ i + k ] = Math.round( sum[ k ] / ( SAMPLES * SAMPLES ) );
			png.data[ i + 3 ] = 255;

		}

	}

	return PNG.sync.write( png );

}

writeFileSync( resolve( OUT, 'favicon.png' ), drawIcon( 32 ) );
for ( const size of [ 180, 192, 512 ] ) writeFileSync( resolve( OUT, `icon-${size}.png` ), drawIcon( size ) );
