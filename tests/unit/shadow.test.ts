import { describe, expect, it, vi } from 'vitest';
import {
	AmbientLight, Box3, CubeTexture, DirectionalLight, LinearFilter, MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial,
	MeshPhysicalMaterial, MeshStandardMaterial, PointLight, ShaderLib, SpotLight, Vector3, WebGLCubeRenderTarget,
	type Material, type WebGLProgramParametersWithUniforms,
} from 'three';
import { LocalCubemap, applyLocalCubemap, removeLocalCubemap, type LocalCubemapMaterial } from 'three-local-cubemap';
import { expand } from './glsl.js';
import { ShadowLightUniform } from '../../src/core/material/shadowLights.js';
import { maxMipLevel } from '../../src/core/utils/mipmaps.js';

const box = () => new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) );
const probe = () => new LocalCubemap( { position: new Vector3( 0.5, 1, 0.2 ), box: box(), resolution: 64 } );

const SHADER_OF: Record<string, string> = {
	MeshLambertMaterial: 'lambert', MeshPhongMaterial: 'phong', MeshStandardMaterial: 'standard', MeshPhysicalMaterial: 'physical',
};

function compile( material: Material ): WebGLProgramParametersWithUniforms {

	const lib = ShaderLib[ SHADER_OF[ material.type ] as keyof typeof ShaderLib ];
	const shader = { vertexShader: lib.vertexShader, fragmentShader: lib.fragmentShader,
		uniforms: {} } as unknown as WebGLProgramParametersWithUniforms;
	material.onBeforeCompile( shader, {} as never );
	return shader;

}

const LIT = [ MeshLambertMaterial, MeshPhongMaterial, MeshStandardMaterial, MeshPhysicalMaterial ];

describe( 'applyLocalCubemap shadows option', () => {

	for ( const Type of LIT ) {

		it( `patches ${Type.name}: every light loop multiplies in the cubemap visibility, after the pars`, () => {

			const light = new PointLight();
			const material = applyLocalCubemap( new Type(), probe(), { reflections: false, shadows: [ { light, softness: 1 } ] } );
			const shader = compile( material );
			const fragment = expand( shader.fragmentShader );
			expect( material.defines ).toMatchObject( { USE_LOCAL_CUBEMAP: '', LOCAL_CUBEMAP_SHADOWS: '1' } );
			expect( material.defines ).not.toHaveProperty( 'LOCAL_CUBEMAP_REFLECTION' );
			const calls = [
				'localCubemapPointLightVisibility( pointLight.position )', 'localCubemapSpotLightVisibility( spotLight.position, spotLight.direction )',
				'localCubemapDirectionalLightVisibility( directionalLight.direction )',
			];
			for ( const call of calls ) {

				expect( fragment ).toContain( `directLight.color *= ${call};` );
				// Declared before it is called.
				expect( fragment.indexOf( 'float localCubemapShadowVisibility(' ) ).toBeLessThan( fragment.indexOf( call ) );

			}

			// Before three's own shadow map and before the light is used.
			const point = fragment.indexOf( 'localCubemapPointLightVisibility( pointLight.position )' );
			expect( point ).toBeLessThan( fragment.indexOf( 'getPointShadow( pointShadowMap' ) );
			expect( shader.uniforms ).toHaveProperty( 'localCubemapShadowLights' );
			expect( shader.uniforms ).toHaveProperty( 'localCubemapShadowMap' );

		} );

	}

	it( 'keeps reflections by default alongside shadows', () => {

		const material = applyLocalCubemap( new MeshStandardMaterial(), probe(), { shadows: [ { light: new PointLight(), softness: 0 } ] } );
		expect( material.defines ).toHaveProperty( 'LOCAL_CUBEMAP_REFLECTION' );
		expect( material.defines ).toHaveProperty( 'LOCAL_CUBEMAP_SHADOWS', '1' );

	} );

	it( 'programs depend on the number of shadowed lights only', () => {

		const p = probe();
		type Shadows = Array<{ light: PointLight | SpotLight | DirectionalLight; softness: number }>;
		const key = ( shadows: Shadows ) => applyLocalCubemap( new MeshLambertMaterial(), p, { reflections: false, shadows } )
			.customProgramCacheKey();
		const a = new PointLight(), b = new SpotLight(), c = new DirectionalLight();
		expect( key( [ { light: a, softness: 0 } ] ) ).toBe( key( [ { light: b, softness: 3 } ] ) );
		expect( key( [ { light: a, softness: 0 }, { light: c, softness: 1 } ] ) ).not.toBe( key( [ { light: a, softness: 0 } ] ) );
		expect( key( [] ) ).not.toBe( key( [ { light: a, softness: 0 } ] ) );

	} );

	it( 'rejects bad shadows with errors naming the problem', () => {

		const p = probe();
		const light = new PointLight();
		const apply = ( material: LocalCubemapMaterial, options: unknown ) => () => applyLocalCubemap( material, p, options as never );
		expect( apply( new MeshBasicMaterial(), { shadows: [ { light, softness: 1 } ] } ) ).toThrow( /MeshBasicMaterial has no direct lighting/ );
		expect( apply( new MeshLambertMaterial(), { shadows: { light, softness: 1 } } ) ).toThrow( /shadows must be an array/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ null ] } ) ).toThrow( /shadows\[0\] must be an object/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ { light: new AmbientLight(), softness: 1 } ] } ) )
			.toThrow( /shadows\[0\]\.light must be a THREE\.PointLight, SpotLight or DirectionalLight, got AmbientLight/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ { softness: 1 } ] } ) ).toThrow( /shadows\[0\]\.light must be/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ { light, softness: - 1 } ] } ) )
			.toThrow( /shadows\[0\]\.softness must be a finite number >= 0, got number -1/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ { light, softness: Number.NaN } ] } ) )
			.toThrow( /softness must be a finite number/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ { light, softness: Infinity } ] } ) )
			.toThrow( /softness must be a finite number/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ { light } ] } ) )
			.toThrow( /softness must be a finite number >= 0, got undefined/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ { light, softness: 1 }, { light, softness: 2 } ] } ) )
			.toThrow( /shadows\[1\]\.light is listed twice/ );
		expect( apply( new MeshLambertMaterial(), { shadows: [ { light, softness: 1, sharpness: 2 } ] } ) ).toThrow( /unknown key "sharpness"/ );

	} );

	it( 'a failed apply leaves the material untouched', () => {

		const material = new MeshLambertMaterial();
		const before = Object.keys( material ).sort();
		expect( () => applyLocalCubemap( material, probe(), { shadows: [ { light: new PointLight(), softness: - 2 } ] } ) ).toThrow();
		expect( Object.keys( material ).sort() ).toEqual( before );
		expect( material.defines ).toBeUndefined();

	} );

	it( 'softness > 0 needs a mipmapped cubemap; softness 0 does not', () => {

		const target = new WebGLCubeRenderTarget( 32, { generateMipmaps: false, minFilter: LinearFilter } );
		const p = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box: box(), texture: target } );
		const light = new PointLight();
		expect( () => applyLocalCubemap( new MeshLambertMaterial(), p, { shadows: [ { light, softness: 0.5 } ] } ) )
			.toThrow( /softness > 0 needs a mipmapped cubemap/ );
		expect( () => applyLocalCubemap( new MeshLambertMaterial(), p, { shadows: [ { light, softness: 0 } ] } ) ).not.toThrow();
		expect( maxMipLevel( p.texture ) ).toBe( 0 );
		expect( maxMipLevel( probe().texture ) ).toBe( 6 ); // 64² faces: levels 0…6
		expect( p.shadowUniforms.localCubemapShadowMaxLevel.value ).toBe( 0 );
		expect( probe().shadowUniforms.localCubemapShadowMaxLevel.value ).toBe( 6 );

	} );

	it( 'removeLocalCubemap restores a shadowed material exactly, its own onBeforeRender chained while bound', () => {

		const material = new MeshPhongMaterial();
		const ownRender = vi.fn();
		material.onBeforeRender = ownRender;
		const before = { own: Object.keys( material ).sort(), json: JSON.stringify( material.toJSON() ) };
		applyLocalCubemap( material, probe(), { reflections: false, shadows: [ { light: new SpotLight(), softness: 1 } ] } );
		// Bound: the binding's hook runs first the material's own (the renderer's properties are three's).
		material.onBeforeRender( { properties: { get: () => ( {} ) } } as never, null as never, null as never, null as never, null as never,
			null as never );
		expect( ownRender ).toHaveBeenCalledTimes( 1 );
		removeLocalCubemap( material );
		expect( material.onBeforeRender ).toBe( ownRender );
		expect( Object.keys( material ).sort() ).toEqual( before.own );
		const json = JSON.parse( JSON.stringify( material.toJSON() ) ), expected = JSON.parse( before.json );
		delete json.uuid; delete expected.uuid;
		expect( json ).toEqual( expected );

	} );

	it( 'the light uniform follows the light\'s world matrices as three\'s own do, allocation-free', () => {

		const spot = new SpotLight();
		spot.position.set( 3, 4, - 1 );
		spot.target.position.set( 0, 0, 1 );
		spot.updateMatrixWorld();
		spot.target.updateMatrixWorld();
		const entry = { light: spot, softness: 0.5 };
		const u = new ShadowLightUniform( entry );
		const position = u.position, direction = u.direction;
		u.refresh();
		expect( u.type ).toBe( 1 );
		expect( u.position.toArray() ).toEqual( [ 3, 4, - 1 ] );
		expect( u.direction.distanceTo( new Vector3( 3, 4, - 2 ).normalize() ) ).toBeLessThan( 1e-12 );
		spot.position.set( - 1, 2, 0 );
		spot.updateMatrixWorld();
		entry.softness = 2; // live
		u.refresh();
		expect( u.position.toArray() ).toEqual( [ - 1, 2, 0 ] );
		expect( u.softness ).toBe( 2 );
		expect( u.position ).toBe( position ); // same objects
		expect( u.direction ).toBe( direction );
		entry.softness = - 1;
		expect( () => u.refresh() ).toThrow( /softness must be a finite number >= 0/ );

		const sun = new DirectionalLight();
		sun.position.set( 0, 10, 0 );
		sun.updateMatrixWorld();
		const d = new ShadowLightUniform( { light: sun, softness: 0 } );
		d.refresh();
		expect( d.type ).toBe( 2 );
		expect( d.direction.toArray() ).toEqual( [ 0, 1, 0 ] ); // towards the light, from its target at the origin
		expect( new ShadowLightUniform( { light: new PointLight(), softness: 0 } ).type ).toBe( 0 );

	} );

	it( 'the light uniform gives the ray to the light as one multiply-add: origin - fragment * positional', () => {

		const point = new PointLight();
		point.position.set( 0, 3, 0 );
		point.updateMatrixWorld();
		const p = new ShadowLightUniform( { light: point, softness: 0 } );
		expect( p.origin.toArray() ).toEqual( [ 0, 3, 0 ] );
		expect( p.positional ).toBe( 1 );

		const sun = new DirectionalLight();
		sun.position.set( 0, 10, 0 );
		sun.updateMatrixWorld();
		const d = new ShadowLightUniform( { light: sun, softness: 0 } );
		expect( d.origin.toArray() ).toEqual( [ 0, 1, 0 ] ); // the direction, whatever the fragment
		expect( d.positional ).toBe( 0 );

	} );

	it( 'a probe on a CubeTexture made elsewhere flips x in the lookup; a render target does not', () => {

		const loaded = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box: box(), texture: new CubeTexture() } );
		const a = applyLocalCubemap( new MeshLambertMaterial(), loaded,
			{ reflections: false, shadows: [ { light: new PointLight(), softness: 0 } ] } );
		const b = applyLocalCubemap( new MeshLambertMaterial(), probe(),
			{ reflections: false, shadows: [ { light: new PointLight(), softness: 0 } ] } );
		const flip = ( m: Material ) => ( compile( m ).uniforms.localCubemapShadowFlipX as { value: number } ).value;
		expect( flip( a ) ).toBe( - 1 );
		expect( flip( b ) ).toBe( 1 );

	} );

} );
