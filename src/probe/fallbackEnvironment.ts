import {
	CubeCamera, CubeReflectionMapping, CubeRefractionMapping, EquirectangularReflectionMapping, EquirectangularRefractionMapping, HalfFloatType, LinearMipmapLinearFilter, PMREMGenerator, Scene, WebGLCubeRenderTarget,
	type Texture, type WebGLRenderer,
} from 'three';
import { fail, describeValue } from '../utils/validation.js';

const WHERE = 'LocalCubemapGroup';
/** three 0.170's PMREM mapping (CubeUVReflectionMapping; later releases' PMREMs are cubes). */
const CUBE_UV_REFLECTION_MAPPING = 306;

/** Whether three can draw the texture as a scene background: a cube, an equirectangular map, a PMREM. */
export function isEnvironmentTexture( value: unknown ): value is Texture {

	const texture = value as Texture | null;
	if ( ! texture || texture.isTexture !== true ) return false;
	return ( texture as { isCubeTexture?: boolean } ).isCubeTexture === true
		|| texture.mapping === CubeReflectionMapping || texture.mapping === CubeRefractionMapping
		|| texture.mapping === EquirectangularReflectionMapping || texture.mapping === EquirectangularRefractionMapping
		|| ( texture.mapping as number ) === CUBE_UV_REFLECTION_MAPPING;

}

export function assertEnvironmentTexture( value: unknown ): asserts value is Texture {

	if ( ! isEnvironmentTexture( value ) ) {

		fail( WHERE, `option fallback must be an environment texture (a CubeTexture, a cube render target's texture, an equirectangular texture with mapping EquirectangularReflectionMapping, or a PMREM, e.g. scene.environment) or null, got ${describeValue( value )}` );

	}

}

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
