/**
 * What both entries throw for bad input or a call that cannot be done: `where` names the class or
 * function and its entry (`LocalCubemap`, `applyLocalCubemap (WebGPU)`), `reason` says what was wrong
 * and how to mend it. The message is `three-local-cubemap: ${where}: ${reason}`.
 */
export class LocalCubemapError extends Error {

	readonly where: string;
	readonly reason: string;

	constructor( where: string, reason: string ) {

		super( `three-local-cubemap: ${where}: ${reason}` );
		this.name = 'LocalCubemapError';
		this.where = where;
		this.reason = reason;

	}

}

/** The reason of an error caught from a call of ours (its message for any other error). */
export function reasonOf( error: unknown ): string {

	return error instanceof LocalCubemapError ? error.reason : String( ( error as Error )?.message ?? error );

}
