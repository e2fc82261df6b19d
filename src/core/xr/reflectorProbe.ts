// Combined mode's probe (or group) of a mirror, followed to its dispose: a mirror must not sample
// freed cubemaps, so a probe disposed under it turns combined mode off, with a warning. The same
// rule on both entries; each names its own probe classes.

/** What the mirror needs of a probe or group: its `dispose` event. */
export interface DisposingProbe {
	addEventListener( type: 'dispose', listener: () => void ): void;
	removeEventListener( type: 'dispose', listener: () => void ): void;
}

export class ReflectorProbe<P extends DisposingProbe> {

	private followed: P | null = null;
	private readonly where: string;
	private readonly isGroup: ( probe: P ) => boolean;
	private readonly turnOff: () => void;
	private readonly onDispose = () => {

		const kind = this.isGroup( this.followed! ) ? 'group' : 'probe';
		console.warn( `three-local-cubemap: ${this.where}: its ${kind} was disposed while the mirror used it; `
			+ 'combined mode is off (probe = null), the mirror reflects the planar pass alone' );
		this.turnOff();

	};

	/** `turnOff` sets the mirror's probe to null (which calls `follow( null )`). */
	constructor( where: string, isGroup: ( probe: P ) => boolean, turnOff: () => void ) {

		this.where = where;
		this.isGroup = isGroup;
		this.turnOff = turnOff;

	}

	/** The probe or group followed, or null. */
	get current(): P | null {

		return this.followed;

	}

	/** Follows `probe`'s dispose instead of the previous one's. */
	follow( probe: P | null ): void {

		this.followed?.removeEventListener( 'dispose', this.onDispose );
		this.followed = probe;
		probe?.addEventListener( 'dispose', this.onDispose );

	}

}
