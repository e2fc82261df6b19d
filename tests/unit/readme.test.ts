// The README's code is the tested code: every TypeScript / JavaScript block is a file of
// tests/snippets/ (type-checked by tsc, run by tests/browser/snippets.spec.ts), shown verbatim.
// Its images are absolute URLs into the repository (the npm page has no files to resolve against).
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve( import.meta.dirname, '../..' );
const README = readFileSync( resolve( ROOT, 'README.md' ), 'utf8' );
const PACKAGE = JSON.parse( readFileSync( resolve( ROOT, 'package.json' ), 'utf8' ) ) as { repository: { url: string } };

interface CodeBlock { lang: string; body: string; marker: string | null; line: number }

function codeBlocks( markdown: string ): CodeBlock[] {

	const lines = markdown.split( '\n' );
	const blocks: CodeBlock[] = [];
	for ( let i = 0; i < lines.length; i ++ ) {

		const open = /^```(\w*)$/.exec( lines[ i ] );
		if ( ! open ) continue;
		let end = i + 1;
		while ( end < lines.length && lines[ end ] !== '```' ) end ++;
		const marker = /^<!-- snippet: (\S+) -->$/.exec( lines[ i - 1 ] ?? '' );
		blocks.push( { lang: open[ 1 ], body: lines.slice( i + 1, end ).join( '\n' ), marker: marker ? marker[ 1 ] : null, line: i + 1 } );
		i = end;

	}

	return blocks;

}

describe( 'the README', () => {

	const blocks = codeBlocks( README );

	it( 'shows every TypeScript and JavaScript block from a snippet file, verbatim', () => {

		const code = blocks.filter( ( block ) => [ 'ts', 'js', 'typescript', 'javascript' ].includes( block.lang ) );
		expect( code.length ).toBeGreaterThanOrEqual( 6 );
		for ( const block of code ) {

			expect( block.marker, `README line ${block.line}: a code block without <!-- snippet: file --> above it` ).not.toBeNull();
			const file = resolve( ROOT, block.marker! );
			expect( existsSync( file ), block.marker! ).toBe( true );
			expect( block.body, `README line ${block.line} differs from ${block.marker}` ).toBe( readFileSync( file, 'utf8' ).replace( /\n$/, '' ) );

		}

	} );

	it( 'shows every snippet file', () => {

		const shown = new Set( blocks.map( ( block ) => block.marker ) );
		for ( const file of readdirSync( resolve( ROOT, 'tests/snippets' ) ) ) expect( shown.has( `tests/snippets/${file}` ), file ).toBe( true );

	} );

	it( 'links its images by absolute URLs into the repository, to files that exist', () => {

		const repository = /github\.com\/([^/]+\/[^/.]+)/.exec( PACKAGE.repository.url )![ 1 ];
		const prefix = `https://raw.githubusercontent.com/${repository}/main/`;
		const images = [ ...README.matchAll( /!\[[^\]]*\]\(([^)]+)\)/g ) ].map( ( match ) => match[ 1 ] );
		expect( images.length ).toBeGreaterThan( 0 );
		for ( const url of images ) {

			expect( url.startsWith( prefix ), url ).toBe( true );
			expect( existsSync( resolve( ROOT, url.slice( prefix.length ) ) ), url ).toBe( true );

		}

	} );

} );
