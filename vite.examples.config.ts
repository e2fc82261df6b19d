// Serves examples/ and the browser-test pages from the repository root, with the package
// name pointing at the sources so edits show up at once.
import { resolve } from 'node:path';
import { defineConfig } from 'vite';

export default defineConfig( {
	root: import.meta.dirname,
	publicDir: 'public',
	resolve: {
		alias: [
			{ find: /^three-local-cubemap\/shaders$/, replacement: resolve( import.meta.dirname, 'src/shaders/index.ts' ) },
			{ find: /^three-local-cubemap$/, replacement: resolve( import.meta.dirname, 'src/index.ts' ) },
		],
	},
	// The test server (TEST_SERVER=1) neither watches nor reloads: an edit elsewhere in the tree
	// must not navigate a page in the middle of a test.
	server: process.env.TEST_SERVER === '1'
		? { host: '127.0.0.1', hmr: false, watch: { ignored: [ '**/*' ] } }
		: { host: '127.0.0.1', port: 5173 },
	optimizeDeps: { include: [ 'three', 'lil-gui', 'iwer' ] },
} );
