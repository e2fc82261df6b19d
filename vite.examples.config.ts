// `npm start`: serves examples/ and the browser-test pages from the repository root, with the
// package name pointing at the sources so edits show up at once; the root URL Vite prints
// redirects to the examples index. `npm run build:examples`: the examples as a static site in
// dist-examples/ (the index at its root, relative paths, so it works from any sub-path).
import { readdirSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { THREE_PACKAGE, threeAliases } from './three-versions.config.js';

const ROOT = import.meta.dirname;
const EXAMPLES = resolve( ROOT, 'examples' );

/** Every page of the site: the index and each examples/<name>/index.html. */
function examplePages(): Record<string, string> {

	const pages: Record<string, string> = { index: resolve( EXAMPLES, 'index.html' ) };
	for ( const entry of readdirSync( EXAMPLES, { withFileTypes: true } ) ) {

		const page = resolve( EXAMPLES, entry.name, 'index.html' );
		if ( entry.isDirectory() && existsSync( page ) ) pages[ entry.name ] = page;

	}

	return pages;

}

/** The dev server's root URL (the one Vite prints) goes to the examples index. */
const rootToExamples: Plugin = {
	name: 'three-local-cubemap:root-to-examples',
	configureServer( server ) {

		server.middlewares.use( ( request, response, next ) => {

			if ( request.url !== '/' && request.url !== '/index.html' ) return next();
			response.statusCode = 302;
			response.setHeader( 'Location', '/examples/' );
			response.end();

		} );

	},
};

export default defineConfig( ( { command } ) => ( {
	// The built site's root is examples/ (its index at the top); the dev server's is the
	// repository, so the browser-test pages under tests/ are served too.
	root: command === 'build' ? EXAMPLES : ROOT,
	base: command === 'build' ? './' : '/',
	publicDir: resolve( ROOT, 'public' ),
	// One dependency cache per three.js release: the matrix's servers may run side by side.
	cacheDir: resolve( ROOT, 'node_modules/.vite', THREE_PACKAGE ),
	resolve: {
		alias: [
			{ find: /^three-local-cubemap\/shaders$/, replacement: resolve( ROOT, 'src/webgl/shaders/index.ts' ) },
			{ find: /^three-local-cubemap\/webgpu$/, replacement: resolve( ROOT, 'src/webgpu/index.ts' ) },
			{ find: /^three-local-cubemap\/react$/, replacement: resolve( ROOT, 'src/react/index.ts' ) },
			{ find: /^three-local-cubemap$/, replacement: resolve( ROOT, 'src/index.ts' ) },
			...threeAliases(),
		],
	},
	plugins: [ rootToExamples ],
	// The test server (TEST_SERVER=1) neither watches nor reloads: an edit elsewhere in the tree
	// must not navigate a page in the middle of a test.
	server: process.env.TEST_SERVER === '1'
		? { host: '127.0.0.1', hmr: false, watch: { ignored: [ '**/*' ] } }
		: { host: '127.0.0.1', port: 5173 },
	// three/webgpu and three/tsl too: found late, a fresh server would answer their first import 504 "Outdated Optimize Dep" (no HMR to reload
	// the page in tests).
	// React's too (the React entry's pages), for the same reason.
	optimizeDeps: {
		include: [
			THREE_PACKAGE, `${THREE_PACKAGE}/webgpu`, `${THREE_PACKAGE}/tsl`, 'lil-gui', 'iwer',
			'react', 'react/jsx-runtime', 'react/jsx-dev-runtime', 'react-dom/client', '@react-three/fiber', '@react-three/xr',
		],
	},
	build: {
		outDir: process.env.EXAMPLES_OUT_DIR ? resolve( process.env.EXAMPLES_OUT_DIR ) : resolve( ROOT, 'dist-examples' ),
		emptyOutDir: true,
		rollupOptions: { input: examplePages() },
		chunkSizeWarningLimit: 1000, // three.js itself is about 570 kB
	},
} ) );
