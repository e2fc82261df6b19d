// The shadow oracles' negative control, injected from the tests (it does not ship in the chunk):
// the shadow lookup along the raw direction to the light, as if every fragment stood at C.
import type { Material, WebGLProgramParametersWithUniforms, WebGLRenderer } from 'three';
import { localcubemap_shadow_pars_fragment } from 'three-local-cubemap/shaders';
import { patchAtAnchor, replaceInclude } from '../../../src/webgl/shaders/patch.js';

const CORRECTED_LOOKUP = 'vec3 lookup = exitPoint - probe.position;';

const fail = ( where: string ) => ( anchor: string ): never => {

	throw new Error( `uncorrected shadow control: ${where} has no ${anchor}; the control no longer matches the shadow chunk, update ` +
		'tests/browser/pages/uncorrectedShadows.ts' );

};

/** The shadow chunk with the corrected lookup direction replaced by the light direction. */
const UNCORRECTED_CHUNK = patchAtAnchor( localcubemap_shadow_pars_fragment, CORRECTED_LOOKUP,
	() => 'vec3 lookup = toLight; // test-only negative control', fail( 'localcubemap_shadow_pars_fragment' ) );

interface Saved {
	onBeforeCompile: Material[ 'onBeforeCompile' ];
	customProgramCacheKey: Material[ 'customProgramCacheKey' ];
}

const saved = new WeakMap<Material, Saved>();

/**
 * Switches a shadowed material (bound by applyLocalCubemap) to the uncorrected lookup and back.
 * The program cache key changes with it, so three compiles (or finds) the other program.
 */
export function setUncorrectedShadows( material: Material, on: boolean ): void {

	const previous = saved.get( material );
	if ( on && ! previous ) {

		const own = { onBeforeCompile: material.onBeforeCompile, customProgramCacheKey: material.customProgramCacheKey };
		saved.set( material, own );
		material.onBeforeCompile = function ( this: Material, shader: WebGLProgramParametersWithUniforms, renderer: WebGLRenderer ) {

			own.onBeforeCompile.call( this, shader, renderer );
			shader.fragmentShader = replaceInclude( shader.fragmentShader, 'localcubemap_shadow_pars_fragment', UNCORRECTED_CHUNK,
				fail( `the fragment shader of ${material.type}` ) );

		};

		material.customProgramCacheKey = function ( this: Material ) {

			return `${own.customProgramCacheKey.call( this )}|uncorrected-shadow-control`;

		};

	} else if ( ! on && previous ) {

		material.onBeforeCompile = previous.onBeforeCompile;
		material.customProgramCacheKey = previous.customProgramCacheKey;
		saved.delete( material );

	}

	material.needsUpdate = true;

}
