import type { Material, Node } from 'three/webgpu';
import { fail } from '../../core/utils/validation.js';
import { reportUnbound } from '../../core/probe/disposeWarning.js';
import { assertGroupBindsSomething, type ResolvedMaterialOptions } from '../../core/material/materialOptions.js';
import { GroupNodes } from './groupNodes.js';
import { slotsOf } from '../tsl.js';
import { warnUntilCaptured } from '../../core/warnings.js';
import type { LocalCubemapGroup } from './LocalCubemapGroup.js';

/** What binding a node material to a group changed, to put back exactly. */
interface GroupBinding {
	group: LocalCubemapGroup;
	nodes: GroupNodes;
	envNode: Node | null;
	ownEnvNode: boolean;
	onUpdate: () => void;
	onCapture: () => void;
	onDispose: () => void;
	onMaterialDispose: () => void;
}

/** The slot a binding sets. */
type EnvNodeSlot = { envNode: Node | null };

const WHERE = 'applyLocalCubemap (WebGPU)';
const groupBindings = new WeakMap<Material, GroupBinding>();

/**
 * What applyLocalCubemap( material, group, options ) refuses of a group, checked while planning
 * (before the material's binding is touched): what this entry's groups do not have yet, a binding
 * of nothing, a group with no probes.
 */
export function assertGroupBindable( group: LocalCubemapGroup, options: ResolvedMaterialOptions ): void {

	if ( options.shadows.length > 0 ) fail( WHERE, 'option shadows: soft shadows from a group are not in the WebGPU entry yet (see the README\'s feature table); bind one probe, or use the main entry (WebGLRenderer)' );
	if ( options.refraction ) fail( WHERE, 'option refraction: refraction from a group is not in the WebGPU entry yet (see the README\'s feature table); bind one probe, or use the main entry (WebGLRenderer)' );
	assertGroupBindsSomething( WHERE, options );
	if ( group.probes.length === 0 ) fail( WHERE, 'the LocalCubemapGroup has no probes' );

}

/**
 * applyLocalCubemap( material, group ) of this entry (planned: assertGroupBindable passed): the material's
 * envNode becomes the TSL blend of the group's selected probes (GroupNodes). A PBR material bound
 * before the probes' first capture gets it at that capture (one build), as with one probe.
 */
export function bindGroup( material: Material, group: LocalCubemapGroup, pbr: boolean, reflections: boolean ): void {

	const target = slotsOf<EnvNodeSlot>( material );
	const nodes = new GroupNodes( group, material, pbr );
	const blend = () => reflections && nodes.ready ? ( pbr ? nodes.environmentNode() : nodes.mirrorColor() ) : null;
	const binding: GroupBinding = {
		group,
		nodes,
		envNode: target.envNode,
		ownEnvNode: Object.prototype.hasOwnProperty.call( material, 'envNode' ),
		onUpdate: () => nodes.refresh(),
		onCapture: () => onGroupCapture( material, binding, blend ),
		onDispose: () => {

			reportUnbound( group, material );
			unbindGroup( material );

		},
		onMaterialDispose: () => unbindGroup( material ),
	};

	const envNode = blend();
	if ( envNode ) target.envNode = envNode;
	else if ( reflections && pbr ) warnUntilCaptured( WHERE, group, material, 'envNode',
		() => groupBindings.get( material ) === binding && target.envNode === binding.envNode, 'group' );
	groupBindings.set( material, binding );
	group.addEventListener( 'update', binding.onUpdate );
	group.addEventListener( 'capture', binding.onCapture );
	group.addEventListener( 'dispose', binding.onDispose );
	material.addEventListener( 'dispose', binding.onMaterialDispose );
	material.needsUpdate = true;

}

/** A capture refills the slots; a material still on its own envNode (PBR, waiting for the PMREMs) gets the blend. */
function onGroupCapture( material: Material, binding: GroupBinding, blend: () => Node | null ): void {

	binding.nodes.refresh();
	const target = slotsOf<EnvNodeSlot>( material );
	if ( target.envNode !== binding.envNode ) return;
	const envNode = blend();
	if ( envNode ) {

		target.envNode = envNode;
		material.needsUpdate = true;

	}

}

/** Undoes bindGroup(); false when the material is not bound to a group. */
export function unbindGroup( material: Material ): boolean {

	const binding = groupBindings.get( material );
	if ( ! binding ) return false;
	const target = slotsOf<EnvNodeSlot>( material );
	if ( binding.ownEnvNode ) target.envNode = binding.envNode;
	else delete ( target as { envNode?: Node | null } ).envNode;
	binding.group.removeEventListener( 'update', binding.onUpdate );
	binding.group.removeEventListener( 'capture', binding.onCapture );
	binding.group.removeEventListener( 'dispose', binding.onDispose );
	material.removeEventListener( 'dispose', binding.onMaterialDispose );
	groupBindings.delete( material );
	material.needsUpdate = true;
	return true;

}

/** The group a material is bound to, or null. */
export function boundGroup( material: Material ): LocalCubemapGroup | null {

	return groupBindings.get( material )?.group ?? null;

}
