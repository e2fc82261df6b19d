/**
 * The one way this package edits GLSL source: put text at an anchor (a line of three's chunks, an
 * `#include`), or fail with the caller's message when the anchor is missing — never a silent no-op.
 * `missing` receives a readable form of the anchor and must throw.
 */
export function patchAtAnchor( source: string, anchor: string | RegExp, replace: ( match: string ) => string,
	missing: ( anchor: string ) => never ): string {

	const found = typeof anchor === 'string' ? source.includes( anchor ) : anchor.test( source );
	if ( ! found ) missing( typeof anchor === 'string' ? `\`${anchor}\`` : String( anchor ) );
	// A function, not a string: `$` in GLSL or in the insert is never a replacement pattern.
	return source.replace( anchor, replace );

}

/** The `#include <name>` line three expands. */
function includeLine( name: string ): string {

	return `#include <${name}>`;

}

/** Replaces the first `#include <name>` of `source` by `replacement`. */
export function replaceInclude( source: string, name: string, replacement: string, missing: ( anchor: string ) => never ): string {

	return patchAtAnchor( source, includeLine( name ), () => replacement, missing );

}
