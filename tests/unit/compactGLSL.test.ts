// The library build's GLSL (scripts/compactGLSL.mjs) is the same program as the shaders/ files:
// the same tokens, each preprocessor directive still a line of its own.
import { readFileSync, readdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compactGLSL } from '../../scripts/compactGLSL.mjs';

const SHADERS = resolve( import.meta.dirname, '../../shaders' );

/** Tokens of GLSL without comments (an independent reading: a tokenizer, not the compactor's line rules). */
function tokens( source: string ): string[] {

	const code = source.replace( /\/\*[\s\S]*?\*\//g, ' ' ).replace( /\/\/[^\n]*/g, ' ' );
	return code.match( /[A-Za-z_]\w*|\d+\.?\d*(?:[eE][+-]?\d+)?[uUfF]?|\.\d+(?:[eE][+-]?\d+)?|\\\n|\S/g ) ?? [];

}

/** The preprocessor directives, whitespace collapsed. */
function directives( source: string ): string[] {

	return source.replace( /\/\*[\s\S]*?\*\//g, ' ' ).split( '\n' )
		.map( ( line ) => line.replace( /\/\/.*$/, '' ).replace( /\s+/g, ' ' ).trim() )
		.filter( ( line ) => line.startsWith( '#' ) );

}

describe( 'compactGLSL', () => {

	const files = readdirSync( SHADERS ).filter( ( f ) => f.endsWith( '.glsl' ) );

	it( 'keeps every token and directive line of every chunk, and drops comments and indentation', () => {

		expect( files.length ).toBeGreaterThan( 20 );
		let before = 0, after = 0;
		for ( const file of files ) {

			const source = readFileSync( join( SHADERS, file ), 'utf8' );
			const compact = compactGLSL( source );
			expect( tokens( compact ), file ).toEqual( tokens( source ) );
			expect( compact.split( '\n' ).filter( ( line ) => line.startsWith( '#' ) ), file ).toEqual( directives( source ) );
			expect( compact, file ).not.toMatch( /\/\/|\/\*|^\s/m );
			before += source.length;
			after += compact.length;

		}

		expect( after ).toBeLessThan( before * 0.8 );

	} );

	it( 'the checks can fail: a lost token or a directive joined to a line is seen', () => {

		const source = '#define A( x ) ( x * 2.0 )\nfloat f() {\n\treturn A( 1.0 ); // one\n}\n';
		expect( tokens( compactGLSL( source ) ) ).toEqual( tokens( source ) );
		expect( tokens( 'float f() { return A( 1.0 ) }' ) ).not.toEqual( tokens( source ) );
		expect( directives( '#define A( x ) ( x * 2.0 ) float f() {\n' ) ).not.toEqual( directives( source ) );

	} );

} );
