// The three.js range the package promises, tested as a matrix: THREE_VERSION=170 points `three`
// (and `three/…`) at the oldest supported release, installed beside the newest as the dev
// dependency alias three-r170. Unset (or 187) keeps the newest, the `three` dev dependency.
export const THREE_VERSIONS: Record<string, string | null> = { 187: null, 170: 'three-r170' };

const requested = process.env.THREE_VERSION ?? '187';
if ( ! ( requested in THREE_VERSIONS ) ) {

	throw new Error( `three-local-cubemap: THREE_VERSION must be one of ${Object.keys( THREE_VERSIONS ).join( ', ' )}, got ${requested}` );

}

/** The revision the tests must see (`REVISION` of the three they import). */
export const THREE_REVISION = requested;

/** The package `three` resolves to: 'three' itself, or the alias folder of an older release. */
export const THREE_PACKAGE = THREE_VERSIONS[ requested ] ?? 'three';

/** Vite / Vitest aliases: `three` and `three/…` to the chosen release (none for the newest). */
export function threeAliases(): Array<{ find: RegExp; replacement: string }> {

	if ( THREE_PACKAGE === 'three' ) return [];
	return [ { find: /^three(?=$|\/)/, replacement: THREE_PACKAGE } ];

}
