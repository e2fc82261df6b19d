// The React entry's refusals, rendered on the server (no WebGL needed): each names the component
// and says what was wrong, in the main entry's words where it has them.
import { createElement } from 'react';
import { renderToString } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { LocalCubemap, LocalCubemapGroup, LocalCubemapHelper, StereoReflector, useLocalCubemapMaterial } from 'three-local-cubemap/react';
import { LocalCubemapError } from 'three-local-cubemap';
import { asComponent, checkFrames, sameValue, toBox, toVector } from '../../src/react/props.js';
import { Box3, Vector3 } from 'three';

/** The error a render throws (the render must throw). */
function renderError( element: ReturnType<typeof createElement> ): LocalCubemapError {

	try {

		renderToString( element );

	} catch ( error ) {

		return error as LocalCubemapError;

	}

	throw new Error( 'the render did not throw' );

}

function Ball( props: { options?: object } ) {

	useLocalCubemapMaterial( props.options );
	return null;

}

describe( 'the React entry refuses by name', () => {

	it( 'components outside <Canvas>', () => {

		for ( const [ component, name ] of [
			[ LocalCubemap, 'LocalCubemap' ], [ LocalCubemapGroup, 'LocalCubemapGroup' ], [ LocalCubemapHelper, 'LocalCubemapHelper' ],
			[ StereoReflector, 'StereoReflector' ],
		] as const ) {

			const props = { position: [ 0, 1, 0 ], box: [[ - 1, 0, - 1 ], [ 1, 2, 1 ]] };
			const error = renderError( createElement( component as never, props as never ) );
			expect( error ).toBeInstanceOf( LocalCubemapError );
			expect( error.message ).toBe( `three-local-cubemap: <${name}>: must be inside @react-three/fiber's <Canvas> (it needs the Canvas's renderer and scene)` );

		}

	} );

	it( 'a material opting in with no probe around it (and not with one given)', () => {

		const error = renderError( createElement( Ball ) );
		expect( error.message ).toBe( 'three-local-cubemap: <useLocalCubemapMaterial>: found no probe: use it inside a <LocalCubemap> or <LocalCubemapGroup>, or give it { probe }' );
		expect( () => renderToString( createElement( Ball, { options: { probe: {} } } ) ) ).not.toThrow();

	} );

	it( 'props of the wrong type, in the main entry\'s words with the component\'s name', () => {

		expect( () => checkFrames( 'LocalCubemap', - 1 ) ).toThrow( 'three-local-cubemap: <LocalCubemap>: frames must be a whole number of frames >= 0 or Infinity, got number -1' );
		expect( () => checkFrames( 'LocalCubemap', '2' ) ).toThrow( /frames must be/ );
		expect( checkFrames( 'LocalCubemap', Infinity ) ).toBe( Infinity );
		const error = ( () => {

			try {

				asComponent( 'LocalCubemap', () => {

					throw new LocalCubemapError( 'LocalCubemap', 'position must be a THREE.Vector3, got a string' );

				} );

			} catch ( caught ) {

				return caught as LocalCubemapError;

			}

		} )();
		expect( error?.where ).toBe( '<LocalCubemap>' );
		expect( error?.message ).toBe( 'three-local-cubemap: <LocalCubemap>: position must be a THREE.Vector3, got a string' );
		// Errors that are not the package's pass through unchanged.
		expect( () => asComponent( 'LocalCubemap', () => {

			throw new TypeError( 'x' );

		} ) ).toThrow( TypeError );

	} );

} );

describe( 'the React entry\'s props', () => {

	it( 'take tuples for vectors and boxes, and hand anything else on for the main entry to check', () => {

		expect( toVector( [ 1, 2, 3 ] ) ).toEqual( new Vector3( 1, 2, 3 ) );
		expect( toBox( [[ - 1, 0, - 1 ], [ 1, 2, 1 ]] ) ).toEqual( new Box3( new Vector3( - 1, 0, - 1 ), new Vector3( 1, 2, 1 ) ) );
		expect( toVector( 'up' as never ) ).toBe( 'up' );

	} );

	it( 'compare plain values and three\'s maths by value, everything else by identity', () => {

		expect( sameValue( { refraction: { ior: 1.5 } }, { refraction: { ior: 1.5 } } ) ).toBe( true );
		expect( sameValue( { refraction: { ior: 1.5 } }, { refraction: { ior: 1.33 } } ) ).toBe( false );
		expect( sameValue( new Vector3( 1, 2, 3 ), new Vector3( 1, 2, 3 ) ) ).toBe( true );
		expect( sameValue( new Vector3( 1, 2, 3 ), new Vector3( 1, 2, 4 ) ) ).toBe( false );
		expect( sameValue( [ { light: new Vector3() } ], [ { light: new Vector3() } ] ) ).toBe( true );
		expect( sameValue( { a: new Map() }, { a: new Map() } ) ).toBe( false );

	} );

} );
