// What a refused applyLocalCubemap must leave as it was, on either entry: a flat list of named
// values compared by identity, so a replaced hook, envMap, envNode, define or listener shows by name.
import { Color, PointLight, ShaderLib, type Material, type WebGLProgramParametersWithUniforms } from 'three';
import { expect } from 'vitest';

export type State = Array<[ string, unknown ]>;

/** applyLocalCubemap options each entry refuses by name (the same message on both). */
export function badMaterialOptions( light: PointLight ): unknown[] {

	return [
		null, { reflection: true }, { reflections: 1 }, { refraction: 1.5 }, { refraction: { ior: 1 } },
		{ refraction: { ior: 1.5, thickness: - 1 } }, { refraction: { ior: 1.5, dispersion: Number.NaN } },
		{ refraction: { ior: 1.5, absorption: 0.5 } }, { refraction: { ior: 1.5, absorption: new Color( 2, 0, 0 ) } },
		{ refraction: { ior: 1.5, iorr: 2 } },
		{ shadows: {} }, { shadows: [ { light: 'sun', softness: 1 } ] }, { shadows: [ { light, softness: - 1 } ] },
		{ shadows: [ { light, softness: Number.NaN } ] }, { shadows: [ { light, softness: 1, soft: 2 } ] },
		{ shadows: [ { light, softness: 1 }, { light, softness: 2 } ] },
	];

}

/** Options as a test name: a light by its type. */
export function optionsLabel( options: unknown ): string {

	return JSON.stringify( options, ( _, value ) => value instanceof PointLight ? 'PointLight' : value );

}

/** Every listener of an EventDispatcher (a probe, a group, a material), by event type and position. */
export function listenerState( name: string, dispatcher: object ): State {

	const listeners = ( dispatcher as { _listeners?: Record<string, unknown[]> } )._listeners;
	if ( ! listeners ) return [[ `${name}._listeners`, undefined ]];
	return Object.keys( listeners ).sort().flatMap( ( type ): State => [
		[ `${name}.${type}.length`, listeners[ type ].length ],
		...listeners[ type ].map( ( listener, i ): [ string, unknown ] => [ `${name}.${type}[${i}]`, listener ] ),
	] );

}

/**
 * A material's own properties (each descriptor's value, getter and setter: a hook, envMap,
 * envNode, transmission taken over, the version), its defines' entries, its listeners and the
 * program key three reads (customProgramCacheKey()).
 */
export function materialState( material: object ): State {

	const state: State = [];
	for ( const key of Reflect.ownKeys( material ).map( String ).sort() ) {

		const descriptor = Object.getOwnPropertyDescriptor( material, key )!;
		state.push( [ `${key}.value`, descriptor.value ], [ `${key}.get`, descriptor.get ], [ `${key}.set`, descriptor.set ] );

	}

	const defines = ( material as { defines?: Record<string, unknown> } ).defines;
	for ( const key of Object.keys( defines ?? {} ).sort() ) state.push( [ `defines.${key}`, defines![ key ] ] );
	state.push( ...listenerState( 'material', material ) );
	state.push( [ 'customProgramCacheKey()', ( material as { customProgramCacheKey(): string } ).customProgramCacheKey() ] );
	return state;

}

const SHADER_OF: Record<string, keyof typeof ShaderLib> = {
	MeshBasicMaterial: 'basic', MeshLambertMaterial: 'lambert', MeshPhongMaterial: 'phong',
	MeshStandardMaterial: 'standard', MeshPhysicalMaterial: 'physical',
};

/** What three compiles for a material of the main entry: the patched sources and each uniform's value. */
export function webglProgramState( material: Material ): State {

	const lib = ShaderLib[ SHADER_OF[ material.type ] ];
	const source = { vertexShader: lib.vertexShader, fragmentShader: lib.fragmentShader, uniforms: {} };
	const shader = source as unknown as WebGLProgramParametersWithUniforms;
	material.onBeforeCompile( shader, {} as never );
	return [
		[ 'vertexShader', shader.vertexShader ], [ 'fragmentShader', shader.fragmentShader ],
		...Object.keys( shader.uniforms ).sort().map( ( name ): [ string, unknown ] => [ `uniforms.${name}`, shader.uniforms[ name ].value ] ),
	];

}

/** Asserts each named value is the same (Object.is) as before. */
export function expectSameState( after: State, before: State, what: string ): void {

	expect( after.map( ( [ name ] ) => name ), what ).toEqual( before.map( ( [ name ] ) => name ) );
	after.forEach( ( [ name, value ], i ) => expect( value, `${what}: ${name}` ).toBe( before[ i ][ 1 ] ) );

}

/** The message of what `call` throws, or '' when it does not. */
export function errorOf( call: () => unknown ): string {

	try {

		call();
		return '';

	} catch ( error ) {

		return ( error as Error ).message;

	}

}
