// Console warnings a user of the examples would be puzzled by: those of three.js ("THREE.…") and
// of this package. (Chromium's own, such as SwiftShader's GPU-stall notes, are not ours to fix.)
import type { Page } from '@playwright/test';

const LIBRARY_WARNING = /THREE\.|three-local-cubemap/;

/** Collects, from now on, every console warning of three.js or three-local-cubemap on the page. */
export function watchLibraryWarnings( page: Page ): string[] {

	const warnings: string[] = [];
	page.on( 'console', ( message ) => {

		if ( message.type() === 'warning' && LIBRARY_WARNING.test( message.text() ) ) warnings.push( message.text() );

	} );
	return warnings;

}

/**
 * R3F 9's clock is three's THREE.Clock, which three r187 deprecates with a warning at every
 * <Canvas>: not the package's, and not one a React page can avoid.
 */
export const R3F_CLOCK_WARNING = 'THREE.Clock: This module has been deprecated. Please use THREE.Timer instead.';

/** The warnings of a page with a <Canvas>, R3F's clock deprecation left out. */
export function withoutR3FClock( warnings: string[] ): string[] {

	return warnings.filter( ( warning ) => warning !== R3F_CLOCK_WARNING );

}
