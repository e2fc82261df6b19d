import { resolve } from 'node:path';
import { defineConfig } from 'vitest/config';
import { threeAliases } from './three-versions.config.js';

export default defineConfig( {
	resolve: {
		alias: [
			{ find: /^three-local-cubemap\/shaders$/, replacement: resolve( import.meta.dirname, 'src/webgl/shaders/index.ts' ) },
			{ find: /^three-local-cubemap\/webgpu$/, replacement: resolve( import.meta.dirname, 'src/webgpu/index.ts' ) },
			{ find: /^three-local-cubemap\/react$/, replacement: resolve( import.meta.dirname, 'src/react/index.ts' ) },
			{ find: /^three-local-cubemap$/, replacement: resolve( import.meta.dirname, 'src/index.ts' ) },
			...threeAliases(),
		],
	},
	test: {
		include: [ 'tests/unit/**/*.test.ts' ],
		environment: 'node',
		testTimeout: 180_000,
	},
} );
