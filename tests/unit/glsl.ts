// The unit tests' one GLSL include expander.
import { ShaderChunk } from 'three';

/** Expands #include lines as three does (recursively, from THREE.ShaderChunk), to see the final GLSL. */
export function expand( source: string ): string {

	return source.replace( /^[ \t]*#include +<([\w\d./]+)>/gm, ( _, name: string ) => {

		const chunk = ( ShaderChunk as unknown as Record<string, string> )[ name ];
		if ( chunk === undefined ) throw new Error( `unknown chunk ${name}` );
		return expand( chunk );

	} );

}
