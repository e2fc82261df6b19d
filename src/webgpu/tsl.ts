import { materialReference } from 'three/tsl';
import type { Material, Node } from 'three/webgpu';

/**
 * The node types the package's TSL code passes around, and the one place where a material is seen
 * as the node slots three's node materials have. @types/three r187 types TSL's nodes by what they
 * hold (`Node<'vec3'>`): Fn calls, select(), mix() and uniforms come back typed, so the TSL files
 * need no cast. The casts left, each with its reason, are here and in the few lines that name one.
 */

export type F = Node<'float'>;
export type V3 = Node<'vec3'>;
export type V4 = Node<'vec4'>;
export type M4 = Node<'mat4'>;
export type B = Node<'bool'>;

/** A colour uniform as the vec3 it is in the shader. The cast: the typings keep 'color' and 'vec3' apart, TSL does not. */
export function colorAsVec3( color: Node<'color'> ): V3 {

	return color as unknown as V3;

}

/** A material's reference to a float property. The cast: materialReference() is typed by no node type, whatever type it is given. */
export function materialFloat( name: string ): F {

	return materialReference( name, 'float' ) as unknown as F;

}

/**
 * A material as the node slots a binding sets (`envNode`, `backdropNode`…). The cast: `Material`
 * (what the package accepts) declares none of a node material's slots.
 */
export function slotsOf<Slots extends object>( material: Material ): Material & Slots {

	return material as unknown as Material & Slots;

}

/** The colour of a sampled vec4 node. The cast: a lookup built in an Fn comes back typed as a plain Node. */
export function rgbOf( node: Node ): V3 {

	return ( node as unknown as V4 ).rgb;

}

/**
 * A node material's slots by name, to save, set and put back. The cast: `Material` (what the
 * package accepts, the one type of every node material) declares none of a node material's slots,
 * and the slots taken over differ by material class.
 */
export function nodeSlots( material: Material ): Record<string, unknown> {

	return material as unknown as Record<string, unknown>;

}
