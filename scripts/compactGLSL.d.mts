/** GLSL without comments, indentation or blank lines (the library build's form of the chunks). */
export function compactGLSL( source: string ): string;
