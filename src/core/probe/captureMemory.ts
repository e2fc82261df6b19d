import { FloatType, HalfFloatType, UnsignedByteType, type TextureDataType } from 'three';

/** Bytes per RGBA texel of the radiance cube, by texel type (unknown types counted as float). */
function bytesPerTexel( type: TextureDataType ): number {

	if ( type === UnsignedByteType ) return 4;
	if ( type === HalfFloatType ) return 8;
	if ( type === FloatType ) return 16;
	return 16;

}

/** A full mip chain adds a third. */
const MIPS = 4 / 3;

/**
 * The GPU memory a capture at this face size needs at its peak, in bytes: the radiance cube with
 * its mipmaps and depth buffer, the 8-bit coverage copy with mipmaps, and three's PMREM (a
 * half-float cube of the largest power of two not above the size, with mips, plus the source
 * cube PMREMGenerator holds while it filters).
 */
export function estimateCaptureBytes( resolution: number, type: TextureDataType ): number {

	const face = resolution * resolution;
	const radiance = 6 * face * bytesPerTexel( type ) * MIPS;
	const depth = 6 * face * 4;
	const coverage = 6 * face * 4 * MIPS;
	const pmremSize = Math.max( 16, 2 ** Math.floor( Math.log2( resolution ) ) );
	const pmrem = 2 * 6 * pmremSize * pmremSize * 8 * MIPS;
	return radiance + depth + coverage + pmrem;

}

/** Above this a capture is refused: no GPU a browser page runs on hands out that much for one probe. */
export const CAPTURE_MEMORY_LIMIT = 2 * 1024 ** 3;
/** Above this a capture works on desktops but warns: mobile and standalone headsets run out. */
export const CAPTURE_MEMORY_WARNING = 512 * 1024 ** 2;

export function formatBytes( bytes: number ): string {

	return bytes >= 1024 ** 3 ? `${( bytes / 1024 ** 3 ).toFixed( 2 )} GiB` : `${( bytes / 1024 ** 2 ).toFixed( 1 )} MiB`;

}
