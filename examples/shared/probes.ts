// An example's probes from their baked files (public/probes/<example>/, written by `npm run bake`),
// with the loading screen saying how far along: each file is downloaded here (progress per file),
// then handed to LocalCubemap.load / LocalCubemapGroup.load from memory (decode, upload, PMREM).
import type { WebGLRenderer } from 'three';
import { LocalCubemap, LocalCubemapGroup, type ProgressiveCaptureOptions } from 'three-local-cubemap';
import { loadingScreen } from './loading.js';

/** What the start-up took, step by step, for the tests and the curious (window.__example.startup). */
export interface StartupStep { step: string; ms: number }
export const startupSteps: StartupStep[] = [];

/** Times a step (sync or async) into startupSteps. */
export async function timed<T>( step: string, run: () => T | Promise<T> ): Promise<T> {

	// User Timing, not performance.now(): the browser's own clock, which a test's frozen one leaves alone.
	const start = performance.mark( `${step} start` );
	const result = await run();
	startupSteps.push( { step, ms: performance.measure( step, start.name ).duration } );
	return result;

}

/** The URL of an example's baked file: public/ is the dev server's root, and the built site's (one level above each example). */
export function bakedUrl( example: string, file: string ): string {

	return `${import.meta.env.DEV ? '/' : '../'}probes/${example}/${file}`;

}

interface ProbeEntry { faces?: string[]; cube?: string }

/** The image files a probe entry names (six PNG faces or one KTX2 cube), as keys of the entry to rewrite. */
function imageFiles( entry: ProbeEntry ): Array<{ url: string; set: ( blobUrl: string ) => void }> {

	if ( entry.cube ) return [ { url: entry.cube, set: ( u ) => ( entry.cube = u ) } ];
	return ( entry.faces ?? [] ).map( ( url, i ) => ( { url, set: ( u ) => ( entry.faces![ i ] = u ) } ) );

}

async function fetchOk( url: string ): Promise<Response> {

	const response = await fetch( url );
	if ( ! response.ok ) throw new Error( `three-local-cubemap example: could not fetch the baked probe file ${url}: HTTP ${response.status}` );
	return response;

}

/**
 * Downloads a probe or group file and every image it names, the loading screen counting files and
 * bytes; returns a blob: URL of the same JSON with its images as blob: URLs (revoke() frees them).
 */
async function download( urls: string[] ): Promise<{ json: string[]; revoke: () => void }> {

	const screen = loadingScreen();
	const blobs: string[] = [];
	const files = await Promise.all( urls.map( async ( url ) => ( {
		url, json: await ( await fetchOk( url ) ).json() as ProbeEntry & { probes?: ProbeEntry[] },
	} ) ) );
	const images = files.flatMap( ( { url, json } ) => ( json.probes ?? [ json ] ).flatMap( imageFiles )
		.map( ( image ) => ( { ...image, base: url } ) ) );
	let done = 0, bytes = 0;
	screen.set( 'Downloading the baked probe files', 0, images.length, `0 of ${images.length} files` );
	await Promise.all( images.map( async ( image ) => {

		const blob = await ( await fetchOk( new URL( image.url, new URL( image.base, location.href ) ).href ) ).blob();
		const blobUrl = URL.createObjectURL( blob );
		blobs.push( blobUrl );
		image.set( blobUrl );
		done ++;
		bytes += blob.size;
		screen.set( 'Downloading the baked probe files', done, images.length, `${done} of ${images.length} files, ${( bytes / 1024 ).toFixed( 0 )} kB` );

	} ) );
	const json = files.map( ( { json } ) => {

		const url = URL.createObjectURL( new Blob( [ JSON.stringify( json ) ], { type: 'application/json' } ) );
		blobs.push( url );
		return url;

	} );
	return { json, revoke: () => blobs.forEach( ( url ) => URL.revokeObjectURL( url ) ) };

}

/** The PMREM and decode step: painted first (it blocks), timed. */
async function fromMemory<T>( what: string, load: () => Promise<T> ): Promise<T> {

	await loadingScreen().step( `Decoding ${what} and building the PMREM`, 1, 1, 'the roughness lookup of the reflections' );
	return timed( 'decode, upload and PMREM', load );

}

/** An example's baked probes (probe.json files under its folder), loaded with the renderer (their PMREMs made). */
export async function loadBakedProbes( example: string, names: string[], renderer: WebGLRenderer ): Promise<LocalCubemap[]> {

	const files = await timed( 'download', () => download( names.map( ( name ) => bakedUrl( example, `${name}/probe.json` ) ) ) );
	try {

		return await fromMemory( names.length > 1 ? `${names.length} cubes` : 'the cube',
			() => Promise.all( files.json.map( ( url ) => LocalCubemap.load( url, { renderer } ) ) ) );

	} finally {

		files.revoke();

	}

}

/** An example's baked group (its group.json), loaded with the renderer. */
export async function loadBakedGroup( example: string, renderer: WebGLRenderer ): Promise<LocalCubemapGroup> {

	const files = await timed( 'download', () => download( [ bakedUrl( example, 'group/group.json' ) ] ) );
	try {

		return await fromMemory( 'the cubes', () => LocalCubemapGroup.load( files.json[ 0 ], { renderer } ) );

	} finally {

		files.revoke();

	}

}

/** One live capture for captureProbes(): a probe's or group's captureAsync() with the options given. */
export interface LiveCapture { name: string; capture: ( options: ProgressiveCaptureOptions ) => Promise<unknown> }

/**
 * Captures probes live one after another with captureAsync(): a task per face and step, so the
 * page stays responsive and the loading screen follows each step.
 */
export async function captureProbes( captures: LiveCapture[] ): Promise<void> {

	const screen = loadingScreen();
	for ( let i = 0; i < captures.length; i ++ ) {

		const label = `Capturing ${captures[ i ].name} (${i + 1} of ${captures.length})`;
		// Not waiting for a paint: a captureAsync() started now keeps the uncaptured warning of materials bound before quiet.
		screen.set( label, i, captures.length, 'compiling the capture shaders' );
		const onProgress = ( fraction: number, step: string ): void => screen.set( label, i + fraction, captures.length, step );
		await timed( `capture ${captures[ i ].name}`, () => captures[ i ].capture( { onProgress } ) );

	}

}
