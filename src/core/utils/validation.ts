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

/** three.js kinds told by their `is…` flags, most specific first (class names are minified in bundles). */
const KINDS: ReadonlyArray<readonly [ string, string ]> = [
	[ 'isWebGPURenderer', 'WebGPURenderer (three/webgpu: use three-local-cubemap/webgpu)' ],
	[ 'isWebGLRenderer', 'WebGLRenderer (use three-local-cubemap, the main entry)' ],
	[ 'isCubeTexture', 'CubeTexture' ], [ 'isDataArrayTexture', 'DataArrayTexture' ], [ 'isData3DTexture', 'Data3DTexture' ],
	[ 'isDataTexture', 'DataTexture' ], [ 'isCompressedTexture', 'CompressedTexture' ], [ 'isCanvasTexture', 'CanvasTexture' ],
	[ 'isVideoTexture', 'VideoTexture' ], [ 'isDepthTexture', 'DepthTexture' ], [ 'isTexture', 'Texture' ],
	[ 'isWebGLCubeRenderTarget', 'WebGLCubeRenderTarget' ], [ 'isCubeRenderTarget', 'CubeRenderTarget' ],
	[ 'isWebGLRenderTarget', 'WebGLRenderTarget' ], [ 'isRenderTarget', 'RenderTarget' ],
	[ 'isVector2', 'Vector2' ], [ 'isVector3', 'Vector3' ], [ 'isVector4', 'Vector4' ], [ 'isQuaternion', 'Quaternion' ],
	[ 'isEuler', 'Euler' ], [ 'isMatrix3', 'Matrix3' ], [ 'isMatrix4', 'Matrix4' ], [ 'isBox3', 'Box3' ], [ 'isSphere', 'Sphere' ],
	[ 'isColor', 'Color' ], [ 'isPlane', 'Plane' ],
];

/**
 * A short description of a bad value for error messages: a three.js object by its type or kind (not
 * its class name, which bundlers minify), a string quoted as a string, anything else by type and value.
 */
export function describeValue( value: unknown ): string {

	if ( value === null ) return 'null';
	if ( value === undefined ) return 'undefined';
	if ( typeof value === 'string' ) return `the string '${value.length > 40 ? value.slice( 0, 40 ) + '…' : value}'`;
	if ( typeof value === 'function' ) return 'a function';
	if ( Array.isArray( value ) ) return `an array of ${value.length}`;
	if ( typeof value === 'object' ) return describeObject( value as Record<string, unknown> );
	return `${typeof value} ${String( value )}`;

}

function describeObject( o: Record<string, unknown> ): string {

	// Object3D, Material, BufferGeometry, Light, Camera… carry their class's name as `type`.
	if ( typeof o.type === 'string' && o.type.length > 0 ) return o.type;
	for ( const [ flag, name ] of KINDS ) if ( o[ flag ] === true ) return name;
	const name = ( o.constructor as { name?: string } | undefined )?.name;
	// A name of one or two letters is a bundler's; it would only mislead.
	return name && name.length > 2 ? name : 'an object';

}
