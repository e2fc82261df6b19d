import { uniform } from 'three/tsl';
import type { Node } from 'three/webgpu';
import type { LocalCubemapUniforms } from '../core/probe/LocalCubemapUniforms.js';
import { localCubemapAlignedCorrectDirection, localCubemapCorrectDirection } from './boxIntersectionNodes.js';

/**
 * A probe's state as TSL uniform nodes. Each node holds the very Vector3 / Matrix4 of the probe's
 * LocalCubemapUniforms (shared by reference), so probe.update() moves every bound material
 * without touching a node or a program.
 */
export interface LocalCubemapProbeNodes {
	readonly position: Node<'vec3'>;
	readonly boxMin: Node<'vec3'>;
	readonly boxMax: Node<'vec3'>;
	readonly insideMin: Node<'vec3'>;
	readonly insideMax: Node<'vec3'>;
	readonly worldToBox: Node<'mat4'>;
	/** The uniforms themselves: whether the box is world-aligned now, for a build that leaves out the box transform. */
	readonly uniforms: LocalCubemapUniforms;
}

const cache = new WeakMap<LocalCubemapUniforms, LocalCubemapProbeNodes>();

/** The uniform nodes of a probe's uniforms (one set per probe: materials share them). */
export function localCubemapProbeNodes( uniforms: LocalCubemapUniforms ): LocalCubemapProbeNodes {

	let nodes = cache.get( uniforms );
	if ( ! nodes ) {

		nodes = {
			position: uniform( uniforms.position ),
			boxMin: uniform( uniforms.boxMin ),
			boxMax: uniform( uniforms.boxMax ),
			insideMin: uniform( uniforms.insideMin ),
			insideMax: uniform( uniforms.insideMax ),
			worldToBox: uniform( uniforms.worldToBox ),
			uniforms,
		};
		cache.set( uniforms, nodes );

	}

	return nodes;

}

/**
 * localCubemapCorrectDirection with a probe's own uniform nodes: the lookup direction C→exit point.
 * `axisAligned`: the caller builds for a world-aligned box (and rebuilds when it turns oriented):
 * the same numbers without the box transform.
 */
export function correctDirectionNode( nodes: LocalCubemapProbeNodes, worldOrigin: Node<'vec3'>, worldDir: Node<'vec3'>,
	axisAligned = false ): Node<'vec3'> {

	if ( axisAligned ) {

		return localCubemapAlignedCorrectDirection( worldOrigin, worldDir, nodes.position, nodes.boxMin, nodes.boxMax ) as Node<'vec3'>;

	}

	return localCubemapCorrectDirection( worldOrigin, worldDir, nodes.position, nodes.boxMin, nodes.boxMax, nodes.worldToBox ) as Node<'vec3'>;

}
