// Error messages describe a bad value by what it is, not by its class name (which bundlers minify).
import { Box3, CubeTexture, DataTexture, Mesh, MeshStandardMaterial, Texture, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { describeValue } from '../../src/core/utils/validation.js';

describe( 'describeValue', () => {

	it( 'names three.js objects by type or kind, strings as strings', () => {

		expect( describeValue( '256' ) ).toBe( 'the string \'256\'' );
		expect( describeValue( 256 ) ).toBe( 'number 256' );
		expect( describeValue( new MeshStandardMaterial() ) ).toBe( 'MeshStandardMaterial' );
		expect( describeValue( new Mesh() ) ).toBe( 'Mesh' );
		expect( describeValue( new CubeTexture() ) ).toBe( 'CubeTexture' );
		expect( describeValue( new DataTexture() ) ).toBe( 'DataTexture' );
		expect( describeValue( new Vector3() ) ).toBe( 'Vector3' );
		expect( describeValue( new Box3() ) ).toBe( 'Box3' );
		expect( describeValue( [ 1, 2 ] ) ).toBe( 'an array of 2' );
		expect( describeValue( () => 1 ) ).toBe( 'a function' );
		expect( describeValue( { a: 1 } ) ).toBe( 'Object' );

	} );

	it( 'survives minified class names (the renderers are told by their flags)', () => {

		// What a production bundle makes of three's classes: one- or two-letter names.
		class EF {

			isWebGPURenderer = true;

		}

		class r extends Texture {}
		const minifiedTexture = new r();
		expect( describeValue( new EF() ) ).toBe( 'WebGPURenderer (three/webgpu: use three-local-cubemap/webgpu)' );
		expect( describeValue( minifiedTexture ) ).toBe( 'Texture' );
		expect( describeValue( new ( class Xy {} )() ) ).toBe( 'an object' );
		// The negative control: a class name of three letters or more is a real name and is kept.
		expect( describeValue( new ( class Probe {} )() ) ).toBe( 'Probe' );

	} );

} );
