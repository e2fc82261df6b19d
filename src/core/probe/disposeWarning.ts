/**
 * The dispose-warning rule of both entries. Disposing a probe or a group with materials still
 * bound unbinds them (each renders as before applyLocalCubemap, instead of sampling freed
 * textures) and warns **once per disposed probe or group**, naming how many materials were bound
 * and their types; a scene of a hundred materials gets one line, not a hundred. Nothing bound:
 * no warning.
 *
 * The probe or group dispatches its `dispose` event through `dispatchDispose()`; each binding's
 * `dispose` listener unbinds its material and reports it with `reportUnbound()`.
 */

/** What dispatches the `dispose` event: a probe or a group of either entry. */
export interface DisposeDispatcher {
	dispatchEvent( event: { type: 'dispose' } ): void;
}

/** The owner whose `dispose` event is being dispatched, and the material types reported meanwhile. */
interface Report {
	readonly where: string;
	readonly what: 'probe' | 'group';
	readonly types: string[];
}

const reports = new WeakMap<object, Report>();

/**
 * Dispatches `dispose` on `owner` and warns once if bindings reported materials unbound meanwhile.
 * `where` names the owner as its errors do (`LocalCubemap`, `LocalCubemapGroup (WebGPU)`); `what`
 * is 'probe' or 'group'.
 */
export function dispatchDispose( owner: DisposeDispatcher, where: string, what: 'probe' | 'group' ): void {

	const report: Report = { where, what, types: [] };
	reports.set( owner, report );
	try {

		owner.dispatchEvent( { type: 'dispose' } );

	} finally {

		reports.delete( owner );

	}

	if ( report.types.length > 0 ) console.warn( stillBoundWarning( where, what, report.types ) );

}

/**
 * A binding's `dispose` listener reports the material it unbinds (`owner`: the probe or group
 * disposed). Outside dispatchDispose (a `dispose` event dispatched by hand) it warns at once.
 */
export function reportUnbound( owner: object, material: { type: string } ): void {

	const report = reports.get( owner );
	if ( report ) report.types.push( material.type );
	else console.warn( `three-local-cubemap: applyLocalCubemap: a ${material.type} was unbound, its probe or group being disposed` );

}

/** The warning's text: `three-local-cubemap: LocalCubemap.dispose(): 2 materials were still bound to the probe (…); …`. */
export function stillBoundWarning( where: string, what: 'probe' | 'group', types: readonly string[] ): string {

	const count = types.length === 1 ? '1 material was' : `${types.length} materials were`;
	return `three-local-cubemap: ${disposeLabel( where )}: ${count} still bound to the ${what} (${types.join( ', ' )}); ` +
		'unbound them (removeLocalCubemap) so they render as before applyLocalCubemap instead of sampling freed textures';

}

/** 'LocalCubemap' → 'LocalCubemap.dispose()', 'LocalCubemap (WebGPU)' → 'LocalCubemap.dispose() (WebGPU)'. */
function disposeLabel( where: string ): string {

	const entry = where.indexOf( ' (' );
	return entry < 0 ? `${where}.dispose()` : `${where.slice( 0, entry )}.dispose()${where.slice( entry )}`;

}
