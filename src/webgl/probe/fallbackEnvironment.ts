import {
	CubeCamera, HalfFloatType, LinearMipmapLinearFilter, PMREMGenerator, Scene, WebGLCubeRenderTarget,
	type Texture, type WebGLRenderer,
} from 'three';

export { assertEnvironmentTexture, isEnvironmentTexture } from '../../core/probe/environmentTexture.js';

/**
 * The group's fallback environment, resampled into a cube of the probes' face size (their PMREMs
 * and this one then share one mip layout, which a material's ENVMAP_MAX_LOD assumes): whatever
 * three draws as a background (a cube, an equirectangular map, a PMREM) becomes a mipmapped
 * radiance cube for Basic, Lambert and Phong, and its PMREM for Standard and Physical. Infinitely
 * far away: sampled along the uncorrected direction.
 */
export class FallbackEnvironment {

	private target: WebGLCubeRenderTarget | null = null;
	private pmrem: ReturnType<PMREMGenerator[ 'fromCubemap' ]> | null = null;

	constructor( readonly source: Texture ) {}

	/** The radiance cube (null until prepared). */
	get radiance(): Texture | null {

		return this.target ? this.target.texture : null;

	}

	/** Its PMREM (null until prepared). */
	get environment(): Texture | null {

		return this.pmrem ? this.pmrem.texture : null;

	}

	/** Whether the resampled cubes exist for this face size. */
	isReady( faceSize: number ): boolean {

		return this.target !== null && this.target.width === faceSize;

	}

	/** Resamples the source (again): at the group's capture, and on first use. */
	prepare( renderer: WebGLRenderer, faceSize: number ): void {

		if ( ! ( faceSize > 0 ) ) return;
		if ( ! this.target || this.target.width !== faceSize ) {

			this.target?.dispose();
			this.target = new WebGLCubeRenderTarget( faceSize, { type: HalfFloatType, generateMipmaps: true, minFilter: LinearMipmapLinearFilter } );
			this.target.texture.name = 'LocalCubemapGroup.fallback';

		}

		const scene = new Scene();
		scene.background = this.source;
		const camera = new CubeCamera( 0.1, 10, this.target );
		const renderTarget = renderer.getRenderTarget();
		const activeFace = renderer.getActiveCubeFace();
		const activeMip = renderer.getActiveMipmapLevel();
		camera.update( renderer, scene );
		renderer.setRenderTarget( renderTarget, activeFace, activeMip );

		const generator = new PMREMGenerator( renderer );
		this.pmrem = generator.fromCubemap( this.target.texture, this.pmrem );
		generator.dispose();

	}

	dispose(): void {

		this.target?.dispose();
		this.target = null;
		this.pmrem?.dispose();
		this.pmrem = null;

	}

}
