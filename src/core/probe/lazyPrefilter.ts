/**
 * When a probe's PMREM is made. three.js's GGX prefilter is most of a bake's cost (about 95 % of a
 * 256² capture on a CPU rasterizer), and only PBR lookups read it: a bake leaves it out until
 * something asks for it (a Standard or Physical material bound, or `environmentTexture` read). The
 * WebGPU front-end asks at once (its node materials ask while the renderer builds them).
 * From then on every bake refreshes it at once, since whoever took it samples its texture without
 * asking again.
 */
export class LazyPrefilter<Renderer> {

	private wanted = false;
	/** The renderer of a bake whose PMREM was left out, or null when the PMREM is current. */
	private pending: Renderer | null = null;

	constructor( private readonly prefilter: ( renderer: Renderer ) => void ) {}

	/** After a bake: prefilter now if the PMREM is in use, else when it is first asked for. */
	baked( renderer: Renderer ): void {

		if ( this.wanted ) {

			this.pending = null;
			this.prefilter( renderer );

		} else {

			this.pending = renderer;

		}

	}

	/** Someone takes the PMREM: make it if the last bake left it out; every later bake refreshes it. */
	request(): void {

		this.wanted = true;
		const renderer = this.pending;
		if ( renderer === null ) return;
		this.pending = null;
		this.prefilter( renderer );

	}

	reset(): void {

		this.wanted = false;
		this.pending = null;

	}

}
