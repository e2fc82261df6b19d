// `npm run bake`: bakes the examples' probes to files (public/probes/<example>/) and measures
// capture against load, driven by Playwright over the same headless Chromium as the tests.
import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from '../../tests/browser/support/chromium.js';

const PORT = Number( process.env.BAKE_PORT ?? 5298 );

export default defineConfig( {
	testDir: '.',
	testMatch: 'bake.spec.ts',
	workers: 1,
	timeout: 30 * 60_000,
	reporter: [[ 'list' ]],
	outputDir: '../../test-results/bake',
	use: {
		baseURL: `http://127.0.0.1:${PORT}`,
		browserName: 'chromium',
		viewport: { width: 640, height: 480 },
		launchOptions: { executablePath: findChromium(), args: CHROMIUM_ARGS },
	},
	webServer: {
		command: `TEST_SERVER=1 npx vite --config vite.examples.config.ts --port ${PORT} --strictPort --bypass-lock`,
		cwd: '../..',
		url: `http://127.0.0.1:${PORT}/examples/`,
		reuseExistingServer: false,
		timeout: 60_000,
		stdout: 'ignore',
		stderr: 'pipe',
	},
} );
