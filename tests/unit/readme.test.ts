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

		if ( ! [ 'ts', 'tsx', 'js', 'jsx', 'typescript', 'javascript' ].includes( block.lang ) ) continue;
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

/** The anchors GitHub gives a document's headings: lower case, punctuation dropped, spaces as hyphens. */
function anchors( markdown: string ): Set<string> {

	const withoutCode = markdown.replace( /^```[\s\S]*?^```/gm, '' );
	return new Set( [ ...withoutCode.matchAll( /^#{1,6} (.+)$/gm ) ].map( ( match ) => match[ 1 ].toLowerCase().replace( /[^\p{L}\p{N}\s_-]/gu, '' ).replace( /\s/g, '-' ) ) );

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

	it( 'find the anchors of headings as GitHub names them (control: a missing one is not found)', () => {

		const found = anchors( '# The three.js range\n## `new LocalCubemap( options )`\n```sh\n# not a heading\n```\n' );
		expect( [ ...found ] ).toEqual( [ 'the-threejs-range', 'new-localcubemap-options-' ] );

	} );

	it( 'link files of the repository that exist, and headings in them that exist', () => {

		const broken: string[] = [];
		for ( const file of [ ...DOCS, 'CHANGELOG.md' ] ) {

			for ( const match of read( file ).matchAll( /\]\(([^)\s]+)\)/g ) ) {

				const [ target, anchor ] = match[ 1 ].split( '#' );
				if ( /^[a-z]+:/.test( target ) ) continue;
				const path = target === '' ? resolve( ROOT, file ) : resolve( ROOT, dirname( file ), target );
				if ( ! existsSync( path ) ) broken.push( `${file}: ${match[ 1 ]}` );
				else if ( anchor && path.endsWith( '.md' ) && ! anchors( readFileSync( path, 'utf8' ) ).has( anchor ) ) broken.push( `${file}: ${match[ 1 ]} (no such heading)` );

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
