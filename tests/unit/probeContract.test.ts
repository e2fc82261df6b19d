// What the probe does with input that used to fail silently (issue 12, findings 3–5), and the
// contract between a probe and its bound materials (events, shadow uniforms, light types).
import { afterEach, describe, expect, it, vi } from 'vitest';
import {
	Box3, CubeTexture, FloatType, HalfFloatType, Layers, MeshBasicMaterial, MeshLambertMaterial, MeshStandardMaterial,
	Object3D, PointLight, ShaderLib, Texture, UnsignedByteType, Vector3, WebGLCubeRenderTarget,
	type Material, type WebGLProgramParametersWithUniforms, type WebGLRenderer,
} from 'three';
import {
	LOCAL_CUBEMAP_DIRECTIONAL_LIGHT, LOCAL_CUBEMAP_POINT_LIGHT, LOCAL_CUBEMAP_SPOT_LIGHT, LocalCubemap, applyLocalCubemap,
	estimateCaptureBytes, getLocalCubemap,
} from 'three-local-cubemap';
import { localcubemap_shadow_light_pars } from 'three-local-cubemap/shaders';
import { boundMaterialCount } from '../../src/webgl/material/probeBindings.js';

const box = () => new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) );
const probe = ( extra: object = {} ) => new LocalCubemap( { position: new Vector3( 0.5, 1, 0.2 ), box: box(), resolution: 32, ...extra } );
/** Enough of a renderer for capture()'s checks, which all run before anything is drawn. */
const checkingRenderer = () => ( { isWebGLRenderer: true, capabilities: { maxCubemapSize: 16384 } } ) as unknown as WebGLRenderer;

afterEach( () => vi.restoreAllMocks() );

describe( 'a flat box (finding 5)', () => {

	it( 'is rejected as flat, naming the axes, not as empty or inverted', () => {

		type Triple = [ number, number, number ];
		const flat = ( min: Triple, max: Triple ) => () => new LocalCubemap( {
			position: new Vector3( 0, 0, 0 ), box: new Box3( new Vector3( ...min ), new Vector3( ...max ) ),
		} );
		expect( flat( [ - 1, 0, - 1 ], [ 1, 0, 1 ] ) ).toThrow( /LocalCubemap: box is flat: zero thickness along y \(/ );
		expect( flat( [ - 1, 0, 0 ], [ 1, 0, 0 ] ) ).toThrow( /box is flat: zero thickness along y and z/ );
		// Control: an inverted box is still called inverted.
		expect( flat( [ - 1, 1, - 1 ], [ 1, - 1, 1 ] ) ).toThrow( /box is empty or inverted/ );

	} );

} );

describe( 'unknown option keys and a layer number (finding 3)', () => {

	it( 'LocalCubemap options: a misspelt key is an error naming it and the known keys', () => {

		expect( () => probe( { resolutoin: 64 } ) )
			.toThrow( /LocalCubemap: options has unknown key "resolutoin" \(known: position, box, boxMatrix, resolution, type, texture, near, far, influence, blendDistance, priority\)/ );
		expect( () => probe( { resolution: 64 } ) ).not.toThrow();

	} );

	it( 'capture() options: a misspelt key, and layers given as a number, are errors before anything is drawn', () => {

		const p = probe();
		const scene = new Object3D();
		expect( () => p.capture( checkingRenderer(), scene, { layer: new Layers() } as never ) )
			.toThrow( /capture\(\) options has unknown key "layer" \(known: layers, bounces\)/ );
		expect( () => p.capture( checkingRenderer(), scene, { layers: 3 } as never ) )
			.toThrow( /capture\(\): layers must be a THREE\.Layers .*got number 3/ );
		// Control: a THREE.Layers passes that check and the capture goes on to the renderer checks.
		expect( () => p.capture( {} as WebGLRenderer, scene, { layers: new Layers() } ) ).toThrow( /capture\(\) needs a THREE\.WebGLRenderer/ );

	} );

} );

describe( 'disposing a probe that materials still use (finding 3)', () => {

	function snapshot( material: Material ) {

		const json = JSON.parse( JSON.stringify( material.toJSON() ) );
		delete json.uuid;
		return { json, own: Object.keys( material ).sort(), envMap: ( material as MeshBasicMaterial ).envMap };

	}

	it( 'unbinds them, restored exactly, with one warning naming the count; getLocalCubemap() returns null', () => {

		const warn = vi.spyOn( console, 'warn' ).mockImplementation( () => {} );
		const p = probe();
		const own = new Texture();
		const basic = new MeshBasicMaterial( { envMap: own as never } );
		const standard = new MeshStandardMaterial();
		const shadowed = new MeshLambertMaterial();
		const before = [ basic, standard, shadowed ].map( snapshot );
		applyLocalCubemap( basic, p );
		applyLocalCubemap( standard, p );
		applyLocalCubemap( shadowed, p, { reflections: false, shadows: [ { light: new PointLight(), softness: 0 } ] } );
		expect( basic.envMap ).toBe( p.texture );
		expect( boundMaterialCount( p ) ).toBe( 3 );

		p.dispose();

		expect( warn ).toHaveBeenCalledTimes( 1 );
		expect( String( warn.mock.calls[ 0 ][ 0 ] ) )
			.toMatch( /LocalCubemap\.dispose\(\): 3 materials were still bound to the probe \(MeshBasicMaterial, MeshStandardMaterial, MeshLambertMaterial\); unbound them/ );
		[ basic, standard, shadowed ].forEach( ( m, k ) => {

			expect( getLocalCubemap( m ) ).toBeNull();
			expect( snapshot( m ) ).toEqual( before[ k ] );

		} );
		expect( basic.envMap ).toBe( own );
		expect( boundMaterialCount( p ) ).toBe( 0 );

	} );

	it( 'says nothing when the materials were unbound or disposed first', () => {

		const warn = vi.spyOn( console, 'warn' ).mockImplementation( () => {} );
		const p = probe();
		const a = applyLocalCubemap( new MeshBasicMaterial(), p );
		applyLocalCubemap( new MeshLambertMaterial(), p ).dispose();
		expect( boundMaterialCount( p ) ).toBe( 1 );
		a.dispose();
		p.dispose();
		expect( warn ).not.toHaveBeenCalled();

	} );

} );

describe( 'the GPU memory a capture needs (finding 4)', () => {

	it( 'counts the radiance cube with mips, its depth, the coverage copy and the PMREM', () => {

		// By hand for 256² half float: radiance 6·256²·8·4/3, depth 6·256²·4, coverage 6·256²·4·4/3,
		// PMREM 2 · 6·256²·8·4/3 (its target and the source cube the generator holds meanwhile).
		const face = 256 * 256;
		expect( estimateCaptureBytes( 256, HalfFloatType ) )
			.toBeCloseTo( face * ( 6 * 8 * 4 / 3 + 6 * 4 + 6 * 4 * 4 / 3 + 2 * 6 * 8 * 4 / 3 ), 0 );
		expect( estimateCaptureBytes( 256, FloatType ) ).toBeGreaterThan( estimateCaptureBytes( 256, HalfFloatType ) );
		expect( estimateCaptureBytes( 256, UnsignedByteType ) ).toBeLessThan( estimateCaptureBytes( 256, HalfFloatType ) );
		// The half-float faces alone at 8192² are the 3.2 GB the trial ran out of.
		expect( estimateCaptureBytes( 8192, HalfFloatType ) ).toBeGreaterThan( 6 * 8192 * 8192 * 8 );

	} );

	it( 'refuses resolution 8192 before allocating, stating the estimate and the limit; warns at 2048; silent at 1024', () => {

		const warn = vi.spyOn( console, 'warn' ).mockImplementation( () => {} );
		expect( () => probe( { resolution: 8192 } ) )
			.toThrow( /resolution 8192 needs about [\d.]+ GiB of GPU memory to capture .*above the limit of 2\.00 GiB/ );
		expect( () => probe( { resolution: 4096 } ) ).toThrow( /above the limit/ );
		expect( warn ).not.toHaveBeenCalled();
		expect( () => probe( { resolution: 2048 } ) ).not.toThrow();
		expect( warn ).toHaveBeenCalledTimes( 1 );
		expect( String( warn.mock.calls[ 0 ][ 0 ] ) ).toMatch( /resolution 2048 needs about 992\.0 MiB .*more than 512\.0 MiB/ );
		probe( { resolution: 1024 } );
		expect( warn ).toHaveBeenCalledTimes( 1 );

	} );

	it( 'checks a cube render target made elsewhere when it is first captured', () => {

		const p = new LocalCubemap( { position: new Vector3( 0.5, 1, 0.2 ), box: box(),
			texture: new WebGLCubeRenderTarget( 8192, { type: HalfFloatType } ) } );
		expect( () => p.capture( checkingRenderer(), new Object3D() ) ).toThrow( /resolution 8192 needs about .*above the limit/ );

	} );

} );

describe( 'probe events and shadow uniforms', () => {

	it( 'a capture event makes each reflecting binding refresh its own envMap; a shadows-only one keeps its own', () => {

		const p = new LocalCubemap( { position: new Vector3( 0.5, 1, 0.2 ), box: box(), texture: new WebGLCubeRenderTarget( 16 ) } );
		const reflecting = applyLocalCubemap( new MeshStandardMaterial(), p );
		const own = new Texture();
		const shadowsOnly = applyLocalCubemap( new MeshLambertMaterial( { envMap: own as never } ), p,
			{ reflections: false, shadows: [ { light: new PointLight(), softness: 0 } ] } );
		reflecting.envMap = null;
		p.dispatchEvent( { type: 'capture' } );
		expect( reflecting.envMap ).toBe( p.envMapFor( reflecting ) );
		expect( reflecting.envMap ).not.toBeNull();
		expect( shadowsOnly.envMap ).toBe( own );

	} );

	it( 'probe.shadowUniforms are the uniforms a shadowed material gets: map, max level, flip (cubeFlipX)', () => {

		const target = probe();
		expect( target.shadowUniforms.localCubemapShadowMap ).toBe( target.shadowTexture );
		expect( target.shadowUniforms.localCubemapShadowFlipX.value ).toBe( 1 );
		expect( target.shadowUniforms.localCubemapShadowMaxLevel.value ).toBe( 5 ); // 32² faces
		const loaded = new LocalCubemap( { position: new Vector3( 0.5, 1, 0.2 ), box: box(), texture: new CubeTexture() } );
		expect( loaded.shadowUniforms.localCubemapShadowFlipX.value ).toBe( - 1 );

		const material = applyLocalCubemap( new MeshLambertMaterial(), target,
			{ reflections: false, shadows: [ { light: new PointLight(), softness: 0 } ] } );
		const shader = { vertexShader: ShaderLib.lambert.vertexShader, fragmentShader: ShaderLib.lambert.fragmentShader,
			uniforms: {} } as unknown as WebGLProgramParametersWithUniforms;
		material.onBeforeCompile( shader, {} as never );
		for ( const name of [ 'localCubemapShadowMap', 'localCubemapShadowMaxLevel', 'localCubemapShadowFlipX' ] as const ) {

			expect( shader.uniforms[ name ].value, name ).toBe( target.shadowUniforms[ name ].value );

		}

	} );

	it( 'the light types have the same names and values in TypeScript and in the shadow lights chunk (shared by both stages)', () => {

		const defines = Object.fromEntries( [ ...localcubemap_shadow_light_pars.matchAll( /#define (LOCAL_CUBEMAP_\w+_LIGHT) (\d+)/g ) ].map( ( m ) => [ m[ 1 ], Number( m[ 2 ] ) ] ) );
		expect( defines ).toEqual( { LOCAL_CUBEMAP_POINT_LIGHT, LOCAL_CUBEMAP_SPOT_LIGHT, LOCAL_CUBEMAP_DIRECTIONAL_LIGHT } );
		expect( new Set( Object.values( defines ) ).size ).toBe( 3 );

	} );

} );
