// The GLSL the library build puts in its JavaScript: comments, indentation and blank lines out,
// one statement or directive a line as written (so preprocessor lines and `\` continuations keep
// their meaning). The shipped shaders/*.glsl files keep the commented source.

/**
 * @param {string} source GLSL text
 * @returns {string} the same program without comments, indentation or blank lines
 */
export function compactGLSL( source ) {

	const lines = source
		.replace( /\/\*[\s\S]*?\*\//g, ' ' )
		.split( '\n' )
		.map( ( line ) => line.replace( /\/\/.*$/, '' ).replace( /\s+/g, ' ' ).trim() )
		.filter( ( line ) => line.length > 0 );
	return `${lines.join( '\n' )}\n`;

}
