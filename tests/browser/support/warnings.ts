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
