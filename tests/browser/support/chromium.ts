// Which Chromium the browser tests drive: $CHROMIUM_PATH, else Debian's, else Playwright's own.
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

export function findChromium(): string {

	const fromEnv = process.env.CHROMIUM_PATH;
	if ( fromEnv ) {

		if ( ! existsSync( fromEnv ) ) throw new Error( `CHROMIUM_PATH is set to ${fromEnv}, which does not exist` );
		return fromEnv;

	}

	if ( existsSync( '/usr/bin/chromium' ) ) return '/usr/bin/chromium';

	let bundled = '';
	try {

		bundled = chromium.executablePath();

	} catch {

		// Playwright throws when it has no browser of its own.

	}

	if ( bundled && existsSync( bundled ) ) return bundled;
	throw new Error( 'No Chromium found: set CHROMIUM_PATH, or install Debian\'s (apt-get install -y chromium), or run npx playwright ' +
		'install chromium' );

}

/** SwiftShader WebGL2 headless, and no background traffic on a closed network. */
export const CHROMIUM_ARGS = [
	'--use-angle=swiftshader',
	'--enable-unsafe-swiftshader',
	'--ignore-gpu-blocklist',
	'--no-sandbox',
	'--disable-background-networking',
	'--disable-component-update',
	'--disable-sync',
	'--no-first-run',
];
