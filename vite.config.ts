// Library build: dist/three-local-cubemap.js, dist/shaders.js, dist/webgpu.js, dist/react.js and their
// declarations (dist/index.d.ts, dist/webgl/shaders/index.d.ts, dist/webgpu/index.d.ts,
// dist/react/index.d.ts). Code two entries use lands in shared chunks; three (three/webgpu,
// three/tsl), react and @react-three/* stay external (peers).
//
// - No publicDir: public/ is the examples' (probes, icons, manifest), not the library's.
// - No source maps: the output is not minified and keeps the doc comments, so it reads as the
//   source does; maps would double the package to point at sources it does not ship.
// - The GLSL chunks go in without comments or indentation (scripts/compactGLSL.mjs); the
//   commented files ship in shaders/.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import dts from 'vite-plugin-dts';
import { compactGLSL } from './scripts/compactGLSL.mjs';

/** `import text from './x.glsl?raw'` as the compacted text. */
function compactGLSLImports(): Plugin {

	return {
		name: 'compact-glsl',
		enforce: 'pre',
		load( id ) {

			const [ file, query ] = id.split( '?' );
			if ( query !== 'raw' || ! file.endsWith( '.glsl' ) ) return null;
			return `export default ${JSON.stringify( compactGLSL( readFileSync( file, 'utf8' ) ) )};`;

		},
	};

}

/** The peers, left to the consumer's install: three, and React's for the react entry. */
const PEERS = [ 'three', 'react', 'react-dom', '@react-three/fiber', '@react-three/xr' ];

export default defineConfig( {
	publicDir: false,
	// The React entry's JSX as the automatic runtime's production calls (react/jsx-runtime), whatever
	// NODE_ENV the build runs under (a test runner's 'test' would pick react/jsx-dev-runtime).
	oxc: { jsx: { runtime: 'automatic', development: false } },
	build: {
		lib: {
			entry: {
				'three-local-cubemap': resolve( import.meta.dirname, 'src/index.ts' ),
				shaders: resolve( import.meta.dirname, 'src/webgl/shaders/index.ts' ),
				webgpu: resolve( import.meta.dirname, 'src/webgpu/index.ts' ),
				react: resolve( import.meta.dirname, 'src/react/index.ts' ),
			},
			formats: [ 'es' ],
		},
		outDir: 'dist',
		emptyOutDir: true,
		sourcemap: false,
		minify: false,
		rollupOptions: {
			external: ( id ) => PEERS.some( ( peer ) => id === peer || id.startsWith( `${peer}/` ) ),
			// Shared and lazily imported code apart from the entries (the package test lists dist/ by it).
			output: { chunkFileNames: 'chunks/[name]-[hash].js' },
		},
	},
	plugins: [ compactGLSLImports(), dts( { tsconfigPath: './tsconfig.build.json', entryRoot: 'src' } ) ],
} );
