import { Fn, clamp, distance, float, mix, select, vec3 } from 'three/tsl';
import { localCubemapContainsBoxPoint, localCubemapExitDistance, localCubemapPointToBox } from './boxIntersectionNodes.js';
import type { LocalCubemapProbeNodes } from './probeNodes.js';
import type { F, M4, V3 } from './tsl.js';


/**
 * The TSL twin of `distanceBasedRoughness` (src/core/math/distanceRoughness.ts) and of the GLSL
 * `localCubemapLookupRoughness`: HDRP's distance-based roughness. newPR = clamp( |hit − x| /
 * |hit − C| · PR, 0, PR ), PR' = mix( newPR, PR, PR ), PR'' = mix( PR, PR', amount ). Outside
 * the box, or with amount 0, the roughness as given.
 */
export const localCubemapLookupRoughness = /*@__PURE__*/ Fn( (
	[ worldPosition, worldDir, roughness, amount, probePosition, boxMin, boxMax, insideMin, insideMax, worldToBox ]:
		[ V3, V3, F, F, V3, V3, V3, V3, V3, M4 ],
) => {

	const inside = localCubemapContainsBoxPoint( localCubemapPointToBox( worldPosition, worldToBox ), insideMin, insideMax );
	const hit = vec3( worldPosition ).add( vec3( worldDir )
		.mul( localCubemapExitDistance( worldPosition, worldDir, boxMin, boxMax, worldToBox ) ) ).toConst();
	const toProbe = distance( hit, probePosition ).toConst();
	const near = select( toProbe.greaterThan( 1e-6 ), clamp( distance( hit, worldPosition ).div( toProbe ).mul( roughness ), 0.0, roughness ),
		roughness );
	const graded = mix( roughness, mix( near, roughness, roughness ), amount );
	return select( float( amount ).lessThanEqual( 0.0 ).or( inside.not() ), roughness, graded );

} );

/** localCubemapLookupRoughness with a probe's own uniform nodes. */
export function lookupRoughnessNode( nodes: LocalCubemapProbeNodes, amount: F, worldPosition: V3, worldDir: V3, roughness: F ): F {

	return localCubemapLookupRoughness( worldPosition, worldDir, roughness, amount, nodes.position, nodes.boxMin, nodes.boxMax,
		nodes.insideMin, nodes.insideMax, nodes.worldToBox );

}
