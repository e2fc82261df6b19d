// The mirror's colour in TSL: each view samples its own layer of the two-layer reflection texture,
// with its own texture matrix. The view is gl_ViewID_OVR in a multiview draw (both eyes in one
// draw), three's cameraIndex when three draws an XR ArrayCamera eye by eye, and 0 for one camera.
import { Matrix4, type Color, type Texture } from 'three/webgpu';
import {
	Fn, builtin, cameraIndex, float, positionWorld, select, texture, uint, uniform, uniformArray, vec3, vec4,
} from 'three/tsl';

import type { StereoReflectorBlend } from '../../core/xr/reflectorOptions.js';
export type { StereoReflectorBlend };

/** A TSL node, as three's typings name the graph's values (kept loose: the typings lag r187). */
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the one loose node type, for the multiview graph
export type Node = any;

type ViewCamera = { camera: { isArrayCamera?: boolean; isMultiViewCamera?: boolean; cameras?: unknown[] } };

/** The view being drawn, as a node: what the texture layer and texture matrix are picked by. */
export const reflectionViewIndex: Node = ( Fn as Node )( ( { camera }: ViewCamera ) => {

	if ( camera.isArrayCamera === true && ( camera.cameras?.length ?? 0 ) > 0 ) return camera.isMultiViewCamera === true ? builtin( 'gl_ViewID_OVR' ) : cameraIndex;
	return uint( 0 );

} ).once()();

/** The uniforms one mirror's material reads; the mirror writes them before each draw. */
export interface StereoReflectionUniforms {
	/** World position → projective texture coordinates, per view (2). */
	textureMatrices: Node;
	matrices: [ Matrix4, Matrix4 ];
	/** The two-layer reflection texture. */
	map: Node;
	color: Node;
}

export function createStereoReflectionUniforms( reflection: Texture, color: Color ): StereoReflectionUniforms {

	const matrices: [ Matrix4, Matrix4 ] = [ new Matrix4(), new Matrix4() ];
	return {
		textureMatrices: uniformArray( matrices, 'mat4' ),
		matrices,
		// Loose: three's typings of TSL's texture() and uniform() differ between releases.
		map: ( texture as Node )( reflection ),
		color: ( uniform as Node )( color ),
	};

}

/**
 * The reflection of view `viewIndex`: its layer, sampled at the mirrored, projected world position
 * (over `staticColor` in combined mode: a probe's corrected lookup where the pass drew nothing),
 * blended with `color` as three's Reflector does (overlay), or multiplied. `viewIndex` defaults to
 * the view being drawn; a test can give a fixed one (one shared layer for both eyes).
 */
export function stereoReflectionColor( uniforms: StereoReflectionUniforms, blend: StereoReflectorBlend,
	viewIndex: Node = reflectionViewIndex, staticColor: Node | null = null ): Node {

	return ( Fn as Node )( () => {

		const coord = uniforms.textureMatrices.element( viewIndex ).mul( vec4( positionWorld, 1 ) );
		const uv = coord.xy.div( coord.w );
		const planar = uniforms.map.sample( uv ).depth( viewIndex ).toConst();
		// Combined mode: the planar pass was cleared to (0, 0, 0, 0), so its rgb is already weighted
		// by its alpha; where it drew nothing the probe's corrected lookup shows through.
		const reflected = staticColor ? staticColor.rgb.mul( float( 1 ).sub( planar.a ) ).add( planar.rgb ).toConst() : planar.rgb;
		const tint = uniforms.color.rgb;
		if ( blend === 'multiply' ) return vec4( reflected.mul( tint ), 1 );

		// three's Reflector: blendOverlay( texture, color ) per channel.
		const screen = ( base: Node, over: Node ) => float( 1 ).sub( float( 2 ).mul( float( 1 ).sub( base ) ).mul( float( 1 ).sub( over ) ) );
		const overlay = ( base: Node, over: Node ) => select( base.lessThan( 0.5 ), base.mul( over ).mul( 2 ), screen( base, over ) );
		return vec4( vec3( overlay( reflected.r, tint.r ), overlay( reflected.g, tint.g ), overlay( reflected.b, tint.b ) ), 1 );

	} )();

}
