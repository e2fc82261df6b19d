// Library build: dist/three-local-cubemap.js, dist/shaders.js, dist/webgpu.js and their declarations
// (dist/index.d.ts, dist/webgl/shaders/index.d.ts, dist/webgpu/index.d.ts). Code both entries use lands
// in shared chunks; three, three/webgpu and three/tsl stay external (peer).
import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import dts from 'vite-plugin-dts';

export default defineConfig( {
	build: {
		lib: {
			entry: {
				'three-local-cubemap': resolve( import.meta.dirname, 'src/index.ts' ),
				shaders: resolve( import.meta.dirname, 'src/webgl/shaders/index.ts' ),
				webgpu: resolve( import.meta.dirname, 'src/webgpu/index.ts' ),
			},
			formats: [ 'es' ],
		},
		outDir: 'dist',
		emptyOutDir: true,
		sourcemap: true,
		minify: false,
		rollupOptions: {
			external: ( id ) => id === 'three' || id.startsWith( 'three/' ),
		},
	},
	plugins: [ dts( { tsconfigPath: './tsconfig.build.json', entryRoot: 'src' } ) ],
} );
