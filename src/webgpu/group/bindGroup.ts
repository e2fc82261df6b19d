import type { Material, Node } from 'three/webgpu';
import { fail } from '../../core/utils/validation.js';
import { reportUnbound } from '../../core/probe/disposeWarning.js';
import { GroupNodes } from './groupNodes.js';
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

type EnvNoded = Material & { envNode: Node | null };

const WHERE = 'applyLocalCubemap (WebGPU)';
const groupBindings = new WeakMap<Material, GroupBinding>();

/** Whether `value` is a group of this entry. */
export function isNodeLocalCubemapGroup( value: unknown ): value is LocalCubemapGroup {

	return !! value && ( value as LocalCubemapGroup ).isNodeLocalCubemapGroup === true;

}

/**
 * applyLocalCubemap( material, group ) of this entry (options already validated): the material's
 * envNode becomes the TSL blend of the group's selected probes (GroupNodes). A PBR material bound
 * before the probes' first capture gets it at that capture (one build), as with one probe.
 */
export function bindGroup( material: Material, group: LocalCubemapGroup, pbr: boolean, reflections: boolean ): void {

	if ( group.probes.length === 0 ) fail( WHERE, 'the LocalCubemapGroup has no probes' );
	const target = material as unknown as EnvNoded;
	const nodes = new GroupNodes( group, material, pbr );
	const blend = () => reflections && nodes.ready ? ( pbr ? nodes.environmentNode() : nodes.mirrorColor() ) : null;
	const binding: GroupBinding = {
		group,
		nodes,
		envNode: target.envNode,
		ownEnvNode: Object.prototype.hasOwnProperty.call( material, 'envNode' ),
		onUpdate: () => nodes.refresh(),
		onCapture: () => {

			nodes.refresh();
			if ( target.envNode !== binding.envNode ) return;
			const envNode = blend();
			if ( envNode ) {

				target.envNode = envNode;
				material.needsUpdate = true;

			}

		},
		onDispose: () => {

			reportUnbound( group, material );
			unbindGroup( material );

		},
		onMaterialDispose: () => unbindGroup( material ),
	};

	const envNode = blend();
	if ( envNode ) target.envNode = envNode;
	groupBindings.set( material, binding );
	group.addEventListener( 'update', binding.onUpdate );
	group.addEventListener( 'capture', binding.onCapture );
	group.addEventListener( 'dispose', binding.onDispose );
	material.addEventListener( 'dispose', binding.onMaterialDispose );
	material.needsUpdate = true;

}

/** Undoes bindGroup(); false when the material is not bound to a group. */
export function unbindGroup( material: Material ): boolean {

	const binding = groupBindings.get( material );
	if ( ! binding ) return false;
	const target = material as unknown as EnvNoded;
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
