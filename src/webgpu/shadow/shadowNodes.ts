import { Fn, float, length, min, positionWorld, renderGroup, select, uniform, vec3 } from 'three/tsl';
import type { Material, Node } from 'three/webgpu';
import { ShadowLightUniform, type LocalCubemapShadowOptions } from '../../core/material/shadowLights.js';
import { localCubemapBoxExitDistance, localCubemapContainsBoxPoint, localCubemapDirectionToBox,
	localCubemapPointToBox } from '../boxIntersectionNodes.js';
import type { LocalCubemapProbeNodes } from '../probeNodes.js';
import type { F, V3 } from '../tsl.js';

/** What the visibility samples: a cube-texture node whose alpha is the coverage seen from C, mipmapped. */
export interface CoverageCubeNode {
	sample( direction: V3 ): { level( level: F ): Node<'vec4'> };
}

/**
 * The TSL twin of `localCubemapShadowVisibility` (shaders/localcubemap_shadow_pars_fragment.glsl):
 * 1 - coverage where the ray from the fragment towards the light leaves the probe's box at P,
 * looked up along C → P at mip level softness · |P - fragment| (at most maxLevel). toLight need
 * not be unit length; for a positional light it ends at the light. Outside the box, and for a
 * light inside it, 1 (the cubemap says nothing about what lies between). `axisAligned`: the
 * caller builds for a world-aligned box (and rebuilds when it turns oriented): the same numbers
 * without the box transform.
 */
export function localCubemapShadowVisibility( nodes: LocalCubemapProbeNodes, coverage: CoverageCubeNode, maxLevel: F,
	worldPosition: V3, toLight: V3, positional: Node<'bool'>, softness: F, axisAligned = false ): F {

	return Fn( () => {

		const origin = ( axisAligned ? vec3( worldPosition ) : localCubemapPointToBox( worldPosition, nodes.worldToBox ) ).toConst();
		const boxDirection = axisAligned ? toLight : localCubemapDirectionToBox( toLight, nodes.worldToBox );
		const exitDistance = localCubemapBoxExitDistance( origin, boxDirection, nodes.boxMin, nodes.boxMax ).toConst();
		const exitPoint = vec3( worldPosition ).add( vec3( toLight ).mul( exitDistance ) );
		const lookup = exitPoint.sub( nodes.position );
		const level = min( softness.mul( exitDistance ).mul( length( toLight ) ), maxLevel );
		const visibility = float( 1 ).sub( coverage.sample( lookup ).level( level ).a );
		const throughWall = localCubemapContainsBoxPoint( origin, nodes.insideMin, nodes.insideMax )
			.and( positional.and( exitDistance.greaterThanEqual( 1 ) ).not() );
		return select( throughWall, visibility, float( 1 ) );

	} )();

}

/** The visibility's signature (a test passes its negative control here). */
export type ShadowVisibility = typeof localCubemapShadowVisibility;

/** One shadowed light as uniform nodes, refreshed from the light's world matrices (and softness) before each render. */
interface ShadowLightNodes {
	light: LocalCubemapShadowOptions[ 'light' ];
	origin: V3;
	positional: F;
	softness: F;
}

function shadowLightNodes( entry: LocalCubemapShadowOptions ): ShadowLightNodes {

	// The main entry's light record: the same toLight = origin - fragment · positional, the same softness check.
	const record = new ShadowLightUniform( entry );
	// In the render group, as three's own light uniforms: refreshed once per render before the draws.
	const origin = uniform( record.origin ).setGroup( renderGroup ).onRenderUpdate( () => {

		record.refresh();

	} );
	const softness = uniform( record.softness ).setGroup( renderGroup ).onRenderUpdate( () => {

		record.refresh(); // softness is read live from the entry, and checked as the main entry does
		return record.softness;

	} );
	return { light: record.light, origin, positional: float( record.positional ), softness };

}

/** What the hook needs of a probe. */
export interface NodeShadowSource {
	readonly nodes: LocalCubemapProbeNodes;
	readonly shadowTextureNode: CoverageCubeNode;
	readonly shadowMaxLevelNode: F;
}

interface LightingModelLike {
	direct( input: { lightColor: Node<'vec3'>; lightNode: { light?: unknown } } & Record<string, unknown>, builder: unknown ): void;
}

type LightingModeled = Material & { setupLightingModel( builder: unknown ): LightingModelLike | null; customProgramCacheKey(): string };

let hooks = 0;

/** What installShadowHook changed, to put back exactly. */
export interface NodeShadowHook {
	restore(): void;
}

/**
 * Shadows the named lights of a node material (or a plain one WebGPURenderer converts: the own
 * property is copied with the others): an own `setupLightingModel` that wraps the model's
 * `direct()`, called once per light by three's LightsNode with `lightNode.light`, and multiplies
 * that light's colour by its cubemap visibility. three's shadow maps are already in the colour,
 * so the two combine; the ambient and environment light are not touched.
 */
export function installShadowHook( material: Material, probe: NodeShadowSource, shadows: LocalCubemapShadowOptions[],
	visibilityOf: ShadowVisibility = localCubemapShadowVisibility ): NodeShadowHook {

	const target = material as LightingModeled;
	const own = Object.prototype.hasOwnProperty.call( material, 'setupLightingModel' );
	const previous = target.setupLightingModel;
	const lights = shadows.map( shadowLightNodes );
	// three keys a node material's build by its properties, not by what setupLightingModel makes:
	// each hook gets its own key, or a rebinding would find the build of the one before.
	const ownKey = Object.prototype.hasOwnProperty.call( material, 'customProgramCacheKey' );
	const previousKey = target.customProgramCacheKey;
	// The box's alignment too: the build leaves out the box transform of a world-aligned box, so a box
	// turned oriented (or back) must find another build (the binding marks the material for it).
	const key = `|localCubemapShadows${hooks ++}`;
	const aligned = () => probe.nodes.uniforms.axisAligned;
	target.customProgramCacheKey = function ( this: LightingModeled ) {

		return previousKey.call( this ) + key + ( aligned() ? '' : '-oriented' );

	};

	target.setupLightingModel = function ( this: LightingModeled, builder: unknown ) {

		const model = previous.call( this, builder );
		if ( ! model ) return model;
		const direct = model.direct;
		model.direct = function ( this: LightingModelLike, input, b ) {

			const shadowed = lights.find( ( l ) => l.light === input.lightNode.light );
			if ( ! shadowed ) return direct.call( this, input, b );
			const toLight = shadowed.origin.sub( positionWorld.mul( shadowed.positional ) );
			const visibility = visibilityOf( probe.nodes, probe.shadowTextureNode, probe.shadowMaxLevelNode,
				positionWorld, toLight, shadowed.positional.greaterThan( 0.5 ), shadowed.softness, aligned() );
			return direct.call( this, { ...input, lightColor: input.lightColor.mul( visibility ) }, b );

		};

		return model;

	};

	return {
		restore() {

			if ( own ) target.setupLightingModel = previous;
			else delete ( target as { setupLightingModel?: unknown } ).setupLightingModel;
			if ( ownKey ) target.customProgramCacheKey = previousKey;
			else delete ( target as { customProgramCacheKey?: unknown } ).customProgramCacheKey;

		},
	};

}
