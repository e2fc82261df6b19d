// `npm run thumbnails`: the examples index's pictures, public/thumbnails/<example>.png, each its
// golden image (tests/golden/example-<name>.png, what the pixel test renders) averaged down to
// 320 pixels wide. Run it after a golden changed on purpose.
import { mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { PNG } from 'pngjs';

const ROOT = resolve( import.meta.dirname, '../..' );
const GOLDEN = resolve( ROOT, 'tests/golden' );
const OUT = resolve( ROOT, 'public/thumbnails' );
const WIDTH = 320;

/** The mean of each factor × factor block: no aliasing from the downscale itself. */
function downscale( image, factor ) {

	const width = Math.floor( image.width / factor ), height = Math.floor( image.height / factor );
	const out = new PNG( { width, height, colorType: 2 } );
	for ( let y = 0; y < height; y ++ ) for ( let x = 0; x < width; x ++ ) {

		const sum = [ 0, 0, 0 ];
		for ( let dy = 0; dy < factor; dy ++ ) for ( let dx = 0; dx < factor; dx ++ ) {

			const i = ( ( y * factor + dy ) * image.width + x * factor + dx ) * 4;
			for ( let c = 0; c < 3; c ++ ) sum[ c ] += image.data[ i + c ];

		}

		const o = ( y * width + x ) * 4;
		for ( let c = 0; c < 3; c ++ ) out.data[ o + c ] = Math.round( sum[ c ] / ( factor * factor ) );
		out.data[ o + 3 ] = 255;

	}

	return out;

}

mkdirSync( OUT, { recursive: true } );
// The examples' default views only: example-<name>.png, not their other views (-view2, -xr, -lake).
const names = readdirSync( GOLDEN ).map( ( file ) => /^example-([a-z-]+)\.png$/.exec( file )?.[ 1 ] ).filter( Boolean )
	.filter( ( name, _, all ) => ! all.some( ( other ) => other !== name && name.startsWith( `${other}-` ) ) );
for ( const name of names ) {

	const image = PNG.sync.read( readFileSync( resolve( GOLDEN, `example-${name}.png` ) ) );
	const factor = image.width / WIDTH;
	if ( ! Number.isInteger( factor ) ) throw new Error( `thumbnails: example-${name}.png is ${image.width} wide, not a multiple of ${WIDTH}` );
	const file = resolve( OUT, `${name}.png` );
	writeFileSync( file, PNG.sync.write( downscale( image, factor ), { colorType: 2 } ) );
	console.log( `${file}: ${image.width}×${image.height} → ${image.width / factor}×${image.height / factor}` );

}
