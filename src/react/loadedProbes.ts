import type { WebGLRenderer } from 'three';
import { LocalCubemap } from '../index.js';

/**
 * Baked probes loaded for `<LocalCubemap files>`, one load per renderer and URL, shared by the
 * components that show it (React's `use()` needs the same promise on every render). A probe
 * no component claims any more is disposed a microtask later, unless one claims it again first:
 * StrictMode's unmount and mount of the same commit keep it.
 */
interface Entry {
	promise: Promise<LocalCubemap>;
	probe: LocalCubemap | null;
	claims: number;
}

const loads = new WeakMap<WebGLRenderer, Map<string, Entry>>();

function entriesOf( renderer: WebGLRenderer ): Map<string, Entry> {

	let entries = loads.get( renderer );
	if ( ! entries ) loads.set( renderer, entries = new Map() );
	return entries;

}

/** The load of `url` for `renderer` (started on the first call). */
export function loadProbe( renderer: WebGLRenderer, url: string ): Promise<LocalCubemap> {

	const entries = entriesOf( renderer );
	let entry = entries.get( url );
	if ( ! entry ) {

		const started: Entry = { promise: LocalCubemap.load( url, { renderer } ), probe: null, claims: 0 };
		started.promise.then( ( probe ) => {

			started.probe = probe;

		}, () => {

			// A failed load is tried again by the next render that asks (the error reaches the boundary once).
			if ( entries.get( url ) === started ) entries.delete( url );

		} );
		entries.set( url, entry = started );

	}

	return entry.promise;

}

/** A component shows the loaded probe; returns the release, for its cleanup. */
export function claimProbe( renderer: WebGLRenderer, url: string ): () => void {

	const entries = entriesOf( renderer );
	const entry = entries.get( url );
	if ( ! entry ) return () => {};

	entry.claims ++;
	return () => {

		entry.claims --;
		queueMicrotask( () => {

			if ( entry.claims > 0 || entries.get( url ) !== entry ) return;
			entries.delete( url );
			entry.probe?.dispose();

		} );

	};

}
