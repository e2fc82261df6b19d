import { Box3, Color, Matrix3, Matrix4, Quaternion, Vector2, Vector3, Vector4 } from 'three';
import { useContext } from 'react';
import { context as fiberContext } from '@react-three/fiber';
import { LocalCubemapError } from '../core/errors.js';
import { describeValue, fail } from '../core/utils/validation.js';

/** A point as R3F props take it: a Vector3, or its `[ x, y, z ]`. */
export type VectorProp = Vector3 | readonly [ number, number, number ];
/** A box as a Box3, or its `[ min, max ]` corners. */
export type BoxProp = Box3 | readonly [ readonly [ number, number, number ], readonly [ number, number, number ] ];

/** How the components' errors name them: `<LocalCubemap>`. */
export const tag = ( component: string ): string => `<${component}>`;

/**
 * Runs a call of the main entry for a component: a refusal keeps the entry's reason (the same
 * words as the vanilla call) and names the component instead of the class.
 */
export function asComponent<T>( component: string, call: () => T ): T {

	try {

		return call();

	} catch ( error ) {

		if ( error instanceof LocalCubemapError ) fail( tag( component ), error.reason );
		throw error;

	}

}

/** Refuses a component used outside R3F's `<Canvas>` (before R3F's own hooks would throw theirs). */
export function useInsideCanvas( component: string ): void {

	if ( ! useContext( fiberContext ) ) {

		fail( tag( component ), 'must be inside @react-three/fiber\'s <Canvas> (it needs the Canvas\'s renderer and scene)' );

	}

}

const isTuple = ( value: unknown, length: number ): value is readonly unknown[] => Array.isArray( value ) && value.length === length;

/** A VectorProp as a Vector3 (anything else is handed on as is: the main entry's check names it). */
export function toVector( value: VectorProp | undefined ): Vector3 | undefined {

	if ( isTuple( value, 3 ) && value.every( ( v ) => typeof v === 'number' ) ) return new Vector3( ...( value as [ number, number, number ] ) );
	return value as Vector3 | undefined;

}

/** A BoxProp as a Box3 (anything else is handed on as is). */
export function toBox( value: BoxProp | undefined ): Box3 | undefined {

	if ( isTuple( value, 2 ) ) {

		const [ min, max ] = value as readonly unknown[];
		if ( isTuple( min, 3 ) && isTuple( max, 3 ) ) return new Box3( toVector( min as VectorProp ), toVector( max as VectorProp ) );

	}

	return value as Box3 | undefined;

}

/** A prop that must be a non-negative number or Infinity (`frames`). */
export function checkFrames( component: string, frames: unknown ): number {

	if ( typeof frames !== 'number' || ! ( frames >= 0 ) || ( Number.isFinite( frames ) && ! Number.isInteger( frames ) ) ) {

		fail( tag( component ), `frames must be a whole number of frames >= 0 or Infinity, got ${describeValue( frames )}` );

	}

	return frames;

}

/**
 * Whether two prop values say the same thing: plain objects and arrays by their contents, anything
 * three's maths (Vector3, Box3, Matrix4, Color) by value, anything else (lights, textures,
 * functions) by identity: an inline `{ ior: 1.5 }` or `[ 0, 1, 0 ]` changes nothing.
 */
export function sameValue( a: unknown, b: unknown ): boolean {

	if ( Object.is( a, b ) ) return true;
	if ( isMathValue( a ) && isMathValue( b ) ) return a.constructor === b.constructor && a.equals( b );
	if ( Array.isArray( a ) && Array.isArray( b ) ) return a.length === b.length && a.every( ( v, i ) => sameValue( v, b[ i ] ) );
	if ( ! isPlain( a ) || ! isPlain( b ) ) return false;
	const keys = Object.keys( a );
	return keys.length === Object.keys( b ).length && keys.every( ( key ) => sameValue( a[ key ], b[ key ] ) );

}

const MATH_TYPES = [ Vector2, Vector3, Vector4, Matrix3, Matrix4, Box3, Color, Quaternion ];

function isMathValue( value: unknown ): value is { equals( other: unknown ): boolean } {

	return MATH_TYPES.some( ( type ) => value instanceof type );

}

function isPlain( value: unknown ): value is Record<string, unknown> {

	if ( value === null || typeof value !== 'object' ) return false;
	const prototype = Object.getPrototypeOf( value );
	return prototype === Object.prototype || prototype === null;

}
