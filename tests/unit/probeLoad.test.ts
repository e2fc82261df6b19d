import { afterEach, describe, expect, it, vi } from 'vitest';
import { LocalCubemap, LocalCubemapGroup } from 'three-local-cubemap';
import { LocalCubemapError } from '../../src/core/errors.js';

const INDEX_HTML = '<!doctype html>\n<html lang="en"><head><title>app</title></head><body></body></html>';

/** What Vite's dev and preview servers answer for a file they do not have: index.html, status 200. */
function serve( body: string, type: string | null ): void {

	vi.stubGlobal( 'fetch', async () => new Response( body, { status: 200, headers: type ? { 'content-type': type } : {} } ) );

}

async function rejection( load: () => Promise<unknown> ): Promise<LocalCubemapError> {

	const error = await load().then( () => null, ( e: unknown ) => e );
	expect( error ).toBeInstanceOf( LocalCubemapError );
	return error as LocalCubemapError;

}

const URL = 'http://localhost:5173/probes/missing.json';
const LOADS = [
	[ 'LocalCubemap.load', () => LocalCubemap.load( URL ) ],
	[ 'LocalCubemapGroup.load', () => LocalCubemapGroup.load( URL ) ],
] as const;

describe( 'load() of a path the server answers with an HTML page', () => {

	afterEach( () => vi.unstubAllGlobals() );

	for ( const [ name, load ] of LOADS ) {

		it( `${name} says an HTML page came back and the path is likely wrong (text/html)`, async () => {

			serve( INDEX_HTML, 'text/html; charset=utf-8' );
			const error = await rejection( load );
			expect( error.message ).toBe( `three-local-cubemap: ${name}(${URL}): the probe file ${URL} came back as an HTML page, not the ` +
				'file: the path is likely wrong (a dev server such as Vite\'s answers a missing file with index.html); check that the files ' +
				'toFiles() wrote are served at that URL (in Vite, under public/)' );

		} );

		it( `${name} tells an HTML page without its content type by its first characters`, async () => {

			serve( `  ${INDEX_HTML}`, null );
			expect( ( await rejection( load ) ).reason ).toMatch( /^the probe file .* came back as an HTML page, not the file: the path is likely wrong/ );

		} );

		it( `${name}: a file that is neither JSON nor HTML still reads "is not JSON" (the control)`, async () => {

			serve( 'PNG\u0000garbage', 'application/octet-stream' );
			expect( ( await rejection( load ) ).reason ).toMatch( /is not JSON; a probe file is the \.json a bake wrote/ );

		} );

	}

} );
