import { Box3, Matrix4, Quaternion, Vector3, type Object3D } from 'three';
import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';

/**
 * The probes a glTF scene carries, read from its nodes into plain descriptions (no renderer, no
 * texture): each front-end's GLTFLoader plugin makes its LocalCubemap from them.
 *
 * The convention (glTF `extras`, what Blender writes from an object's custom properties), version 1:
 * - a **probe** is a node with `extras.localCubemap = { version: 1, resolution?, blendDistance?,
 *   priority?, near?, far?, distanceRoughness? }`; its projection box is the node's unit cube
 *   (−1…1 on each axis, a Blender cube empty of display size 1) under the node's world transform,
 *   so the object's scale is the box's half size and its rotation the box's orientation;
 * - its **capture point** C is a child node with `extras.localCubemap = { version: 1, role: 'capture' }`
 *   (its world position; default: the box's centre);
 * - its **influence** (where it applies in a group) is a child node with `role: 'influence'`, a
 *   unit cube as the probe's, aligned with the probe's box (default: the box).
 */

/** The extras key of the convention. */
export const LOCAL_CUBEMAP_EXTRAS = 'localCubemap';
/** The version of the convention this release reads. */
export const LOCAL_CUBEMAP_EXTRAS_VERSION = 1;

const PROBE_KEYS = [ 'version', 'role', 'resolution', 'blendDistance', 'priority', 'near', 'far', 'distanceRoughness' ] as const;
const MARKER_KEYS = [ 'version', 'role' ] as const;
const ROLES = [ 'probe', 'capture', 'influence' ] as const;

/** A probe of a glTF scene, ready for `new LocalCubemap( … )` (the texture aside). */
export interface GLTFProbeDescription {
	/** The node's name, as the file spells it ('' when it has none). */
	name: string;
	/** The object GLTFLoader made of the probe's node. */
	object: Object3D;
	position: Vector3;
	/** World space when the node is not rotated (boxMatrix identity), else the box space of boxMatrix. */
	box: Box3;
	boxMatrix: Matrix4;
	influence: Box3 | null;
	blendDistance: number;
	priority: number;
	resolution: number | undefined;
	near: number | undefined;
	far: number | undefined;
	distanceRoughness: number;
}

/** How messages name a node: `node "Kitchen"`, or its object's kind when it has no name. */
export function nodeName( object: Object3D ): string {

	const name = ( object.userData as { name?: unknown } ).name ?? object.name;
	return typeof name === 'string' && name.length > 0 ? `node "${name}"` : `an unnamed node (${object.type})`;

}

const EPSILON = 1e-5;

/**
 * A box given as a node frame: `matrix` (node → world) scales the half extents `half`. A frame
 * without rotation gives a world box (the shaders' fast path); a rotated one a box in the space of
 * a rigid boxMatrix. Shear (a rotated parent scaled unevenly) and mirroring have no box: refused.
 */
export function boxFromFrame( where: string, matrix: Matrix4, half: Vector3 ): { box: Box3; boxMatrix: Matrix4 } {

	const e = matrix.elements;
	const lengths = [ 0, 4, 8 ].map( ( i ) => Math.hypot( e[ i ], e[ i + 1 ], e[ i + 2 ] ) );
	const flat = ( [ 'x', 'y', 'z' ] as const ).filter( ( _, i ) => ! ( lengths[ i ] * half.getComponent( i ) > EPSILON ) );
	if ( flat.length > 0 ) fail( where, `its box is flat: scale ${flat.join( ' and ' )} is 0; a proxy box needs volume on every axis` );
	if ( matrix.determinant() < 0 ) fail( where, 'its world transform mirrors (a negative scale): a proxy box cannot be mirrored; use positive scales' );
	const position = new Vector3(), rotation = new Quaternion(), scale = new Vector3();
	matrix.decompose( position, rotation, scale );
	const recomposed = new Matrix4().compose( position, rotation, scale );
	if ( ! recomposed.elements.every( ( x, i ) => Math.abs( x - e[ i ] ) <= EPSILON * ( 1 + Math.abs( x ) ) ) ) {

		fail( where, 'its world transform shears (a rotated child of an unevenly scaled parent): a box needs rotation, scale and position only; ' +
			'apply the parent\'s scale or unparent the node' );

	}

	const size = half.clone().multiply( scale );
	const aligned = Math.abs( Math.abs( rotation.w ) - 1 ) <= EPSILON;
	if ( aligned ) return { box: new Box3( position.clone().sub( size ), position.clone().add( size ) ), boxMatrix: new Matrix4() };
	return { box: new Box3( size.clone().negate(), size ), boxMatrix: new Matrix4().compose( position, rotation, new Vector3( 1, 1, 1 ) ) };

}

interface Extras { version?: unknown; role?: unknown; [ key: string ]: unknown }

function extrasOf( object: Object3D ): Extras | undefined {

	return ( object.userData as Record<string, unknown> )[ LOCAL_CUBEMAP_EXTRAS ] as Extras | undefined;

}

function roleOf( where: string, extras: unknown ): typeof ROLES[ number ] {

	if ( ! extras || typeof extras !== 'object' || Array.isArray( extras ) ) {

		fail( where, `extras.${LOCAL_CUBEMAP_EXTRAS} must be an object { version: 1, … }, got ${describeValue( extras )}` );

	}

	const { version, role = 'probe' } = extras as Extras;
	if ( version !== LOCAL_CUBEMAP_EXTRAS_VERSION ) {

		fail( where, `extras.${LOCAL_CUBEMAP_EXTRAS}.version is ${describeValue( version )}; this release reads version 1 (give version: 1)` );

	}

	if ( ! ROLES.includes( role as typeof ROLES[ number ] ) ) fail( where, `extras.${LOCAL_CUBEMAP_EXTRAS}.role is ${describeValue( role )}; ` +
		`known roles: ${ROLES.join( ', ' )} (no role: a probe)` );
	assertKnownKeys( where, `extras.${LOCAL_CUBEMAP_EXTRAS}`, extras, role === 'probe' ? PROBE_KEYS : MARKER_KEYS );
	return role as typeof ROLES[ number ];

}

function optionalNumber( where: string, extras: Extras, key: string, check: ( x: number ) => boolean, what: string ): number | undefined {

	const value = extras[ key ];
	if ( value === undefined ) return undefined;
	if ( typeof value !== 'number' || ! Number.isFinite( value ) || ! check( value ) ) {

		fail( where, `extras.${LOCAL_CUBEMAP_EXTRAS}.${key} must be ${what}, got ${describeValue( value )}` );

	}

	return value;

}

/** The one child of `probe` with `role`, or null; two are refused. */
function markerChild( where: string, probe: Object3D, role: string ): Object3D | null {

	const found = probe.children.filter( ( child ) => {

		const extras = extrasOf( child );
		return extras !== undefined && roleOf( `${where} child ${nodeName( child )}`, extras ) === role;

	} );
	if ( found.length > 1 ) fail( where, `has ${found.length} children with role "${role}" (${found.map( nodeName ).join( ', ' )}); give it one` );
	return found[ 0 ] ?? null;

}

/** The influence child's box in the probe's box space: it must be aligned with the probe's box. */
function influenceBox( where: string, child: Object3D, boxMatrix: Matrix4 ): Box3 {

	const local = boxMatrix.clone().invert().multiply( child.matrixWorld );
	const { box, boxMatrix: turned } = boxFromFrame( `${where} influence ${nodeName( child )}`, local, new Vector3( 1, 1, 1 ) );
	if ( ! turned.equals( new Matrix4() ) ) {

		fail( where, `influence ${nodeName( child )} is rotated against the probe's box: an influence box has the box's orientation; ` +
			'clear its rotation relative to the probe' );

	}

	return box;

}

function describeProbe( object: Object3D, extras: Extras ): GLTFProbeDescription {

	const where = nodeName( object );
	const resolution = optionalNumber( where, extras, 'resolution', ( x ) => Number.isInteger( x ) && x >= 1, 'a positive integer (the face size)' );
	const blendDistance = optionalNumber( where, extras, 'blendDistance', ( x ) => x >= 0, 'a number >= 0' ) ?? 0;
	const priority = optionalNumber( where, extras, 'priority', () => true, 'a finite number' ) ?? 0;
	const near = optionalNumber( where, extras, 'near', ( x ) => x > 0, 'a number > 0' );
	const far = optionalNumber( where, extras, 'far', ( x ) => x > ( near ?? 0.05 ), `a number above near (${near ?? 0.05})` );
	const distanceRoughness = optionalNumber( where, extras, 'distanceRoughness', ( x ) => x >= 0 && x <= 1, 'a number from 0 to 1' ) ?? 0;

	const { box, boxMatrix } = boxFromFrame( where, object.matrixWorld, new Vector3( 1, 1, 1 ) );
	const capture = markerChild( where, object, 'capture' );
	const position = new Vector3().setFromMatrixPosition( ( capture ?? object ).matrixWorld );
	const local = position.clone().applyMatrix4( boxMatrix.clone().invert() );
	if ( ! box.containsPoint( local ) ) {

		fail( where, `its capture point${capture ? ` ${nodeName( capture )}` : ''} at (${position.x}, ${position.y}, ${position.z}) lies outside ` +
			'its box: move the capture empty inside the probe\'s cube' );

	}

	const influenceChild = markerChild( where, object, 'influence' );
	const influence = influenceChild ? influenceBox( where, influenceChild, boxMatrix ) : null;
	const name = ( object.userData as { name?: string } ).name ?? object.name;
	return { name, object, position, box, boxMatrix, influence, blendDistance, priority, resolution, near, far, distanceRoughness };

}

/**
 * Every probe under `root` by the extras convention (see above), in traversal order. Call after
 * the scene's world matrices are current (the plugin updates them). A capture or influence node
 * that is not a probe's child, and anything malformed, is refused with a message naming the node.
 */
export function readProbeExtras( root: Object3D ): GLTFProbeDescription[] {

	root.updateMatrixWorld( true );
	const probes: GLTFProbeDescription[] = [];
	root.traverse( ( object ) => {

		const extras = extrasOf( object );
		if ( extras === undefined ) return;
		const role = roleOf( nodeName( object ), extras );
		if ( role === 'probe' ) {

			probes.push( describeProbe( object, extras ) );
			return;

		}

		const parent = object.parent;
		const parentExtras = parent ? extrasOf( parent ) : undefined;
		if ( ! parent || parentExtras === undefined || roleOf( nodeName( parent ), parentExtras ) !== 'probe' ) {

			fail( nodeName( object ), `has role "${role}" but its parent ${parent ? nodeName( parent ) : '(none)'} is not a probe: ` +
				'make it a child of the probe\'s node' );

		}

	} );
	return probes;

}

function box3( value: unknown ): { min: number[]; max: number[] } | null {

	return value instanceof Box3 ? { min: value.min.toArray(), max: value.max.toArray() } : null;

}

/** A description as plain JSON (tests and the bake command compare and print it). */
export function describeProbeJSON( probe: GLTFProbeDescription ): object {

	return {
		name: probe.name, position: probe.position.toArray(), box: box3( probe.box ), boxMatrix: [ ...probe.boxMatrix.elements ],
		influence: box3( probe.influence ), blendDistance: probe.blendDistance, priority: probe.priority,
		resolution: probe.resolution ?? null, near: probe.near ?? null, far: probe.far ?? null, distanceRoughness: probe.distanceRoughness,
	};

}
