import { Fn, abs, all, dot, float, mat3, max, min, select, vec3, vec4 } from 'three/tsl';
import type { M4, V3 } from './tsl.js';

/**
 * The TSL twins of `src/core/math/boxIntersection.ts` (and of `shaders/localcubemap_pars_fragment.glsl`),
 * line for line, as `Fn` nodes for node materials. The probe's state comes in as nodes too (see
 * localCubemapProbeNodes): uniforms shared by every material bound to the probe, so moving it
 * changes values, not programs. tests/browser/webgpu-box-nodes.spec.ts pins them to the TypeScript.
 */


/** A zero component would make the slab distances 0/0 = NaN; a tiny value puts that pair of planes far away. */
export const localCubemapSafeDirection = /*@__PURE__*/ Fn( ( [ dir ]: [ V3 ] ) => {

	const d = vec3( dir );
	return vec3(
		select( abs( d.x ).lessThan( 1e-8 ), float( 1e-8 ), d.x ),
		select( abs( d.y ).lessThan( 1e-8 ), float( 1e-8 ), d.y ),
		select( abs( d.z ).lessThan( 1e-8 ), float( 1e-8 ), d.z ),
	);

} );

/** Ray parameter t at which origin + t·boxDir leaves the box [boxMin, boxMax], all in box space (≥ 0). */
export const localCubemapBoxExitDistance = /*@__PURE__*/ Fn( ( [ origin, boxDir, boxMin, boxMax ]: [ V3, V3, V3, V3 ] ) => {

	const dir = localCubemapSafeDirection( boxDir ).toConst();
	const toMax = vec3( boxMax ).sub( origin ).div( dir );
	const toMin = vec3( boxMin ).sub( origin ).div( dir );
	const furthest = max( toMax, toMin ).toConst();

	return max( min( min( furthest.x, furthest.y ), furthest.z ), 0.0 );

} );

/** World point → box space (the affine transform worldToBox). */
export const localCubemapPointToBox = /*@__PURE__*/ Fn( ( [ worldPoint, worldToBox ]: [ V3, M4 ] ) => {

	return worldToBox.mul( vec4( worldPoint, 1.0 ) ).xyz;

} );

/** World direction → box space: the linear part of worldToBox, no normalisation. */
export const localCubemapDirectionToBox = /*@__PURE__*/ Fn( ( [ worldDir, worldToBox ]: [ V3, M4 ] ) => {

	return mat3( worldToBox ).mul( worldDir );

} );

/** Whether a box-space point lies in the grown box [insideMin, insideMax]. */
export const localCubemapContainsBoxPoint = /*@__PURE__*/ Fn( ( [ p, insideMin, insideMax ]: [ V3, V3, V3 ] ) => {

	return all( vec3( p ).greaterThanEqual( insideMin ) ).and( all( vec3( p ).lessThanEqual( insideMax ) ) );

} );

/** t at which worldOrigin + t·worldDir leaves the box, from world-space inputs (the transform is affine: t is the same in both spaces). */
export const localCubemapExitDistance = /*@__PURE__*/ Fn( (
	[ worldOrigin, worldDir, boxMin, boxMax, worldToBox ]: [ V3, V3, V3, V3, M4 ],
) => {

	return localCubemapBoxExitDistance( localCubemapPointToBox( worldOrigin, worldToBox ), localCubemapDirectionToBox( worldDir, worldToBox ),
		boxMin, boxMax );

} );

/**
 * The direction to sample the cubemap with: from C (probePosition) to where the ray from
 * worldOrigin along worldDir leaves the box. No containment test (outside the box: the far side
 * the ray crosses, or the origin itself; continuous through the faces); when C coincides with the
 * exit point, the uncorrected direction (as the GLSL and the TypeScript do).
 */
export const localCubemapCorrectDirection = /*@__PURE__*/ Fn( (
	[ worldOrigin, worldDir, probePosition, boxMin, boxMax, worldToBox ]: [ V3, V3, V3, V3, V3, M4 ],
) => {

	const t = localCubemapExitDistance( worldOrigin, worldDir, boxMin, boxMax, worldToBox );
	const corrected = vec3( worldOrigin ).add( vec3( worldDir ).mul( t ) ).sub( probePosition ).toConst();

	return select( dot( corrected, corrected ).greaterThan( 1e-12 ), corrected, worldDir );

} );

/**
 * localCubemapCorrectDirection for a world-aligned box (worldToBox the identity): box space is world
 * space, so the transforms are left out and the numbers are the same (the GLSL's
 * LOCAL_CUBEMAP_AXIS_ALIGNED path).
 */
export const localCubemapAlignedCorrectDirection = /*@__PURE__*/ Fn( (
	[ worldOrigin, worldDir, probePosition, boxMin, boxMax ]: [ V3, V3, V3, V3, V3 ],
) => {

	const t = localCubemapBoxExitDistance( worldOrigin, worldDir, boxMin, boxMax );
	const corrected = vec3( worldOrigin ).add( vec3( worldDir ).mul( t ) ).sub( probePosition ).toConst();

	return select( dot( corrected, corrected ).greaterThan( 1e-12 ), corrected, worldDir );

} );
