import { describe, expect, it, vi } from 'vitest';
import {
	Box3, MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial,
	ShaderChunk, ShaderLib, Vector3, type Material, type WebGLProgramParametersWithUniforms,
} from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap, getLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';
import { expand } from './glsl.js';
import { boundMaterialCount } from '../../src/webgl/material/probeBindings.js';

const probe = () => new LocalCubemap( { position: new Vector3( 0.5, 1, 0.2 ),
	box: new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) ) } );

const SHADER_OF: Record<string, string> = {
	MeshBasicMaterial: 'basic', MeshLambertMaterial: 'lambert', MeshPhongMaterial: 'phong',
	MeshStandardMaterial: 'standard', MeshPhysicalMaterial: 'physical',
};

/** What three hands onBeforeCompile: the ShaderLib source, includes unexpanded. */
function shaderFor( material: Material ): WebGLProgramParametersWithUniforms {

	const lib = ShaderLib[ SHADER_OF[ material.type ] as keyof typeof ShaderLib ];
	return { vertexShader: lib.vertexShader, fragmentShader: lib.fragmentShader,
		uniforms: {} } as unknown as WebGLProgramParametersWithUniforms;

}

const MATERIALS = [ MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshStandardMaterial, MeshPhysicalMaterial ];

describe( 'applyLocalCubemap', () => {

	it( 'registers its chunks on first use, not at import', async () => {

		// This file imported the package above; nothing may be registered before apply.
		expect( ( ShaderChunk as unknown as Record<string, string> ).localcubemap_pars_fragment ).toBeUndefined();
		applyLocalCubemap( new MeshBasicMaterial(), probe() );
		expect( ( ShaderChunk as unknown as Record<string, string> ).localcubemap_pars_fragment ).toContain( 'localCubemapCorrectDirection' );

	} );

	for ( const Type of MATERIALS ) {

		it( `patches ${Type.name}: the correction lands in the final shader, uniforms attached`, () => {

			const material = new Type();
			const p = probe();
			applyLocalCubemap( material, p );
			const shader = shaderFor( material );
			material.onBeforeCompile( shader, {} as never );
			const vertex = expand( shader.vertexShader );
			const fragment = expand( shader.fragmentShader );
			expect( vertex ).toContain( 'vLocalCubemapWorldPosition = ( modelMatrix * localCubemapWorldPosition ).xyz;' );
			expect( fragment ).toContain( 'uniform LocalCubemap localCubemap;' );
			expect( fragment ).toMatch( /reflectVec = localCubemapCorrectDirection\( vLocalCubemapWorldPosition, reflectVec \);/ );
			expect( shader.uniforms.localCubemap.value ).toBe( p.uniform.value );
			expect( ( material as MeshBasicMaterial ).defines ).toMatchObject( { USE_LOCAL_CUBEMAP: '', LOCAL_CUBEMAP_REFLECTION: '' } );

		} );

	}

	it( 'corrects the PBR lookup after the roughness bend and the move to world space', () => {

		const material = new MeshStandardMaterial();
		applyLocalCubemap( material, probe() );
		const shader = shaderFor( material );
		material.onBeforeCompile( shader, {} as never );
		const fragment = expand( shader.fragmentShader );
		// The chunk's text differs by release (r187 / 0.170): the bend, the move to world space, the lookup.
		const bend = Math.max(
			fragment.indexOf( 'reflectVec = normalize( mix( reflectVec, normal, pow4( roughness ) ) );' ),
			fragment.indexOf( 'reflectVec = normalize( mix( reflectVec, normal, roughness * roughness) );' ),
		);
		const toWorld = Math.max(
			fragment.indexOf( 'reflectVec = transformDirectionByInverseViewMatrix( reflectVec, viewMatrix );' ),
			fragment.indexOf( 'reflectVec = inverseTransformDirection( reflectVec, viewMatrix );' ), // 0.170
		);
		const correction = fragment.indexOf( 'reflectVec = localCubemapCorrectDirection' );
		const lookup = Math.max(
			fragment.indexOf( 'textureLod( envMap, envMapRotation * reflectVec, roughnessToMip( localCubemapRoughness ) )' ),
			fragment.indexOf( 'textureCubeUV( envMap, envMapRotation * reflectVec, localCubemapRoughness )' ), // 0.170
		);
		expect( bend ).toBeGreaterThan( 0 );
		expect( toWorld ).toBeGreaterThan( bend );
		expect( correction ).toBeGreaterThan( toWorld );
		expect( lookup ).toBeGreaterThan( correction );

	} );

	it( 'chains an existing onBeforeCompile and customProgramCacheKey', () => {

		const material = new MeshPhongMaterial();
		const previous = vi.fn( ( shader: WebGLProgramParametersWithUniforms ) => {

			shader.fragmentShader = shader.fragmentShader.replace( '#include <dithering_fragment>', '#include <dithering_fragment>\n// user patch' );

		} );
		material.onBeforeCompile = previous;
		material.customProgramCacheKey = () => 'user-key';
		applyLocalCubemap( material, probe() );
		const shader = shaderFor( material );
		material.onBeforeCompile( shader, {} as never );
		expect( previous ).toHaveBeenCalledOnce();
		expect( shader.fragmentShader ).toContain( '// user patch' );
		expect( shader.fragmentShader ).toContain( '#include <localcubemap_envmap_fragment>' );
		expect( material.customProgramCacheKey() ).toMatch( /^user-key\|local-cubemap:/ );

	} );

	it( 'gives materials of one type and configuration the same program key, whatever the probe', () => {

		const a = applyLocalCubemap( new MeshStandardMaterial( { roughness: 0.2 } ), probe() );
		const b = applyLocalCubemap( new MeshStandardMaterial( { roughness: 0.7 } ), probe() );
		expect( a.customProgramCacheKey() ).toBe( b.customProgramCacheKey() );
		expect( a.defines ).toEqual( b.defines );
		const c = applyLocalCubemap( new MeshStandardMaterial(), probe(), { reflections: false } );
		expect( { ...c.defines, k: c.customProgramCacheKey() } ).not.toEqual( { ...a.defines, k: a.customProgramCacheKey() } );

	} );

	for ( const Type of MATERIALS ) {

		it( `removeLocalCubemap restores ${Type.name} exactly`, () => {

			const material = new Type();
			const customKey = () => 'own';
			if ( Type === MeshPhongMaterial ) material.customProgramCacheKey = customKey;
			const before = { json: JSON.stringify( material.toJSON() ), own: Object.keys( material ).sort(),
				defines: ( material as MeshBasicMaterial ).defines };
			const p = probe();
			applyLocalCubemap( material, p );
			expect( getLocalCubemap( material ) ).toBe( p );
			expect( boundMaterialCount( p ) ).toBe( 1 );
			removeLocalCubemap( material );
			const json = JSON.parse( JSON.stringify( material.toJSON() ) );
			const expected = JSON.parse( before.json );
			delete json.uuid; delete expected.uuid;
			expect( json ).toEqual( expected );
			expect( Object.keys( material ).sort() ).toEqual( before.own );
			expect( ( material as MeshBasicMaterial ).defines ).toBe( before.defines );
			expect( material.onBeforeCompile ).toBe( Object.getPrototypeOf( material ).onBeforeCompile );
			if ( Type === MeshPhongMaterial ) expect( material.customProgramCacheKey ).toBe( customKey );
			else expect( Object.prototype.hasOwnProperty.call( material, 'customProgramCacheKey' ) ).toBe( false );
			expect( getLocalCubemap( material ) ).toBeNull();
			expect( boundMaterialCount( p ) ).toBe( 0 );

		} );

	}

	it( 'takes the box as a world-space AABB while boxMatrix is the identity, and recompiles once when it turns oriented or back', () => {

		const p = probe();
		const material = new MeshStandardMaterial();
		const own = material.defines;
		applyLocalCubemap( material, p );
		const defines = () => ( material as unknown as { defines: Record<string, string> } ).defines;
		expect( 'LOCAL_CUBEMAP_AXIS_ALIGNED' in defines() ).toBe( true );
		const key = material.customProgramCacheKey();

		let version = material.version;
		p.boxMatrix.makeRotationY( 0.3 );
		p.update();
		expect( 'LOCAL_CUBEMAP_AXIS_ALIGNED' in defines() ).toBe( false );
		expect( material.version ).toBe( version + 1 );
		expect( material.customProgramCacheKey() ).toBe( key ); // three's own key holds the defines

		version = material.version;
		p.boxMatrix.makeRotationY( 0.5 ); // still oriented: nothing to recompile
		p.update();
		expect( material.version ).toBe( version );

		p.boxMatrix.identity();
		p.update();
		expect( 'LOCAL_CUBEMAP_AXIS_ALIGNED' in defines() ).toBe( true );
		expect( material.version ).toBe( version + 1 );

		removeLocalCubemap( material );
		expect( material.defines ).toBe( own );
		p.boxMatrix.makeRotationY( 0.3 );
		p.update(); // no longer bound: left alone
		expect( material.defines ).toEqual( { STANDARD: '' } );

	} );

	it( 'bound to a group, takes the fast path while every box of the group is world-aligned; one probe turning oriented recompiles once', () => {

		const a = probe(), b = probe();
		const group = new LocalCubemapGroup( [ a, b ] );
		const material = new MeshBasicMaterial();
		applyLocalCubemap( material, group );
		const aligned = () => 'LOCAL_CUBEMAP_AXIS_ALIGNED' in ( material as unknown as { defines: Record<string, string> } ).defines;
		expect( aligned() ).toBe( true );

		let version = material.version;
		b.boxMatrix.makeRotationY( 0.3 ); // b need not be in the material's selection: any may be selected
		b.update();
		expect( aligned() ).toBe( false );
		expect( material.version ).toBe( version + 1 );

		version = material.version;
		a.position.x += 0.1; // a move: uniforms only
		a.update();
		expect( material.version ).toBe( version );

		b.boxMatrix.identity();
		b.update();
		expect( aligned() ).toBe( true );
		removeLocalCubemap( material );
		group.dispose();

	} );

	it( 'rebinds when applied again, and forgets a disposed material', () => {

		const material = new MeshLambertMaterial();
		const first = probe(), second = probe();
		applyLocalCubemap( material, first );
		applyLocalCubemap( material, second );
		expect( boundMaterialCount( first ) ).toBe( 0 );
		expect( getLocalCubemap( material ) ).toBe( second );
		removeLocalCubemap( material );
		expect( material.onBeforeCompile ).toBe( Object.getPrototypeOf( material ).onBeforeCompile );
		applyLocalCubemap( material, second );
		material.dispose();
		expect( boundMaterialCount( second ) ).toBe( 0 );

	} );

} );
