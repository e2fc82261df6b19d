import { CubeReflectionMapping, CubeRefractionMapping, EquirectangularReflectionMapping, EquirectangularRefractionMapping, type Texture } from 'three';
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
