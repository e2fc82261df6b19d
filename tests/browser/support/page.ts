// Opening a page for a test: frozen time and randomness, and every console error collected.
import type { Page } from '@playwright/test';

export interface PageProblems {
	errors: string[];
}

/** Seeded Math.random and a clock that does not move, installed before any page script runs. */
const FREEZE = `
	(() => {
		let seed = 0x2545f491;
		Math.random = () => {
			seed |= 0; seed = ( seed + 0x6d2b79f5 ) | 0;
			let t = Math.imul( seed ^ ( seed >>> 15 ), 1 | seed );
			t = ( t + Math.imul( t ^ ( t >>> 7 ), 61 | t ) ) ^ t;
			return ( ( t ^ ( t >>> 14 ) ) >>> 0 ) / 4294967296;
		};
		const epoch = 1767225600000;
		Date.now = () => epoch;
		const frozen = performance.now();
		performance.now = () => frozen;
	})();
`;

export async function watchPage( page: Page ): Promise<PageProblems> {

	const problems: PageProblems = { errors: [] };
	page.on( 'console', ( message ) => {

		if ( message.type() === 'error' ) problems.errors.push( message.text() );

	} );
	page.on( 'pageerror', ( error ) => problems.errors.push( `uncaught: ${error.message}` ) );
	await page.addInitScript( FREEZE );
	return problems;

}

/** Opens an example in test mode and waits (up to `timeout` ms) until it has rendered its frames. */
export async function openExample( page: Page, name: string, query = '', timeout = 90_000 ): Promise<PageProblems> {

	const problems = await watchPage( page );
	await page.goto( `/examples/${name}/?test${query ? '&' + query : ''}`, { timeout } );
	await page.waitForFunction( () => window.__exampleReady === true || document.querySelector( '.fatal' ) !== null, null, { timeout } );
	return problems;

}
