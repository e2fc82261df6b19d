import type { Box3, Matrix4, Vector3 } from 'three';
import { LocalCubemapError } from '../errors.js';

/** Errors name the class and the argument so a user finds the bad value at once. */
export function fail( where: string, message: string ): never {

	throw new LocalCubemapError( where, message );

}

export function assertFiniteVector( where: string, name: string, v: Vector3 | undefined ): asserts v is Vector3 {

	if ( ! v || ( v as Vector3 ).isVector3 !== true ) fail( where, `${name} must be a THREE.Vector3, got ${describeValue( v )}` );
	if ( ! Number.isFinite( v.x ) || ! Number.isFinite( v.y ) || ! Number.isFinite( v.z ) ) {

		fail( where, `${name} has a non-finite component (${v.x}, ${v.y}, ${v.z})` );

	}

}

/** `name` says which box in the messages (a probe's box, its influence…). */
export function assertValidBox( where: string, box: Box3 | undefined, name = 'box' ): asserts box is Box3 {

	if ( ! box || ( box as Box3 ).isBox3 !== true ) fail( where, `${name} must be a THREE.Box3, got ${describeValue( box )}` );
	// new Box3() is "empty" as three defines it: min +Infinity, max -Infinity.
	if ( box.isEmpty() && box.min.x === Infinity ) fail( where,
		`${name} is empty or inverted: an empty Box3 (new Box3() with nothing expanded into it)` );
	assertFiniteVector( where, `${name}.min`, box.min );
	assertFiniteVector( where, `${name}.max`, box.max );
	const { min, max } = box;
	if ( max.x < min.x || max.y < min.y || max.z < min.z ) {

		fail( where, `${name} is empty or inverted: min (${min.x}, ${min.y}, ${min.z}) must be below max (${max.x}, ${max.y}, ${max.z}) on ` +
			'every axis' );

	}

	// A plane's box (zero thickness on an axis) has no inside for the correction to trace in.
	const flat = ( [ 'x', 'y', 'z' ] as const ).filter( ( axis ) => max[ axis ] === min[ axis ] );
	if ( flat.length > 0 ) {

		fail( where, `${name} is flat: zero thickness along ${flat.join( ' and ' )} (min (${min.x}, ${min.y}, ${min.z}), max (${max.x}, ` +
			`${max.y}, ${max.z})); a proxy box needs volume, give it some thickness on every axis` );

	}

}

export function assertInvertibleMatrix( where: string, name: string, m: Matrix4 ): void {

	if ( ! m || ( m as unknown as { isMatrix4?: boolean } ).isMatrix4 !== true ) fail( where,
		`${name} must be a THREE.Matrix4, got ${describeValue( m )}` );
	if ( ! m.elements.every( Number.isFinite ) ) fail( where, `${name} has non-finite elements` );
	if ( Math.abs( m.determinant() ) < 1e-12 ) fail( where, `${name} is singular (determinant 0): the box would collapse` );

}

/**
 * Rejects keys an options object should not have (a typo such as `resolutoin` would otherwise be
 * ignored silently). `what` names the object in the message, e.g. "option" or "shadows[0]".
 */
export function assertKnownKeys( where: string, what: string, options: object, known: readonly string[] ): void {

	for ( const key of Object.keys( options ) ) {

		if ( ! known.includes( key ) ) fail( where, `${what} has unknown key "${key}" (known: ${known.join( ', ' )})` );

	}

}

/** A short description of a bad value for error messages: its three.js type, class, or type and value. */
export function describeValue( value: unknown ): string {

	if ( value === null ) return 'null';
	if ( value === undefined ) return 'undefined';
	if ( typeof value === 'object' ) {

		const o = value as { type?: unknown; constructor?: { name?: string } };
		return typeof o.type === 'string' ? o.type : ( o.constructor?.name ?? 'object' );

	}

	return `${typeof value} ${String( value )}`;

}
