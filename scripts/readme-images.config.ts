// `npm run readme-images`: the README's screenshots of the examples, rendered by the examples' own
// test mode (?test: fixed frames, no randomness) over the same headless Chromium as the tests.
import { defineConfig, type PlaywrightTestConfig } from '@playwright/test';
import base from '../playwright.config.js';

export default defineConfig( {
	...base,
	testDir: '.',
	testMatch: 'readme-images.spec.ts',
	workers: 1,
	timeout: 600_000,
	outputDir: '../test-results/readme-images',
	webServer: { ...( base.webServer as Exclude<PlaywrightTestConfig[ 'webServer' ], unknown[] | undefined> ), cwd: '..' },
} );
