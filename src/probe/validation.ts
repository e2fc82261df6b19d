import type { Box3, Matrix4, Vector3 } from 'three';

/** Errors name the class and the argument so a user finds the bad value at once. */
export function fail( where: string, message: string ): never {

	throw new Error( `three-local-cubemap: ${where}: ${message}` );

}

export function assertFiniteVector( where: string, name: string, v: Vector3 | undefined ): asserts v is Vector3 {

	if ( ! v || ( v as Vector3 ).isVector3 !== true ) fail( where, `${name} must be a THREE.Vector3, got ${describe( v )}` );
	if ( ! Number.isFinite( v.x ) || ! Number.isFinite( v.y ) || ! Number.isFinite( v.z ) ) {

		fail( where, `${name} has a non-finite component (${v.x}, ${v.y}, ${v.z})` );

	}

}

export function assertValidBox( where: string, box: Box3 | undefined ): asserts box is Box3 {

	if ( ! box || ( box as Box3 ).isBox3 !== true ) fail( where, `box must be a THREE.Box3, got ${describe( box )}` );
	// new Box3() is "empty" as three defines it: min +Infinity, max -Infinity.
	if ( box.isEmpty() && box.min.x === Infinity ) fail( where, 'box is empty or inverted: an empty Box3 (new Box3() with nothing expanded into it)' );
	assertFiniteVector( where, 'box.min', box.min );
	assertFiniteVector( where, 'box.max', box.max );
	if ( box.max.x <= box.min.x || box.max.y <= box.min.y || box.max.z <= box.min.z ) {

		fail( where, `box is empty or inverted: min (${box.min.x}, ${box.min.y}, ${box.min.z}) must be below max (${box.max.x}, ${box.max.y}, ${box.max.z}) on every axis` );

	}

}

export function assertInvertibleMatrix( where: string, name: string, m: Matrix4 ): void {

	if ( ! m || ( m as unknown as { isMatrix4?: boolean } ).isMatrix4 !== true ) fail( where, `${name} must be a THREE.Matrix4, got ${describe( m )}` );
	if ( ! m.elements.every( Number.isFinite ) ) fail( where, `${name} has non-finite elements` );
	if ( Math.abs( m.determinant() ) < 1e-12 ) fail( where, `${name} is singular (determinant 0): the box would collapse` );

}

export function describe( value: unknown ): string {

	if ( value === null ) return 'null';
	if ( value === undefined ) return 'undefined';
	if ( typeof value === 'object' ) {

		const o = value as { type?: unknown; constructor?: { name?: string } };
		return typeof o.type === 'string' ? o.type : ( o.constructor?.name ?? 'object' );

	}

	return `${typeof value} ${String( value )}`;

}
