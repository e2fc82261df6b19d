import { resolve } from 'node:path';
import { defineConfig } from 'vitest/config';

export default defineConfig( {
	resolve: {
		alias: [
			{ find: /^three-local-cubemap\/shaders$/, replacement: resolve( import.meta.dirname, 'src/shaders/index.ts' ) },
			{ find: /^three-local-cubemap$/, replacement: resolve( import.meta.dirname, 'src/index.ts' ) },
		],
	},
	test: {
		include: [ 'tests/unit/**/*.test.ts' ],
		environment: 'node',
		testTimeout: 180_000,
	},
} );
