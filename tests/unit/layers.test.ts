// Imports in src/ only go downwards: every relative import of a module lands in its own folder or
// in a layer below. The order is the design's (../shared/DESIGN.md, the README's structure).
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const SRC = resolve( import.meta.dirname, '../../src' );

/** Lower numbers lie below; a folder may import its own files and anything with a lower number. */
const LAYER: Record<string, number> = {
	utils: 0,
	shaders: 1,
	probe: 2,
	shadow: 3, refraction: 3,
	material: 4,
	helpers: 5, xr: 5,
	'.': 6, // src/index.ts, the entry
	// src/webgpu/, the three-local-cubemap/webgpu entry, beside the WebGL one: neither imports the other
	// (the WebGL entry must pull in no three/webgpu code).
	webgpu: 6,
};

function sources( dir: string ): string[] {

	return readdirSync( dir, { withFileTypes: true } ).flatMap( ( entry ) => {

		const path = join( dir, entry.name );
		if ( entry.isDirectory() ) return sources( path );
		return entry.name.endsWith( '.ts' ) ? [ path ] : [];

	} );

}

/** The folder under src/ a file lives in ('.' for src/ itself, '..' for the GLSL in shaders/). */
function folderOf( file: string ): string {

	const rel = relative( SRC, file );
	if ( rel.startsWith( '..' ) ) return '..';
	const parts = rel.split( /[\\/]/ );
	return parts.length === 1 ? '.' : parts[ 0 ];

}

/** Every `import … from './x'` / `export … from './x'` / `import './x'` with a relative path. */
function relativeImports( file: string ): string[] {

	const text = readFileSync( file, 'utf8' );
	return [ ...text.matchAll( /(?:import|export)\s[^;]*?from\s+['"](\.[^'"]+)['"]|import\s+['"](\.[^'"]+)['"]/g ) ].map( ( m ) => m[ 1 ] ?? m[ 2 ] );

}

describe( 'the layers of src/', () => {

	const files = sources( SRC );

	it( 'knows the layer of every folder', () => {

		expect( files.length ).toBeGreaterThan( 10 );
		for ( const file of files ) expect( LAYER, relative( SRC, file ) ).toHaveProperty( [ folderOf( file ) ] );

	} );

	it( 'imports only go downwards (or stay in their folder)', () => {

		const upwards: string[] = [];
		let checked = 0;
		for ( const file of files ) {

			const from = folderOf( file );
			for ( const specifier of relativeImports( file ) ) {

				const to = folderOf( resolve( dirname( file ), specifier ) );
				checked ++;
				if ( to === '..' ) {

					// Only src/shaders/ reads the GLSL files of the top-level shaders/ folder.
					if ( from !== 'shaders' ) upwards.push( `${relative( SRC, file )} → ${specifier} (GLSL outside src/shaders/)` );
					continue;

				}

				if ( to !== from && ! ( LAYER[ to ] < LAYER[ from ] ) ) upwards.push( `${relative( SRC, file )} (${from}) → ${specifier} (${to})` );

			}

		}

		expect( checked ).toBeGreaterThan( 30 );
		expect( upwards ).toEqual( [] );

	} );

	it( 'would catch an upward import (the check itself can fail)', () => {

		expect( LAYER.probe < LAYER.material ).toBe( true );
		const from = folderOf( join( SRC, 'probe/LocalCubemap.ts' ) );
		const to = folderOf( resolve( join( SRC, 'probe' ), '../material/applyLocalCubemap.js' ) );
		expect( [ from, to ] ).toEqual( [ 'probe', 'material' ] );
		expect( LAYER[ to ] < LAYER[ from ] ).toBe( false );
		expect( relativeImports( join( SRC, 'index.ts' ) ) ).toContain( './probe/LocalCubemap.js' );

	} );

} );
