// The test pages' one way to read pending WebGL errors (the specs expect an empty list).
import type { WebGLRenderer } from 'three';

/** Drains the WebGL error queue: up to 8 pending error codes, oldest first. */
export function glErrors( renderer: WebGLRenderer ): number[] {

	const gl = renderer.getContext();
	const errors: number[] = [];
	for ( let e = gl.getError(); e !== gl.NO_ERROR && errors.length < 8; e = gl.getError() ) errors.push( e );
	return errors;

}

/** Logs each pending WebGL error as a console error (which the specs' watchPage collects). */
export function logGLErrors( renderer: WebGLRenderer, when: string ): void {

	for ( const error of glErrors( renderer ) ) console.error( `WebGL error ${error} ${when}` );

}
