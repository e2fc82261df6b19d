import { LinearFilter, NearestFilter, type Texture } from 'three';

/** The mip levels a compressed cube's faces carry (three reads a CompressedCubeTexture's mips there), 0 for other textures. */
function faceMipmapCount( texture: Texture ): number {

	const image = texture.image as Array<{ mipmaps?: unknown[] }> | undefined;
	return Array.isArray( image ) ? ( image[ 0 ]?.mipmaps?.length ?? 0 ) : 0;

}

/** Whether the texture has (or will get) a mip chain: a mipmap filter and generated or given mipmaps. */
export function hasMipmaps( texture: Texture ): boolean {

	const mipmapFilter = texture.minFilter !== LinearFilter && texture.minFilter !== NearestFilter;
	return mipmapFilter && ( texture.generateMipmaps || ( texture.mipmaps?.length ?? 0 ) > 1 || faceMipmapCount( texture ) > 1 );

}

/** The last mip level of a (cube) texture, 0 when it has no mipmaps. */
export function maxMipLevel( texture: Texture ): number {

	if ( ! hasMipmaps( texture ) ) return 0;
	const given = faceMipmapCount( texture );
	if ( ! texture.generateMipmaps && given > 1 ) return given - 1;
	const image = texture.image as Array<{ width?: number }> | { width?: number } | undefined;
	const first = Array.isArray( image ) ? image[ 0 ] : image;
	const size = first?.width ?? 1;
	return Math.max( 0, Math.floor( Math.log2( size ) ) );

}
