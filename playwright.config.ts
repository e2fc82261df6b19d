import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './tests/browser/support/chromium.js';

const PORT = Number( process.env.TEST_PORT ?? 5199 );

export default defineConfig( {
	testDir: 'tests/browser',
	testMatch: '**/*.spec.ts',
	fullyParallel: false,
	workers: 2,
	retries: 0,
	timeout: 120_000,
	expect: { timeout: 30_000 },
	reporter: [[ 'list' ]],
	outputDir: 'test-results',
	use: {
		baseURL: `http://127.0.0.1:${PORT}`,
		browserName: 'chromium',
		viewport: { width: 640, height: 480 },
		deviceScaleFactor: 1,
		launchOptions: { executablePath: findChromium(), args: CHROMIUM_ARGS },
	},
	webServer: {
		command: `TEST_SERVER=1 npx vite --config vite.examples.config.ts --port ${PORT} --strictPort --bypass-lock`,
		url: `http://127.0.0.1:${PORT}/examples/`,
		// A reused server could serve another three.js release: the matrix's legs start their own.
		reuseExistingServer: ! process.env.CI && ! process.env.THREE_VERSION,
		timeout: 60_000,
		stdout: 'ignore',
		stderr: 'pipe',
	},
} );
