// three-local-cubemap/webgpu in Node: the same options and errors as the main entry, the clear
// refusals of what this entry does not take (other materials, WebGL probes, shadows, refraction),
// and the three.js revision check. Rendering is tested in the browser (tests/browser/webgpu-*).
import { Box3, Matrix4, MeshBasicMaterial, MeshToonMaterial, REVISION, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import * as WebGL from 'three-local-cubemap';
import { assertWebGPURevision } from '../../src/webgpu/revision.js';

// Loaded only where it can load: r170's three/webgpu build needs browser globals at import.
const MODERN = Number( REVISION ) >= 187;
const WebGPU = MODERN ? await import( 'three-local-cubemap/webgpu' ) : ( null as never as typeof import( 'three-local-cubemap/webgpu' ) );

const ok = () => ( { position: new Vector3( 0.5, 1, 0 ), box: new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) ), resolution: 16 } );

/** The error a constructor throws, or '' when it does not. */
function errorOf( make: () => unknown ): string {

	try {

		make();
		return '';

	} catch ( error ) {

		return ( error as Error ).message;

	}

}

describe( 'the three.js revision the WebGPU entry needs', () => {

	it( 'r187 and later pass; older releases get an error naming both revisions and the way out', () => {

		expect( () => assertWebGPURevision( 'X', '187' ) ).not.toThrow();
		expect( () => assertWebGPURevision( 'X', '190' ) ).not.toThrow();
		expect( () => assertWebGPURevision( 'X', '186' ) ).toThrow( /three-local-cubemap: X: three-local-cubemap\/webgpu needs three r187 or later, this page has r186; upgrade three, or use the WebGL entry/ );
		expect( () => assertWebGPURevision( 'X', 'dev' ) ).toThrow( /needs three r187/ );

	} );

	// The matrix's r170 leg loads three r170 here: the entry must refuse it at once, clearly.
	it( `on this leg (three r${REVISION}) the check ${MODERN ? 'passes and the probe is made' : 'refuses the release'}`, () => {

		const message = MODERN ? errorOf( () => new WebGPU.LocalCubemap( ok() ) ) : errorOf( () => assertWebGPURevision( 'LocalCubemap (webgpu)' ) );
		if ( MODERN ) expect( message ).toBe( '' );
		else expect( message ).toMatch( new RegExp( `needs three r187 or later, this page has r${REVISION}` ) );

	} );

} );

describe.runIf( MODERN )( 'the WebGPU LocalCubemap and applyLocalCubemap (three r187+)', () => {

	it( 'gives the same errors as the main entry for the same bad options', () => {

		const bad: Array<Record<string, unknown>> = [
			{ resolutoin: 64 },
			{ position: new Vector3( NaN, 0, 0 ) },
			{ position: new Vector3( 9, 9, 9 ) },
			{ box: new Box3() },
			{ box: new Box3( new Vector3( - 1, 0, - 1 ), new Vector3( 1, 0, 1 ) ) },
			{ boxMatrix: new Matrix4().makeScale( 0, 1, 1 ) },
			{ near: 0 },
			{ resolution: 0 },
			{ resolution: 8192 },
			{ texture: 42 },
		];
		for ( const change of bad ) {

			const webgl = errorOf( () => new WebGL.LocalCubemap( { ...ok(), ...change } as never ) );
			const webgpu = errorOf( () => new WebGPU.LocalCubemap( { ...ok(), ...change } as never ) );
			expect( webgl, JSON.stringify( Object.keys( change ) ) ).not.toBe( '' );
			// Both probes know the group options too (influence, blendDistance, priority).
			expect( webgpu.replace( 'LocalCubemap (webgpu):', 'LocalCubemap:' ).replace( / \(three\/webgpu\)|a CubeRenderTarget/g, '' ) )
				.toBe( webgl.replace( /a WebGLCubeRenderTarget/g, '' ) );

		}

	} );

	it( 'capture() needs an initialised WebGPURenderer; a WebGLRenderer is sent to the main entry', async () => {

		const { WebGPURenderer } = await import( 'three/webgpu' );
		const probe = new WebGPU.LocalCubemap( ok() );
		const scene = new ( await import( 'three' ) ).Scene();
		expect( () => probe.capture( { isWebGLRenderer: true } as never, scene ) ).toThrow( /capture\(\) needs a WebGPURenderer \(three\/webgpu\); for WebGLRenderer use the main entry, three-local-cubemap/ );
		const uninitialised = Object.create( WebGPURenderer.prototype ) as InstanceType<typeof WebGPURenderer>;
		Object.assign( uninitialised, { isWebGPURenderer: true, hasInitialized: () => false } );
		expect( () => probe.capture( uninitialised, scene ) ).toThrow( /not initialised yet; await renderer\.init\(\) first/ );
		expect( () => probe.capture( uninitialised, scene, { layers: 3 } as never ) ).toThrow( /capture\(\): layers must be a THREE\.Layers/ );
		probe.dispose();

	} );

	it( 'applyLocalCubemap takes node materials and this entry\'s probes, and says what is not here yet', async () => {

		const { MeshBasicNodeMaterial, MeshStandardNodeMaterial, MeshToonNodeMaterial } = await import( 'three/webgpu' );
		const probe = new WebGPU.LocalCubemap( ok() );
		const glProbe = new WebGL.LocalCubemap( ok() );
		expect( () => WebGPU.applyLocalCubemap( new MeshToonMaterial(), probe ) ).toThrow( /MeshToonMaterial cannot be extended; use MeshBasicNodeMaterial, .*or the plain materials of those five kinds/ );
		expect( () => WebGPU.applyLocalCubemap( new MeshToonNodeMaterial(), probe ) ).toThrow( /MeshToonNodeMaterial cannot be extended/ );
		// A plain material of a known kind: WebGPURenderer converts it at each build, envNode included.
		const plain = WebGPU.applyLocalCubemap( new MeshBasicMaterial(), probe );
		expect( ( plain as unknown as { envNode: unknown } ).envNode ).toBeTruthy();
		WebGPU.removeLocalCubemap( plain );
		expect( Object.prototype.hasOwnProperty.call( plain, 'envNode' ) ).toBe( false );
		expect( () => WebGPU.applyLocalCubemap( new MeshBasicNodeMaterial(), glProbe as never ) ).toThrow( /probe is a LocalCubemap or LocalCubemapGroup of the main entry \(WebGLRenderer\); make it with the one of three-local-cubemap\/webgpu/ );
		expect( () => WebGPU.applyLocalCubemap( new MeshBasicNodeMaterial(), probe, { reflection: true } as never ) ).toThrow( /options has unknown key "reflection"/ );
		expect( () => WebGPU.applyLocalCubemap( new MeshStandardNodeMaterial(), probe, { shadows: [ { light: 'sun' } ] } ) ).toThrow( /soft shadows are not in the WebGPU entry yet/ );
		expect( () => WebGPU.applyLocalCubemap( new MeshStandardNodeMaterial(), probe, { refraction: { ior: 1.5 } } ) ).toThrow( /refraction is not in the WebGPU entry yet/ );

		// Bound, then restored exactly: a material with an envNode of its own gets it back.
		const basic = new MeshBasicNodeMaterial();
		const own = basic.envNode;
		WebGPU.applyLocalCubemap( basic, probe );
		expect( basic.envNode ).not.toBe( own );
		expect( WebGPU.getLocalCubemap( basic ) ).toBe( probe );
		WebGPU.removeLocalCubemap( basic );
		expect( basic.envNode ).toBe( own );
		expect( WebGPU.getLocalCubemap( basic ) ).toBe( null );

		// A PBR material bound before the first capture has nothing to sample yet: envNode stays its own.
		const pbr = new MeshStandardNodeMaterial();
		WebGPU.applyLocalCubemap( pbr, probe );
		expect( pbr.envNode ).toBe( null );
		WebGPU.removeLocalCubemap( pbr );
		probe.dispose();
		glProbe.dispose();

	} );

} );
