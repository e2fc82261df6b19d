/**
 * One bake cut into steps: capture() runs them at once, captureAsync() a task apart, so that the
 * page can draw (a loading bar) between them and no single task holds the main thread for the
 * whole bake. The steps a front-end has: compile (async, captureAsync only), the colour pass, the
 * alpha or coverage pass, the PMREM.
 */
export interface BakeStep {
	/** What the step does, as the progress callback names it ('compile', 'colour', 'alpha', 'coverage', 'prefilter'). */
	readonly name: string;
	run(): void | Promise<void>;
}

export interface BakeSteps {
	readonly steps: readonly BakeStep[];
	/** Ends a bake stopped between two steps: puts back whatever its steps swapped in the scene. */
	abort(): void;
}

/** Runs a bake's steps at once (capture()): none of them may be async. */
export function runBakeSteps( bake: BakeSteps ): void {

	try {

		for ( const step of bake.steps ) {

			if ( step.run() instanceof Promise ) throw new Error( `bake step '${step.name}' is async; capture() runs steps at once` );

		}

	} catch ( error ) {

		bake.abort();
		throw error;

	}

}

/** Gives the event loop a turn (a frame can be drawn); a timeout, since XR sessions pause window.requestAnimationFrame. */
export function yieldToPage(): Promise<void> {

	return new Promise( ( resolve ) => setTimeout( resolve, 0 ) );

}
