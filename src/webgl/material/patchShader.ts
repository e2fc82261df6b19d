import type { Material, WebGLProgramParametersWithUniforms } from 'three';
import { fail } from '../../core/utils/validation.js';
import {
	CHUNK_PREFIX, ENVMAP_CHUNK, ENVMAP_PHYSICAL_CHUNK, GROUP_ENVMAP_CHUNK, GROUP_ENVMAP_PHYSICAL_CHUNK, SHADOW_LIGHTS_CHUNK,
} from '../shaders/registry.js';
import { replaceInclude as replaceIncludeLine } from '../shaders/patch.js';
import { WHERE, type BindingPlan } from './bindingPlan.js';

/** One stage's source being patched, with what an error names: the stage and the material. */
interface Stage {
	source: string;
	name: 'vertex' | 'fragment';
	material: Material;
}

/** Replaces `#include <include>` of the stage; a missing line (another onBeforeCompile removed it) is named. */
function replace( stage: Stage, include: string, replacement: string ): void {

	stage.source = replaceIncludeLine( stage.source, include, replacement,
		( line ) => fail( WHERE, `the ${stage.name} shader of ${stage.material.type} has no ${line} to extend; another onBeforeCompile removed it` ) );

}

function patchVertex( stage: Stage ): void {

	replace( stage, 'common', `#include <common>\n#include <${CHUNK_PREFIX}pars_vertex>` );
	replace( stage, 'worldpos_vertex', `#include <worldpos_vertex>\n#include <${CHUNK_PREFIX}vertex>` );

}

/** The declarations, and three's envMap lookup replaced by the corrected one (a group's blend when the group gives the reflections). */
function patchEnvironment( stage: Stage, plan: BindingPlan ): void {

	const grouped = plan.slots !== null;
	const groupPars = grouped ? `\n#include <${CHUNK_PREFIX}group_pars_fragment>\n#include <${CHUNK_PREFIX}group_reflection_pars_fragment>` : '';
	replace( stage, 'envmap_common_pars_fragment', `#include <${CHUNK_PREFIX}pars_fragment>\n#include <envmap_common_pars_fragment>\n#include <${CHUNK_PREFIX}mirror_pars_fragment>${groupPars}\n#include <${CHUNK_PREFIX}refraction_pars_fragment>` );
	const groupLookups = grouped && plan.options.reflections;
	if ( plan.kind === 'physical' ) replace( stage, 'envmap_physical_pars_fragment', `#include <${groupLookups ? GROUP_ENVMAP_PHYSICAL_CHUNK : ENVMAP_PHYSICAL_CHUNK}>` );
	else replace( stage, 'envmap_fragment', `#include <${groupLookups ? GROUP_ENVMAP_CHUNK : ENVMAP_CHUNK}>` );

}

function patchShadows( stage: Stage ): void {

	replace( stage, 'lights_pars_begin', `#include <lights_pars_begin>\n#include <${CHUNK_PREFIX}shadow_pars_fragment>` );
	replace( stage, 'lights_fragment_begin', `#include <${SHADOW_LIGHTS_CHUNK}>` );

}

/** Splices the plan's chunks into the shader three is about to compile for the material. */
export function patchShader( shader: WebGLProgramParametersWithUniforms, material: Material, plan: BindingPlan ): void {

	const vertex: Stage = { source: shader.vertexShader, name: 'vertex', material };
	patchVertex( vertex );
	const fragment: Stage = { source: shader.fragmentShader, name: 'fragment', material };
	patchEnvironment( fragment, plan );
	if ( plan.refraction && plan.kind === 'physical' ) {

		replace( fragment, 'transmission_fragment', `#include <transmission_fragment>\n#include <${CHUNK_PREFIX}refraction_physical_fragment>` );

	}

	if ( plan.options.shadows.length > 0 ) patchShadows( fragment );
	shader.vertexShader = vertex.source;
	shader.fragmentShader = fragment.source;

}
