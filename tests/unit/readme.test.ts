// The docs' code is the tested code: every TypeScript / JavaScript block of the README and of
// docs/*.md is a file of tests/snippets/ (type-checked by tsc, run by tests/browser/snippets.spec.ts
// and webgpu-snippet.spec.ts), shown verbatim. The README's images are absolute URLs into the
// repository (the npm page has no files to resolve against); the guides' links point at files that exist.
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve( import.meta.dirname, '../..' );
const PACKAGE = JSON.parse( readFileSync( resolve( ROOT, 'package.json' ), 'utf8' ) ) as { repository: { url: string } };
const GUIDES = readdirSync( resolve( ROOT, 'docs' ) ).filter( ( name ) => name.endsWith( '.md' ) ).map( ( name ) => `docs/${name}` );
const DOCS = [ 'README.md', ...GUIDES, 'CONTRIBUTING.md' ];
const read = ( file: string ) => readFileSync( resolve( ROOT, file ), 'utf8' );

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

/** The problems of one document's code blocks: a block without its file, or differing from it. */
function snippetProblems( file: string, markdown = read( file ) ): string[] {

	const problems: string[] = [];
	for ( const block of codeBlocks( markdown ) ) {

		if ( ! [ 'ts', 'js', 'typescript', 'javascript' ].includes( block.lang ) ) continue;
		if ( block.marker === null ) {

			problems.push( `${file} line ${block.line}: a code block without <!-- snippet: file --> above it` );
			continue;

		}

		const snippet = resolve( ROOT, block.marker );
		if ( ! existsSync( snippet ) ) problems.push( `${file} line ${block.line}: ${block.marker} does not exist` );
		else if ( block.body !== readFileSync( snippet, 'utf8' ).replace( /\n$/, '' ) ) {

			problems.push( `${file} line ${block.line} differs from ${block.marker}` );

		}

	}

	return problems;

}

describe( 'the README and the guides', () => {

	it( 'show every TypeScript and JavaScript block from a snippet file, verbatim', () => {

		expect( codeBlocks( read( 'README.md' ) ).filter( ( block ) => block.marker ).length ).toBeGreaterThanOrEqual( 2 );
		expect( DOCS.flatMap( ( file ) => snippetProblems( file ) ) ).toEqual( [] );

	} );

	it( 'reject a block that is not its file, and one without a file (negative control)', () => {

		const name = readdirSync( resolve( ROOT, 'tests/snippets' ) )[ 0 ];
		const body = read( `tests/snippets/${name}` );
		expect( snippetProblems( 'sample', `<!-- snippet: tests/snippets/${name} -->\n\`\`\`ts\n${body}\`\`\`\n` ) ).toEqual( [] );
		expect( snippetProblems( 'sample', `<!-- snippet: tests/snippets/${name} -->\n\`\`\`ts\n${body}// edited\n\`\`\`\n` ) ).toHaveLength( 1 );
		expect( snippetProblems( 'sample', `\`\`\`ts\n${body}\`\`\`\n` ) ).toHaveLength( 1 );
		expect( snippetProblems( 'sample', `<!-- snippet: tests/snippets/missing.ts -->\n\`\`\`ts\n${body}\`\`\`\n` ) ).toHaveLength( 1 );

	} );

	it( 'show every snippet file somewhere', () => {

		const shown = new Set( DOCS.flatMap( ( file ) => codeBlocks( read( file ) ).map( ( block ) => block.marker ) ) );
		for ( const file of readdirSync( resolve( ROOT, 'tests/snippets' ) ) ) expect( shown.has( `tests/snippets/${file}` ), file ).toBe( true );

	} );

	it( 'link the README\'s images by absolute URLs into the repository, to files that exist', () => {

		const repository = /github\.com\/([^/]+\/[^/.]+)/.exec( PACKAGE.repository.url )![ 1 ];
		const prefix = `https://raw.githubusercontent.com/${repository}/main/`;
		const images = [ ...read( 'README.md' ).matchAll( /!\[[^\]]*\]\(([^)]+)\)/g ) ].map( ( match ) => match[ 1 ] );
		expect( images.length ).toBeGreaterThan( 0 );
		for ( const url of images ) {

			expect( url.startsWith( prefix ), url ).toBe( true );
			expect( existsSync( resolve( ROOT, url.slice( prefix.length ) ) ), url ).toBe( true );

		}

	} );

	it( 'link files of the repository that exist', () => {

		const broken: string[] = [];
		for ( const file of [ ...DOCS, 'CHANGELOG.md' ] ) {

			for ( const match of read( file ).matchAll( /\]\(([^)\s]+)\)/g ) ) {

				const target = match[ 1 ].split( '#' )[ 0 ];
				if ( target === '' || /^[a-z]+:/.test( target ) ) continue;
				if ( ! existsSync( resolve( ROOT, dirname( file ), target ) ) ) broken.push( `${file}: ${match[ 1 ]}` );

			}

		}

		expect( broken ).toEqual( [] );

	} );

	it( 'keep the README a front door: at most 300 lines, with the two commands and links to every guide', () => {

		const readme = read( 'README.md' );
		expect( readme.split( '\n' ).length ).toBeLessThanOrEqual( 300 );
		expect( readme ).toContain( 'npm start' );
		expect( readme ).toContain( 'npm test' );
		for ( const guide of GUIDES ) expect( readme.includes( `](${guide}` ), guide ).toBe( true );

	} );

} );
