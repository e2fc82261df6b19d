// The layers of src/ (docs/architecture.md): a renderer-agnostic core under two front-ends that never
// import each other, and inside each, imports that only go downwards. The same rules are checked on
// the built bundles (package.test.ts).
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const SRC = resolve( import.meta.dirname, '../../src' );

/** What each part of src/ may import: itself (by its layers) and the parts named here. */
const MAY_IMPORT: Record<string, readonly string[]> = {
	core: [],
	webgl: [ 'core' ],
	webgpu: [ 'core' ],
	// The React entry wraps the main entry (WebGLRenderer): never the WebGPU front-end.
	react: [ 'core', 'entry' ],
	entry: [ 'core', 'webgl' ],
};

/** Inside a part, lower numbers lie below; a folder imports its own files and lower folders only. */
const LAYER: Record<string, Record<string, number>> = {
	core: { '.': - 1, utils: 0, math: 1, files: 1, probe: 2, material: 3, xr: 3, helpers: 4, gltf: 4 },
	webgl: { utils: 0, shaders: 1, probe: 2, material: 3, xr: 4, gltf: 5, '.': 6 },
	// The WebGPU front-end is one layer: its folders are views of one renderer's binding.
	webgpu: { '*': 0 },
	react: { '*': 0 },
	entry: { '.': 0 },
};

/** Classes of three only WebGLRenderer uses: the core imports none (not even as a type), nor does the WebGPU front-end. */
const WEBGL_ONLY = /\b(WebGLRenderer|WebGLRenderTarget|WebGLCubeRenderTarget|WebGL3DRenderTarget|WebGLArrayRenderTarget|PMREMGenerator|ShaderChunk|ShaderLib|UniformsLib|ShaderMaterial|RawShaderMaterial)\b/;
const WEBGPU_ONLY = /from\s+['"]three\/(webgpu|tsl)['"]/;
/** The packages the React entry may import (besides three); no other part imports any of them. */
const REACT_PACKAGES = [ 'react', 'react/jsx-runtime', '@react-three/fiber', '@react-three/xr' ];
const REACT_PACKAGE = /^(react|react-dom|@react-three)(\/|$)/;

/** Every bare module a file imports (`from 'x'`, `import 'x'`). */
function bareImports( text: string ): string[] {

	return [ ...text.matchAll( /(?:import|export)\s[^;]*?from\s+['"]([^'".][^'"]*)['"]|import\s+['"]([^'".][^'"]*)['"]/g ) ].map( ( m ) => m[ 1 ] ?? m[ 2 ] );

}

function sources( dir: string ): string[] {

	return readdirSync( dir, { withFileTypes: true } ).flatMap( ( entry ) => {

		const path = join( dir, entry.name );
		if ( entry.isDirectory() ) return sources( path );
		return /\.tsx?$/.test( entry.name ) ? [ path ] : [];

	} );

}

interface Place { part: string; folder: string }

/** Which part of src/ a file is in, and its folder there ('..' for the GLSL in shaders/). */
export function placeOf( file: string ): Place {

	const rel = relative( SRC, file ).split( /[\\/]/ );
	if ( rel[ 0 ] === '..' ) return { part: '..', folder: '..' };
	if ( rel.length === 1 ) return { part: 'entry', folder: '.' };
	if ( rel[ 0 ] === 'webgpu' && rel.length === 2 && rel[ 1 ] === 'index.ts' ) return { part: 'webgpu-entry', folder: '.' };
	return { part: rel[ 0 ], folder: rel.length === 2 ? '.' : rel[ 1 ] };

}

/** Every `import … from './x'` / `export … from './x'` / `import './x'` with a relative path. */
function relativeImports( text: string ): string[] {

	return [ ...text.matchAll( /(?:import|export)\s[^;]*?from\s+['"](\.[^'"]+)['"]|import\s+['"](\.[^'"]+)['"]/g ) ].map( ( m ) => m[ 1 ]
		?? m[ 2 ] );

}

function layerOf( place: Place ): number {

	const layers = LAYER[ place.part === 'webgpu-entry' ? 'webgpu' : place.part ];
	return layers[ place.folder ] ?? layers[ '*' ];

}

/** Why `from` may not import `to`, or null when it may. */
export function violation( from: Place, to: Place ): string | null {

	if ( to.part === '..' ) return from.part === 'webgl' && from.folder === 'shaders' ? null : 'GLSL outside src/webgl/shaders/';
	const fromPart = from.part === 'webgpu-entry' ? 'webgpu' : from.part;
	const toPart = to.part === 'webgpu-entry' ? ( fromPart === 'webgpu' ? 'webgpu' : 'webgpu-entry' ) : to.part;
	if ( toPart !== fromPart ) return MAY_IMPORT[ fromPart ]?.includes( toPart ) ? null : `${fromPart} may not import ${toPart}`;
	if ( from.folder === to.folder || LAYER[ fromPart ][ '*' ] !== undefined ) return null;
	return layerOf( to ) < layerOf( from ) ? null : `${fromPart}/${from.folder} may not import ${toPart}/${to.folder} (upwards)`;

}

/** Everything wrong with one file's imports. */
export function problems( file: string, text: string ): string[] {

	const from = placeOf( file );
	const found: string[] = [];
	for ( const specifier of relativeImports( text ) ) {

		const why = violation( from, placeOf( resolve( dirname( file ), specifier ) ) );
		if ( why ) found.push( `${relative( SRC, file )} → ${specifier}: ${why}` );

	}

	const fromThree = [ ...text.matchAll( /import\s+(?:type\s+)?\{([^}]*)\}\s*from\s*['"]three['"]/g ) ].map( ( m ) => m[ 1 ] ).join( ',' );
	const webglClass = WEBGL_ONLY.exec( fromThree )?.[ 0 ];
	if ( ( from.part === 'core' || from.part.startsWith( 'webgpu' ) )
		&& webglClass ) found.push( `${relative( SRC, file )} imports a WebGL-only class (${webglClass})` );
	if ( ( from.part === 'core' || from.part === 'webgl' || from.part === 'entry' || from.part === 'react' )
		&& WEBGPU_ONLY.test( text ) ) found.push( `${relative( SRC, file )} imports three/webgpu or three/tsl` );
	for ( const module of bareImports( text ) ) {

		const allowed = from.part === 'react' ? module === 'three' || REACT_PACKAGES.includes( module ) : ! REACT_PACKAGE.test( module );
		if ( ! allowed ) found.push( `${relative( SRC, file )} imports ${module}${from.part === 'react' ? '' : ' (React is the react entry\'s only)'}` );

	}

	return found;

}

describe( 'the layers of src/', () => {

	const files = sources( SRC );

	it( 'knows the part and layer of every file', () => {

		expect( files.length ).toBeGreaterThan( 40 );
		for ( const file of files ) {

			const place = placeOf( file );
			expect( MAY_IMPORT, relative( SRC, file ) ).toHaveProperty( [ place.part === 'webgpu-entry' ? 'webgpu' : place.part ] );
			expect( layerOf( place ), relative( SRC, file ) ).toBeTypeOf( 'number' );

		}

	} );

	it( 'the core imports no front-end, the front-ends never each other, imports go downwards', () => {

		const found = files.flatMap( ( file ) => problems( file, readFileSync( file, 'utf8' ) ) );
		expect( found ).toEqual( [] );

	} );

	it( 'would catch each kind of violation (the check itself can fail)', () => {

		const at = ( path: string ) => join( SRC, path );
		// The WebGPU front-end reaching into the WebGL one, and the other way round.
		expect( problems( at( 'webgpu/LocalCubemap.ts' ), 'import { x } from \'../webgl/probe/capture.js\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'webgl/probe/LocalCubemap.ts' ), 'import { x } from \'../../webgpu/capture.js\';' ) ).toHaveLength( 1 );
		// The core importing a front-end, a WebGL-only class, three/webgpu.
		expect( problems( at( 'core/probe/probeGroup.ts' ), 'import type { X } from \'../../webgl/probe/LocalCubemap.js\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'core/probe/probeGroup.ts' ), 'import { PMREMGenerator } from \'three\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'core/probe/probeGroup.ts' ), 'import { uniform } from \'three/tsl\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'webgpu/capture.ts' ), 'import { WebGLCubeRenderTarget } from \'three\';' ) ).toHaveLength( 1 );
		// Upwards inside a part; GLSL read outside the shader registry; the main entry reaching the WebGPU one.
		expect( problems( at( 'core/math/boxIntersection.ts' ), 'import { x } from \'../probe/probeGroup.js\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'webgl/probe/capture.ts' ), 'import { x } from \'../material/applyLocalCubemap.js\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'webgl/probe/capture.ts' ), 'import x from \'../../../shaders/a.glsl?raw\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'index.ts' ), 'export * from \'./webgpu/index.js\';' ) ).toHaveLength( 1 );
		// The React entry reaching the WebGPU front-end or another package; React outside the React entry.
		expect( problems( at( 'react/LocalCubemap.tsx' ), 'import { LocalCubemap } from \'../webgpu/index.js\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'react/LocalCubemap.tsx' ), 'import { x } from \'../webgpu/capture.js\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'react/LocalCubemap.tsx' ), 'import { uniform } from \'three/tsl\';' ) ).toHaveLength( 2 ); // three/tsl, and not a package it may import
		expect( problems( at( 'react/LocalCubemap.tsx' ), 'import { suspend } from \'suspend-react\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'webgl/probe/LocalCubemap.ts' ), 'import { useState } from \'react\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'core/probe/probeGroup.ts' ), 'import { useFrame } from \'@react-three/fiber\';' ) ).toHaveLength( 1 );
		expect( problems( at( 'index.ts' ), 'export * from \'./react/index.js\';' ) ).toHaveLength( 1 );
		// What is allowed stays allowed (a comment naming a class is no import).
		expect( problems( at( 'webgpu/capture.ts' ), 'import { PMREMGenerator } from \'three/webgpu\'; // not WebGLRenderer\'s' ) ).toEqual( [] );
		expect( problems( at( 'webgl/shaders/index.ts' ), 'import x from \'../../../shaders/a.glsl?raw\';' ) ).toEqual( [] );
		expect( problems( at( 'react/LocalCubemap.tsx' ), [
			'import { useState } from \'react\';', 'import { useFrame } from \'@react-three/fiber\';', 'import { Box3 } from \'three\';',
			'import { LocalCubemap } from \'../index.js\';', 'import { fail } from \'../core/utils/validation.js\';',
		].join( '\n' ) ) ).toEqual( [] );

	} );

} );
