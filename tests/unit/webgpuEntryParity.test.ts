// What the two entries (three-local-cubemap and three-local-cubemap/webgpu) must agree on: one probe
// implementation (LocalCubemapBase), one dispose-warning rule, and the same renderer-agnostic helpers,
// exported by both as the very same objects. (Named webgpu…: the three 0.170 type-check leaves it out,
// as every test importing three-local-cubemap/webgpu.)
import { Box3, MeshBasicMaterial, MeshLambertMaterial, MeshStandardMaterial, REVISION, Vector3 } from 'three';
import { afterEach, describe, expect, it, vi } from 'vitest';
import * as WebGL from 'three-local-cubemap';
import { LocalCubemapBase } from '../../src/core/probe/LocalCubemapBase.js';
import { dispatchDispose, reportUnbound, stillBoundWarning } from '../../src/core/probe/disposeWarning.js';

// Loaded only where it can load: r170's three/webgpu build needs browser globals at import.
const MODERN = Number( REVISION ) >= 187;
const WebGPU = MODERN ? await import( 'three-local-cubemap/webgpu' ) : ( null as never as typeof import( 'three-local-cubemap/webgpu' ) );
const Nodes = MODERN ? await import( 'three/webgpu' ) : ( null as never as typeof import( 'three/webgpu' ) );

/** Every module of src/core, to tell which of an entry's exports come from the core. */
const CORE = import.meta.glob<Record<string, unknown>>( '../../src/core/**/*.ts', { eager: true } );

/**
 * The renderer-agnostic helpers (math, file-free bookkeeping, the debug helper, the error type):
 * both entries export each, the same object.
 */
const SHARED = [
	'LocalCubemapUniforms', 'LocalCubemapError', 'LocalCubemapHelper', 'MAX_PROBES_PER_MATERIAL', 'estimateCaptureBytes',
	'influenceWeight', 'influenceDistance', 'blendShares', 'sharesAt', 'probeOrder', 'compareProbeOrder',
	'boxContains', 'boxExitDistance', 'boxExitPoint', 'correctDirection',
	'mirrorCamera', 'obliqueNearPlane', 'reflectionMatrix', 'eyeSeesMirror',
	'refractDirection', 'refractRay', 'refractedLookup', 'schlickFresnel', 'dispersionIors', 'transmittance',
] as const;

/**
 * Core exports only the main entry has, and why: the light-type codes a ShaderMaterial writes into
 * the GLSL shadow uniforms (node materials take the light itself), and getEyeIndex (WebGLRenderer
 * draws the XR eyes one by one; WebGPURenderer draws them in one pass, see reflectionViewIndex).
 */
const WEBGL_ONLY = [ 'LOCAL_CUBEMAP_POINT_LIGHT', 'LOCAL_CUBEMAP_SPOT_LIGHT', 'LOCAL_CUBEMAP_DIRECTIONAL_LIGHT', 'getEyeIndex' ];

/** The names an entry exports that are a core module's export of that name, the same object. */
function coreExports( entry: Record<string, unknown> ): string[] {

	const fromCore = ( name: string ) => Object.values( CORE ).some( ( module ) => name in module && module[ name ] === entry[ name ] );
	return Object.keys( entry ).filter( fromCore ).sort();

}

const box = () => new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) );
const options = ( x = 0 ) => ( { position: new Vector3( x, 1, 0 ), box: box().translate( new Vector3( x, 0, 0 ) ), resolution: 16 } );

function warnings() {

	const warn = vi.spyOn( console, 'warn' ).mockImplementation( () => {} );
	return () => warn.mock.calls.map( ( call ) => String( call[ 0 ] ) );

}

afterEach( () => vi.restoreAllMocks() );

describe( 'the exported helpers', () => {

	it( 'the main entry exports every shared helper, as the core defines it', () => {

		const entry = WebGL as Record<string, unknown>;
		for ( const name of SHARED ) expect( entry[ name ], name ).toBeDefined();
		expect( coreExports( entry ) ).toEqual( expect.arrayContaining( [ ...SHARED ] ) );

	} );

	it.runIf( MODERN )( 'both entries export each shared helper, the same object', () => {

		const gl = WebGL as Record<string, unknown>;
		const gpu = WebGPU as Record<string, unknown>;
		for ( const name of SHARED ) {

			expect( gpu[ name ], `three-local-cubemap/webgpu exports ${name}` ).toBeDefined();
			expect( gpu[ name ], name ).toBe( gl[ name ] );

		}

	} );

	it.runIf( MODERN )( 'no other core export is in one entry only (but the main entry\'s WebGL-only ones)', () => {

		const gl = coreExports( WebGL as Record<string, unknown> ).filter( ( name ) => ! WEBGL_ONLY.includes( name ) );
		const gpu = coreExports( WebGPU as Record<string, unknown> );
		expect( gpu ).toEqual( gl );
		// Control: the check sees a helper missing from one entry.
		// eslint-disable-next-line @typescript-eslint/no-unused-vars -- the rest is what the control needs
		const { sharesAt: _left, ...withoutSharesAt } = WebGPU as Record<string, unknown>;
		expect( coreExports( withoutSharesAt ) ).not.toEqual( gl );

	} );

} );

describe( 'one probe implementation', () => {

	it.runIf( MODERN )( 'both entries\' probes are LocalCubemapBase, refusing the same mistakes in the same words', () => {

		expect( new WebGL.LocalCubemap( options() ) ).toBeInstanceOf( LocalCubemapBase );
		expect( new WebGPU.LocalCubemap( options() ) ).toBeInstanceOf( LocalCubemapBase );
		const reason = ( make: () => unknown ) => {

			try {

				make();

			} catch ( error ) {

				return ( error as InstanceType<typeof WebGL.LocalCubemapError> ).reason;

			}

			return 'no error';

		};

		const mistakes = [ { position: new Vector3( 9, 1, 0 ) }, { near: 0 }, { resolution: 0 }, { blendDistance: - 1 },
			{ texture: new Box3() } ];
		for ( const mistake of mistakes ) {

			const gl = reason( () => new WebGL.LocalCubemap( { ...options(), ...mistake } as never ) );
			const gpu = reason( () => new WebGPU.LocalCubemap( { ...options(), ...mistake } as never ) );
			expect( gl ).not.toBe( 'no error' );
			// The texture message names each renderer's own render target.
			expect( gpu.replace( 'CubeRenderTarget (three/webgpu)', 'WebGLCubeRenderTarget' ) ).toBe( gl );

		}

		const probe = new WebGPU.LocalCubemap( options() );
		expect( reason( () => probe.capture( {} as never, {} as never ) ) ).toBe( 'capture() needs a WebGPURenderer, got Object' );
		expect( reason( () => new WebGL.LocalCubemap( options() ).capture( {} as never, {} as never ) ) ).toMatch( /^capture\(\) needs a THREE\.WebGLRenderer/ );

	} );

	it.runIf( MODERN )( 'distanceRoughness is kept where each entry\'s materials read it', () => {

		const gpu = new WebGPU.LocalCubemap( options() );
		gpu.distanceRoughness = 0.25;
		expect( gpu.distanceRoughnessNode.value ).toBe( 0.25 );
		const gl = new WebGL.LocalCubemap( options() );
		gl.distanceRoughness = 0.5;
		expect( gl.distanceRoughness ).toBe( 0.5 );
		expect( () => ( gpu.distanceRoughness = 2 ) ).toThrow( /LocalCubemap \(WebGPU\): distanceRoughness must be a number from 0 to 1, got number 2/ );
		expect( gpu.distanceRoughness ).toBe( 0.25 );

	} );

} );

describe( 'the dispose-warning rule: once per disposed probe or group, naming the count', () => {

	it( 'formats the count and names the entry', () => {

		expect( stillBoundWarning( 'LocalCubemap', 'probe', [ 'MeshBasicMaterial' ] ) ).toMatch( /^three-local-cubemap: LocalCubemap\.dispose\(\): 1 material was still bound to the probe \(MeshBasicMaterial\); unbound them/ );
		expect( stillBoundWarning( 'LocalCubemapGroup (WebGPU)', 'group', [ 'A', 'B' ] ) ).toMatch( /^three-local-cubemap: LocalCubemapGroup\.dispose\(\) \(WebGPU\): 2 materials were still bound to the group \(A, B\)/ );

	} );

	it( 'collects the reports of one dispatch into one warning; a report outside one warns at once', () => {

		const seen = warnings();
		const owner = { dispatchEvent: () => [ 'X', 'Y', 'Z' ].forEach( ( type ) => reportUnbound( owner, { type } ) ) };
		dispatchDispose( owner, 'LocalCubemap', 'probe' );
		expect( seen() ).toEqual( [ expect.stringMatching( /3 materials were still bound to the probe \(X, Y, Z\)/ ) ] );
		reportUnbound( {}, { type: 'W' } );
		expect( seen() ).toHaveLength( 2 );
		expect( seen()[ 1 ] ).toMatch( /a W was unbound, its probe or group being disposed/ );

	} );

	it( 'main entry: a probe with three materials bound, one warning; a group with two, one warning', () => {

		const seen = warnings();
		const probe = new WebGL.LocalCubemap( options() );
		const materials = [ new MeshBasicMaterial(), new MeshStandardMaterial(), new MeshLambertMaterial() ];
		for ( const material of materials ) WebGL.applyLocalCubemap( material, probe );
		probe.dispose();
		expect( seen() ).toEqual( [ expect.stringMatching( /LocalCubemap\.dispose\(\): 3 materials were still bound to the probe \(MeshBasicMaterial, MeshStandardMaterial, MeshLambertMaterial\)/ ) ] );
		for ( const material of materials ) expect( WebGL.getLocalCubemap( material ) ).toBeNull();

		const group = new WebGL.LocalCubemapGroup( [ new WebGL.LocalCubemap( options( 0 ) ), new WebGL.LocalCubemap( options( 4 ) ) ] );
		const bound = [ new MeshBasicMaterial(), new MeshLambertMaterial() ];
		for ( const material of bound ) WebGL.applyLocalCubemap( material, group );
		group.dispose();
		expect( seen() ).toHaveLength( 2 );
		expect( seen()[ 1 ] ).toMatch( /LocalCubemapGroup\.dispose\(\): 2 materials were still bound to the group \(MeshBasicMaterial, MeshLambertMaterial\)/ );
		for ( const material of bound ) expect( WebGL.getLocalCubemap( material ) ).toBeNull();

	} );

	it.runIf( MODERN )( 'WebGPU entry: a probe with two materials bound, one warning; a group with two, one warning', () => {

		const seen = warnings();
		const probe = new WebGPU.LocalCubemap( options() );
		const materials = [ new Nodes.MeshBasicNodeMaterial(), new Nodes.MeshStandardNodeMaterial() ];
		for ( const material of materials ) WebGPU.applyLocalCubemap( material, probe );
		probe.dispose();
		expect( seen() ).toEqual( [ expect.stringMatching( /LocalCubemap\.dispose\(\) \(WebGPU\): 2 materials were still bound to the probe \(MeshBasicNodeMaterial, MeshStandardNodeMaterial\)/ ) ] );
		for ( const material of materials ) expect( WebGPU.getLocalCubemap( material ) ).toBeNull();

		const group = new WebGPU.LocalCubemapGroup( [ new WebGPU.LocalCubemap( options( 0 ) ), new WebGPU.LocalCubemap( options( 4 ) ) ] );
		const bound = [ new Nodes.MeshBasicNodeMaterial(), new Nodes.MeshStandardNodeMaterial() ];
		for ( const material of bound ) WebGPU.applyLocalCubemap( material, group );
		group.dispose();
		expect( seen() ).toHaveLength( 2 );
		expect( seen()[ 1 ] ).toMatch( /LocalCubemapGroup\.dispose\(\) \(WebGPU\): 2 materials were still bound to the group/ );
		for ( const material of bound ) expect( WebGPU.getLocalCubemap( material ) ).toBeNull();

	} );

	it.runIf( MODERN )( 'nothing bound, or unbound first: no warning, on either entry', () => {

		const seen = warnings();
		new WebGL.LocalCubemap( options() ).dispose();
		new WebGPU.LocalCubemap( options() ).dispose();
		const gl = new WebGL.LocalCubemap( options() );
		WebGL.removeLocalCubemap( WebGL.applyLocalCubemap( new MeshBasicMaterial(), gl ) );
		gl.dispose();
		const gpu = new WebGPU.LocalCubemap( options() );
		WebGPU.removeLocalCubemap( WebGPU.applyLocalCubemap( new Nodes.MeshBasicNodeMaterial(), gpu ) );
		gpu.dispose();
		new WebGPU.LocalCubemapGroup( [ new WebGPU.LocalCubemap( options() ) ] ).dispose();
		expect( seen() ).toEqual( [] );

	} );

} );
