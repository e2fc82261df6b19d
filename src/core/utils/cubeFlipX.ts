import type { Texture } from 'three';

/**
 * The x sign a cubemap lookup direction needs: three.js mirrors a CubeTexture made of images on x
 * (its flipEnvMap), but not a cube render target's texture. One definition for every lookup
 * (shadows, combined reflections) that samples a probe's cubemap outside three's envmap chunks.
 */
export function cubeFlipX( texture: Texture ): 1 | - 1 {

	return texture.isRenderTargetTexture ? 1 : - 1;

}
