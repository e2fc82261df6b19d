/**
 * The package's warnings, in one place: each reads `three-local-cubemap: ${where}: ${reason}`, as its
 * errors do, and warnOnce() keeps a repeated cause (a probe captured every frame) to one line.
 */

const warned = new WeakMap<object, Set<string>>();

export function warn( where: string, reason: string ): void {

	console.warn( `three-local-cubemap: ${where}: ${reason}` );

}

/** Warns the first time `topic` comes up for `owner` (a probe, a group, a material); later calls say nothing. */
export function warnOnce( owner: object, topic: string, where: string, reason: string ): void {

	let topics = warned.get( owner );
	if ( ! topics ) warned.set( owner, topics = new Set() );
	if ( topics.has( topic ) ) return;
	topics.add( topic );
	warn( where, reason );

}

/** A material as the warnings name it: its type, and its name when it has one (`MeshStandardMaterial "floor"`). */
export function materialLabel( material: { type: string; name?: string } ): string {

	return material.name ? `${material.type} "${material.name}"` : material.type;

}

/** What can be captured: a probe of either entry. */
export interface CaptureDispatcher {
	/** True while a captureAsync() runs: its 'capture' event is on the way. */
	readonly capturing: boolean;
	addEventListener( type: 'capture', listener: () => void ): void;
	removeEventListener( type: 'capture', listener: () => void ): void;
}

/** What the uncaptured warning says of a probe and of a group: what is not captured, what to call, what it gives. */
const UNCAPTURED = {
	probe: [ 'a probe that has not', 'probe.capture( renderer, scene )', 'the probe\'s prefiltered cubemap' ],
	group: [ 'a group whose probes have not', 'group.capture( renderer, scene )', 'the blend of the probes\' prefiltered cubemaps' ],
} as const;

/**
 * A PBR material bound to a probe not captured yet has nothing to sample: it renders without the
 * reflection (a metal black) until the probe's first capture() installs the PMREM; a group's blend
 * waits the same way for its probes' (`source`: which one the material is bound to). Binding first
 * and capturing right after is the usual order, so this warns (once per probe or group) only when
 * by the end of the current task no capture came and none is running (captureAsync() started by a
 * promise that resolved meanwhile) and the material is still waiting (`waiting()`).
 */
export function warnUntilCaptured( where: string, probe: CaptureDispatcher, material: { type: string; name?: string },
	slot: 'envMap' | 'envNode', waiting: () => boolean, source: 'probe' | 'group' = 'probe' ): void {

	let captured = false;
	const onCapture = () => {

		captured = true;

	};

	probe.addEventListener( 'capture', onCapture );
	setTimeout( () => {

		probe.removeEventListener( 'capture', onCapture );
		if ( captured || probe.capturing || ! waiting() ) return;
		const [ what, call, gives ] = UNCAPTURED[ source ];
		warnOnce( probe, 'uncaptured', where, `the ${materialLabel( material )} is bound to ${what} been captured yet: ` +
			`it has no ${slot} and renders without the reflection (a metal renders black) until ${call}, ` +
			`which gives every PBR material bound meanwhile ${gives}` );

	}, 0 );

}
