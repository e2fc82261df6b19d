// Each capability's GLSL is registered by the binding that uses it (so that a bundle need not carry
// it), and every binding still finds every chunk its shader includes. One file, one module state:
// the steps run in order, each adding a capability to what the ones before registered.
import { describe, expect, it } from 'vitest';
import {
	Box3, MeshBasicMaterial, MeshPhysicalMaterial, MeshStandardMaterial, PointLight, REVISION, ShaderChunk, ShaderLib, Vector3,
	type Material, type WebGLProgramParametersWithUniforms,
} from 'three';
import { LocalCubemap, LocalCubemapGroup, StereoReflectorMaterial, applyLocalCubemap,
	type LocalCubemapMaterial, type LocalCubemapMaterialOptions,
} from 'three-local-cubemap';
import { expand } from './glsl.js';

const chunks = ShaderChunk as unknown as Record<string, string | undefined>;
const SHADER_OF: Record<string, keyof typeof ShaderLib> = {
	MeshBasicMaterial: 'basic', MeshStandardMaterial: 'standard', MeshPhysicalMaterial: 'physical',
};

function probe(): LocalCubemap {

	const box = new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) );
	return new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box, resolution: 8 } );

}

/** The material's patched shader with every include expanded (expand() throws on an unknown chunk, as three does). */
function compiled( material: Material ): { vertex: string; fragment: string } {

	const lib = ShaderLib[ SHADER_OF[ material.type ] ];
	const source = { vertexShader: lib.vertexShader, fragmentShader: lib.fragmentShader, uniforms: {} };
	const shader = source as unknown as WebGLProgramParametersWithUniforms;
	material.onBeforeCompile( shader, {} as never );
	return { vertex: expand( shader.vertexShader ), fragment: expand( shader.fragmentShader ) };

}

/** Binds and compiles; the chunk names (`localcubemap_*`, `stereoreflector_*`) registered afterwards. */
function bindAndCompile( material: LocalCubemapMaterial, source: LocalCubemap | LocalCubemapGroup,
	options: LocalCubemapMaterialOptions = {} ): string[] {

	applyLocalCubemap( material, source, options );
	expect( () => compiled( material ) ).not.toThrow();
	return registered();

}

function registered(): string[] {

	return Object.keys( chunks ).filter( ( name ) => /^(localcubemap|stereoreflector)_/.test( name ) && chunks[ name ] !== '' ).sort();

}

describe( 'chunk registration per capability', () => {

	it( 'a plain binding registers the reflections\' chunks only; its shader resolves', () => {

		expect( registered() ).toEqual( [] );
		const names = bindAndCompile( new MeshStandardMaterial(), probe() );
		expect( names ).toContain( 'localcubemap_pars_fragment' );
		expect( names ).toContain( 'localcubemap_envmap_physical_pars_fragment' );
		// The check can fail: these are what the other capabilities register.
		for ( const other of [ 'localcubemap_shadow_pars_fragment', 'localcubemap_refraction_pars_fragment', 'localcubemap_group_pars_fragment',
			'localcubemap_group_reflection_pars_fragment', 'stereoreflector_fragment' ] ) {

			expect( names, other ).not.toContain( other );

		}

		// The capabilities' includes inside the reflections' untaken branches resolve to nothing meanwhile.
		expect( chunks.localcubemap_shadow_light_pars ).toBe( '' );

	} );

	it( 'refraction and shadows register theirs with their binding, and not each other\'s', () => {

		const withRefraction = bindAndCompile( new MeshPhysicalMaterial(), probe(), { refraction: { ior: 1.5 } } );
		expect( withRefraction ).toContain( 'localcubemap_refraction_pars_fragment' );
		expect( withRefraction ).not.toContain( 'localcubemap_shadow_pars_fragment' );
		const withShadows = bindAndCompile( new MeshStandardMaterial(), probe(), { shadows: [ { light: new PointLight(), softness: 0.1 } ] } );
		expect( withShadows ).toContain( 'localcubemap_shadow_pars_fragment' );
		expect( withShadows ).toContain( 'localcubemap_shadow_lights_fragment_begin' );
		expect( chunks.localcubemap_shadow_light_pars ).toContain( 'LocalCubemapShadowLight' );
		expect( withShadows ).not.toContain( 'localcubemap_group_pars_fragment' );

	} );

	it( 'a group binding registers the group\'s chunks (both families); StereoReflectorMaterial its own', () => {

		const group = new LocalCubemapGroup( [ probe(), probe() ] );
		const basic = bindAndCompile( new MeshBasicMaterial(), group );
		expect( basic ).toContain( 'localcubemap_group_reflection_pars_fragment' );
		expect( basic ).toContain( 'localcubemap_group_envmap_fragment' );
		expect( basic ).not.toContain( 'localcubemap_group_envmap_physical_pars_fragment' );
		// A group's PBR blend needs three r171 (0.170 refuses it by name: tests/unit/refusedBinding.test.ts).
		if ( Number( REVISION ) >= 171 ) expect( bindAndCompile( new MeshStandardMaterial(), group ) ).toContain( 'localcubemap_group_envmap_physical_pars_fragment' );
		expect( registered() ).not.toContain( 'stereoreflector_fragment' );
		const mirror = new StereoReflectorMaterial();
		expect( registered() ).toContain( 'stereoreflector_fragment' );
		expect( () => expand( mirror.fragmentShader ) ).not.toThrow();
		mirror.dispose();
		group.dispose();

	} );

} );
