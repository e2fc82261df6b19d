import type { Node } from 'three/webgpu';
import { Fn, dFdx, dFdy, length, log2, max, min, normalize } from 'three/tsl';

/**
 * The mip level of a mirror's lookup in a cubemap of `faceSize` texels (the WebGL chunk's
 * localCubemapSampleMirror): the GPU's own level follows the longer axis of the pixel's footprint
 * and blurs a curved mirror far more than the truth; the shorter axis keeps it sharp and still
 * filters where both axes minify. A face spans 2 units of tangent over its size.
 */
export const localCubemapMirrorLevel = /*@__PURE__*/ Fn( ( [ direction, faceSize ]: [ Node<'vec3'>, Node<'float'> ] ) => {

	const d = normalize( direction ).toConst();
	const footprint = min( length( dFdx( d ) ), length( dFdy( d ) ) ).mul( 0.5 ).mul( faceSize );
	return max( log2( max( footprint, 1e-8 ) ), 0.0 );

} );
