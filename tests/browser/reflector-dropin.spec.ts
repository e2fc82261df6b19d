// StereoReflector as a drop-in for three's Reflector: a port of three.js's webxr_vr_sandbox example
// in the emulated headset (iwer, Quest 3, both eyes side by side), rendered once with three's
// Reflector and once with StereoReflector from the same options object; the mirror's pixels are
// compared per eye. Controls the comparison must reject: the package's old look (white multiply
// tint) and both eyes sampling the left eye's texture.
import { expect, test, type Page } from '@playwright/test';
import { watchPage } from './support/page.js';

const WIDTH = 512, HEIGHT = 256, HALF = WIDTH / 2;

type Pixels = Uint8Array;
type Render = ( kind: 'three' | 'stereo' | 'stereo-shader' | 'stand-in', options?: Record<string, unknown> | null,
	shareLeftEye?: boolean ) => Promise<Pixels>;

async function open( page: Page ) {

	await page.setViewportSize( { width: WIDTH, height: HEIGHT } );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/reflector-dropin.html' );
	await page.waitForFunction( () => window.__dropInReady === true );
	await page.evaluate( () => window.__dropIn.enter() );
	const render: Render = async ( kind, options = null, shareLeftEye = false ) => new Uint8Array( Buffer.from(
		await page.evaluate( ( [ k, o, s ] ) => window.__dropIn.render( k, o, s ), [ kind, options, shareLeftEye ] as const ), 'base64' ) );
	return { problems, render };

}

interface EyeComparison {
	pixels: number; maxDifference: number; meanDifference: number; over0: number; over1: number; meanA: number[]; meanB: number[];
}

/** Per eye (0 left, 1 right), over the pixels the flat stand-in of the mirror covered. */
function compare( mask: Pixels, a: Pixels, b: Pixels ): EyeComparison[] {

	return [ 0, 1 ].map( ( eye ) => {

		let pixels = 0, max = 0, sum = 0, over0 = 0, over1 = 0;
		const meanA = [ 0, 0, 0 ], meanB = [ 0, 0, 0 ];
		for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = eye * HALF; x < ( eye + 1 ) * HALF; x ++ ) {

			const i = ( y * WIDTH + x ) * 4;
			if ( ! ( mask[ i ] > 200 && mask[ i + 1 ] < 60 && mask[ i + 2 ] > 200 ) ) continue;
			pixels ++;
			let worst = 0;
			for ( let c = 0; c < 3; c ++ ) {

				const d = Math.abs( a[ i + c ] - b[ i + c ] );
				worst = Math.max( worst, d );
				sum += d;
				meanA[ c ] += a[ i + c ];
				meanB[ c ] += b[ i + c ];

			}

			max = Math.max( max, worst );
			if ( worst > 0 ) over0 ++;
			if ( worst > 1 ) over1 ++;

		}

		return {
			pixels, maxDifference: max, meanDifference: sum / ( 3 * Math.max( 1, pixels ) ), over0, over1,
			meanA: meanA.map( ( v ) => Math.round( v / Math.max( 1, pixels ) ) ),
			meanB: meanB.map( ( v ) => Math.round( v / Math.max( 1, pixels ) ) ),
		};

	} );

}

const describe = ( label: string, r: EyeComparison[] ) => `${label}: `
	+ r.map( ( e, i ) => `${i === 0 ? 'L' : 'R'} ${e.pixels} px, max ${e.maxDifference}/255, mean ${e.meanDifference.toFixed( 3 )}, px >0: ` +
		`${e.over0}, >1: ${e.over1}, mean colour three (${e.meanA}) vs ours (${e.meanB})` ).join( '; ' );

test( 'the sandbox example with StereoReflector swapped in for three\'s Reflector: the same mirror pixels in each eye; the old look and a shared texture differ', async ( { page } ) => {

	test.setTimeout( 600_000 ); // eight renders of the scene in both eyes on a CPU rasterizer
	const { problems, render } = await open( page );
	expect( await page.evaluate( () => window.__dropIn.presenting() ) ).toBe( true );

	const mask = await render( 'stand-in' );
	const three = await render( 'three' );
	const ours = await render( 'stereo' );
	const state = await page.evaluate( () => window.__dropIn.stereoState() );
	expect( state, 'one pass per eye before the main pass, the example\'s texture size, three\'s default MSAA' )
		.toEqual( { passes: 2, skipped: 0, nested: 0, target: [ WIDTH, HEIGHT, 4 ] } );

	const swap = compare( mask, three, ours );
	const notes = [ describe( 'example options', swap ) ];

	// Reflector's own shader run by StereoReflector (the `shader` option's contract).
	const shaderSwap = compare( mask, three, await render( 'stereo-shader' ) );
	notes.push( describe( 'shader: Reflector.ReflectorShader', shaderSwap ) );

	// Fractional sizes, as innerWidth * devicePixelRatio gives on some phones.
	const fractional = { textureWidth: 300.875, textureHeight: 200.5, clipBias: 0.003, color: 0xc1cbcb };
	const fractionalSwap = compare( mask, await render( 'three', fractional ), await render( 'stereo', fractional ) );
	notes.push( describe( 'fractional 300.875 × 200.5, color 0xc1cbcb, clipBias 0.003', fractionalSwap ) );

	// Control 1: the package's old defaults (white tint, multiplied) look different.
	const oldLook = compare( mask, three, await render( 'stereo', { textureWidth: WIDTH, textureHeight: HEIGHT, tint: 0xffffff } ) );
	notes.push( describe( 'control, old look (tint white)', oldLook ) );

	// Control 2: both eyes sample the left eye's reflection.
	const shared = compare( mask, three, await render( 'stereo', null, true ) );
	notes.push( describe( 'control, left eye\'s texture in both eyes', shared ) );

	test.info().annotations.push( { type: 'measured', description: notes.join( '\n' ) } );
	console.log( notes.join( '\n' ) );

	for ( const r of [ ...swap, ...shaderSwap, ...fractionalSwap ] ) {

		expect( r.pixels, 'the mirror is in view in both eyes' ).toBeGreaterThan( 500 );
		expect( r.maxDifference ).toBeLessThanOrEqual( 1 );
		expect( r.meanDifference ).toBeLessThan( 0.05 );

	}

	for ( const r of oldLook ) expect( r.meanDifference, 'the old look is told apart' ).toBeGreaterThan( 5 );
	expect( shared[ 0 ].maxDifference, 'shared texture: the left eye is still right' ).toBeLessThanOrEqual( 1 );
	expect( shared[ 1 ].meanDifference, 'shared texture: the right eye is told apart' ).toBeGreaterThan( 2 );
	expect( problems.errors ).toEqual( [] );

} );
