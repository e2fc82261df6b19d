import { CubeTexture, DataTexture, RGBAFormat } from 'three';

/**
 * A 1×1 black cube texture with the given alpha (0–255): the stand-in that materials sample
 * while the probe's own cubemap is being rendered into (no WebGL feedback loop). Being a cube
 * texture like the real one, it keeps the material's program.
 */
export function createSolidCubeTexture( alpha: number ): CubeTexture {

	const faces = Array.from( { length: 6 }, () => {

		const face = new DataTexture( new Uint8Array( [ 0, 0, 0, alpha ] ), 1, 1, RGBAFormat );
		face.needsUpdate = true;
		return face;

	} );
	const texture = new CubeTexture( faces as unknown as HTMLImageElement[] );
	texture.format = RGBAFormat;
	texture.generateMipmaps = false;
	texture.needsUpdate = true;
	return texture;

}
