// Start-up measured in the page: the time to the first frame drawn to the canvas (the first draw
// call into the default framebuffer, whatever the example's code path) and the main thread's long
// tasks (Long Tasks API, buffered from the navigation on). Installed before any page script, with
// the real clock (the tests freeze performance.now for the examples' animation).
import type { Page } from '@playwright/test';

export interface StartupMeasure {
	/** ms from navigation to the first draw into the canvas; null if none yet. */
	firstFrameMs: number | null;
	/** The Long Tasks API observed (false: the browser has no 'longtask' entries). */
	observed: boolean;
	/** Every long task (≥ 50 ms) so far: start (ms from navigation) and duration. */
	longTasks: Array<{ start: number; duration: number }>;
	/** When the loading screen was attached, and the animation frame after it (ms from navigation). */
	loadingShownMs: number | null;
	loadingPaintedMs: number | null;
}

declare global {
	interface Window {
		__startup?: StartupMeasure;
	}
}

const MEASURE = `
	(() => {
		const now = performance.now.bind( performance );
		const startup = window.__startup = { firstFrameMs: null, observed: false, longTasks: [], loadingShownMs: null, loadingPaintedMs: null };
		try {
			new PerformanceObserver( ( list ) => {
				for ( const e of list.getEntries() ) startup.longTasks.push( { start: e.startTime, duration: e.duration } );
			} ).observe( { type: 'longtask', buffered: true } );
			startup.observed = PerformanceObserver.supportedEntryTypes.includes( 'longtask' );
		} catch ( error ) {
			startup.observed = false;
		}
		// When the loading screen was attached, and the next animation frame after it (it was painted by then).
		new MutationObserver( ( records, observer ) => {
			if ( ! records.some( ( r ) => [ ...r.addedNodes ].some( ( n ) => n.classList?.contains( 'loading' ) ) ) ) return;
			observer.disconnect();
			startup.loadingShownMs = now();
			requestAnimationFrame( () => { startup.loadingPaintedMs = now(); } );
		} ).observe( document, { childList: true, subtree: true } );
		const draws = [ 'drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements' ];
		for ( const proto of [ WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype ] ) {
			for ( const name of draws ) {
				const original = proto[ name ];
				if ( typeof original !== 'function' ) continue;
				proto[ name ] = function ( ...args ) {
					if ( startup.firstFrameMs === null && this.getParameter( this.FRAMEBUFFER_BINDING ) === null ) startup.firstFrameMs = now();
					return original.apply( this, args );
				};
			}
		}
	})();
`;

/** Call before the page is opened (before watchPage's clock freeze, so this keeps the real clock). */
export async function measureStartup( page: Page ): Promise<void> {

	await page.addInitScript( MEASURE );

}

/** What a page measured of its start-up. */
export interface Startup {
	firstFrameMs: number | null;
	longestTaskMs: number | null;
	longTasks: number;
	observed: boolean;
	loadingPaintedMs: number | null;
	loadingGone: boolean;
}

/** One row of the start-up table: an example, its mode and the page's own steps. */
export interface StartupRow extends Pick<Startup, 'firstFrameMs' | 'longestTaskMs' | 'longTasks'> {
	example: string;
	mode: string;
	steps?: Array<{ step: string; ms: number }>;
}

/** What the page measured up to now: first frame and the longest task. */
export async function readStartup( page: Page ): Promise<Startup> {

	const m = await page.evaluate( () => window.__startup ?? null );
	const loadingGone = await page.evaluate( () => document.querySelector( '.loading' ) === null );
	if ( ! m ) return { firstFrameMs: null, longestTaskMs: null, longTasks: 0, observed: false, loadingPaintedMs: null, loadingGone };
	const longest = m.longTasks.reduce( ( max, t ) => Math.max( max, t.duration ), 0 );
	return {
		firstFrameMs: m.firstFrameMs, longestTaskMs: m.observed ? longest : null, longTasks: m.longTasks.length, observed: m.observed,
		loadingPaintedMs: m.loadingPaintedMs, loadingGone,
	};

}

/** The table the example tests print: one row per example and mode (with the page's own steps: download, the load's decode + PMREM). */
export function formatStartupTable( rows: StartupRow[] ): string {

	const ms = ( v: number | null | undefined ) => ( v === null || v === undefined ? '–' : v.toFixed( 0 ) ).padStart( 9 );
	const step = ( r: StartupRow, prefix: string ) => r.steps?.filter( ( s ) => s.step.startsWith( prefix ) )
		.reduce( ( sum, s ) => sum + s.ms, 0 );
	const lines = rows.map( ( r ) => `${r.example.padEnd( 20 )} ${r.mode.padEnd( 8 )} ${ms( r.firstFrameMs )} ${ms( r.longestTaskMs )} ` +
		`${String( r.longTasks ).padStart( 6 )}` +
		` ${ms( step( r, 'download' ) || null )} ${ms( step( r, 'decode' ) || null )} ${ms( step( r, 'capture' ) || null )}` );
	const head = [ 'first ms', 'task ms', 'tasks', 'download', 'PMREM+', 'capture' ];
	return [ `${'example'.padEnd( 20 )} ${'mode'.padEnd( 8 )} ${head.map( ( h, i ) => h.padStart( i === 2 ? 6 : 9 ) ).join( ' ' )}`, ...lines ].join( '\n' );

}
