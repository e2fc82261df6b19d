// `npm run bench`: the benchmark, driven by Playwright over the same headless Chromium as the tests.
import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from '../browser/support/chromium.js';

const PORT = Number( process.env.BENCH_PORT ?? 5299 );

export default defineConfig( {
	testDir: '.',
	testMatch: [ 'bench.spec.ts', 'multiview.spec.ts' ],
	workers: 1,
	timeout: 60 * 60_000,
	reporter: [[ 'list' ]],
	outputDir: '../../test-results/bench',
	use: {
		baseURL: `http://127.0.0.1:${PORT}`,
		browserName: 'chromium',
		launchOptions: { executablePath: findChromium(), args: CHROMIUM_ARGS },
	},
	webServer: {
		command: `TEST_SERVER=1 npx vite --config vite.examples.config.ts --port ${PORT} --strictPort --bypass-lock`,
		cwd: '../..',
		url: `http://127.0.0.1:${PORT}/tests/bench/bench.html`,
		reuseExistingServer: false,
		timeout: 60_000,
		stdout: 'ignore',
		stderr: 'pipe',
	},
} );
