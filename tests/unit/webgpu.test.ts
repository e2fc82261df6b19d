// three-local-cubemap/webgpu in Node: the same options and errors as the main entry, the clear
// refusals of what this entry does not take (other materials, WebGL probes), shadows bound and put back,
// and the three.js revision check. Rendering is tested in the browser (tests/browser/webgpu-*).
import { Box3, Color, Matrix4, MeshBasicMaterial, MeshPhysicalMaterial, MeshToonMaterial, PointLight, REVISION, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import * as WebGL from 'three-local-cubemap';
import { assertWebGPURevision } from '../../src/webgpu/revision.js';

// Loaded only where it can load: r170's three/webgpu build needs browser globals at import.
const MODERN = Number( REVISION ) >= 187;
const WebGPU = MODERN ? await import( 'three-local-cubemap/webgpu' ) : ( null as never as typeof import( 'three-local-cubemap/webgpu' ) );

const ok = () => ( { position: new Vector3( 0.5, 1, 0 ), box: new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) ),
	resolution: 16 } );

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
		expect( () => assertWebGPURevision( 'X', '186' ) )
			.toThrow( /three-local-cubemap: X: three-local-cubemap\/webgpu needs three r187 or later, this page has r186; upgrade three, or use the WebGL entry/ );
		expect( () => assertWebGPURevision( 'X', 'dev' ) ).toThrow( /needs three r187/ );

	} );

	// The matrix's r170 leg loads three r170 here: the entry must refuse it at once, clearly.
	it( `on this leg (three r${REVISION}) the check ${MODERN ? 'passes and the probe is made' : 'refuses the release'}`, () => {

		const message = MODERN ? errorOf( () => new WebGPU.LocalCubemap( ok() ) )
			: errorOf( () => assertWebGPURevision( 'LocalCubemap (WebGPU)' ) );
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
			expect( webgpu.replace( 'LocalCubemap (WebGPU):', 'LocalCubemap:' ).replace( / \(three\/webgpu\)|a CubeRenderTarget/g, '' ) )
				.toBe( webgl.replace( /a WebGLCubeRenderTarget/g, '' ) );

		}

	} );

	it( 'capture() needs an initialised WebGPURenderer; a WebGLRenderer is sent to the main entry', async () => {

		const { WebGPURenderer } = await import( 'three/webgpu' );
		const probe = new WebGPU.LocalCubemap( ok() );
		const scene = new ( await import( 'three' ) ).Scene();
		expect( () => probe.capture( { isWebGLRenderer: true } as never, scene ) )
			.toThrow( /capture\(\) needs a WebGPURenderer \(three\/webgpu\); for WebGLRenderer use the main entry, three-local-cubemap/ );
		const uninitialised = Object.create( WebGPURenderer.prototype ) as InstanceType<typeof WebGPURenderer>;
		Object.assign( uninitialised, { isWebGPURenderer: true, hasInitialized: () => false } );
		expect( () => probe.capture( uninitialised, scene ) ).toThrow( /not initialised yet; await renderer\.init\(\) first/ );
		expect( () => probe.capture( uninitialised, scene, { layers: 3 } as never ) ).toThrow( /capture\(\): layers must be a THREE\.Layers/ );
		probe.dispose();

	} );

	it( 'applyLocalCubemap takes node materials and this entry\'s probes, and says what is not here yet', async () => {

		const { MeshBasicNodeMaterial, MeshNormalNodeMaterial, MeshStandardNodeMaterial, MeshToonNodeMaterial } = await import( 'three/webgpu' );
		const probe = new WebGPU.LocalCubemap( ok() );
		const glProbe = new WebGL.LocalCubemap( ok() );
		// @ts-expect-error tsc refuses what the entry cannot extend (this line fails the typecheck if the type is widened)
		expect( () => WebGPU.applyLocalCubemap( new MeshToonMaterial(), probe ) )
			.toThrow( /MeshToonMaterial cannot be extended; use MeshBasicNodeMaterial, .*or the plain materials of those five kinds/ );
		// @ts-expect-error a MeshToonNodeMaterial is refused at compile time too
		expect( () => WebGPU.applyLocalCubemap( new MeshToonNodeMaterial(), probe ) ).toThrow( /MeshToonNodeMaterial cannot be extended/ );
		// @ts-expect-error a MeshNormalNodeMaterial too
		expect( () => WebGPU.applyLocalCubemap( new MeshNormalNodeMaterial(), probe ) ).toThrow( /MeshNormalNodeMaterial cannot be extended/ );
		// A plain material of a known kind: WebGPURenderer converts it at each build, envNode included.
		const plain = WebGPU.applyLocalCubemap( new MeshBasicMaterial(), probe );
		expect( ( plain as unknown as { envNode: unknown } ).envNode ).toBeTruthy();
		WebGPU.removeLocalCubemap( plain );
		expect( Object.prototype.hasOwnProperty.call( plain, 'envNode' ) ).toBe( false );
		expect( () => WebGPU.applyLocalCubemap( new MeshBasicNodeMaterial(), glProbe as never ) )
			.toThrow( /probe is a LocalCubemap or LocalCubemapGroup of the main entry \(WebGLRenderer\); make it with the one of three-local-cubemap\/webgpu/ );
		expect( () => WebGPU.applyLocalCubemap( new MeshBasicNodeMaterial(), probe, { reflection: true } as never ) )
			.toThrow( /options has unknown key "reflection"/ );
		// Well-formed shadows bind (badly formed ones get the main entry's error, below): an own
		// setupLightingModel and cache key, both put back exactly on remove.
		const shadowedMaterial = new MeshStandardNodeMaterial();
		expect( () => WebGPU.applyLocalCubemap( shadowedMaterial, probe, { shadows: [ { light: new PointLight(), softness: 1 } ] } ) )
			.not.toThrow();
		expect( Object.prototype.hasOwnProperty.call( shadowedMaterial, 'setupLightingModel' ) ).toBe( true );
		expect( shadowedMaterial.customProgramCacheKey() ).toMatch( /localCubemapShadows\d+$/ );
		WebGPU.removeLocalCubemap( shadowedMaterial );
		expect( Object.prototype.hasOwnProperty.call( shadowedMaterial, 'setupLightingModel' ) ).toBe( false );
		expect( Object.prototype.hasOwnProperty.call( shadowedMaterial, 'customProgramCacheKey' ) ).toBe( false );
		// A plain material too (WebGPURenderer copies own properties when it converts).
		const plainLambert = new ( await import( 'three' ) ).MeshLambertMaterial();
		WebGPU.applyLocalCubemap( plainLambert, probe, { reflections: false, shadows: [ { light: new PointLight(), softness: 0 } ] } );
		expect( Object.prototype.hasOwnProperty.call( plainLambert, 'setupLightingModel' ) ).toBe( true );
		WebGPU.removeLocalCubemap( plainLambert );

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

	it( 'the material options are the main entry\'s: the same errors for the same bad options', async () => {

		const { MeshStandardNodeMaterial } = await import( 'three/webgpu' );
		const { MeshStandardMaterial } = await import( 'three' );
		const probe = new WebGPU.LocalCubemap( ok() );
		const glProbe = new WebGL.LocalCubemap( ok() );
		const bad: unknown[] = [
			null,
			{ reflection: true },
			{ reflections: 1 },
			{ refraction: 1.5 },
			{ refraction: { ior: 1 } },
			{ refraction: { ior: 1.5, thickness: - 1 } },
			{ refraction: { ior: 1.5, dispersion: Number.NaN } },
			{ refraction: { ior: 1.5, absorption: 0.5 } },
			{ refraction: { ior: 1.5, absorption: new Color( 2, 0, 0 ) } },
			{ refraction: { ior: 1.5, iorr: 2 } },
			{ shadows: {} },
			{ shadows: [ { light: 'sun', softness: 1 } ] },
			{ shadows: [ { light: new PointLight(), softness: - 1 } ] },
			{ shadows: [ { light: new PointLight(), softness: Number.NaN } ] },
			{ shadows: [ { light: new PointLight(), softness: 1, soft: 2 } ] },
		];
		for ( const options of bad ) {

			const webgl = errorOf( () => WebGL.applyLocalCubemap( new MeshStandardMaterial(), glProbe, options as never ) );
			const webgpu = errorOf( () => WebGPU.applyLocalCubemap( new MeshStandardNodeMaterial(), probe, options as never ) );
			expect( webgl, JSON.stringify( options ) ).not.toBe( '' );
			expect( webgpu.replace( 'applyLocalCubemap (WebGPU):', 'applyLocalCubemap:' ), JSON.stringify( options ) ).toBe( webgl );

		}

		// Shadows on a material without direct lighting: the main entry's error too.
		const light = new PointLight();
		const basicError = errorOf( () => WebGL.applyLocalCubemap( new MeshBasicMaterial(), glProbe, { shadows: [ { light, softness: 1 } ] } ) );
		expect( basicError ).toMatch( /MeshBasicMaterial has no direct lighting to shadow/ );
		expect( errorOf( () => WebGPU.applyLocalCubemap( new MeshBasicMaterial(), probe, { shadows: [ { light, softness: 1 } ] } ) )
			.replace( ' (WebGPU)', '' ) ).toBe( basicError );
		const duplicate = { shadows: [ { light, softness: 1 }, { light, softness: 2 } ] };
		expect( errorOf( () => WebGPU.applyLocalCubemap( new MeshStandardNodeMaterial(), probe, duplicate ) ).replace( ' (WebGPU)', '' ) )
			.toBe( errorOf( () => WebGL.applyLocalCubemap( new MeshStandardMaterial(), glProbe, duplicate ) ) );

		expect( errorOf( () => {

			probe.distanceRoughness = 2;

		} ).replace( ' (WebGPU)', '' ) ).toBe( errorOf( () => {

			glProbe.distanceRoughness = 2;

		} ) );
		probe.distanceRoughness = 0.5;
		expect( probe.distanceRoughness ).toBe( 0.5 );
		expect( probe.distanceRoughnessNode.value ).toBe( 0.5 );
		probe.dispose();
		glProbe.dispose();

	} );

	it( 'refraction binds on all five node materials (and plain ones) and is put back exactly', async () => {

		const T = await import( 'three/webgpu' );
		const probe = new WebGPU.LocalCubemap( ok() );
		const makers = [ () => new T.MeshBasicNodeMaterial(), () => new T.MeshLambertNodeMaterial(), () => new T.MeshPhongNodeMaterial(),
			() => new T.MeshStandardNodeMaterial(), () => new T.MeshPhysicalNodeMaterial(), () => new MeshBasicMaterial() ];
		for ( const make of makers ) for ( const reflections of [ true, false ] ) {

			const material = make();
			const slots = material as unknown as Record<string, unknown>;
			const before = [ 'backdropNode', 'backdropAlphaNode', 'setupEnvironment',
				'envNode' ].map( ( k ) => [ k, Object.prototype.hasOwnProperty.call( material, k ), slots[ k ] ] );
			WebGPU.applyLocalCubemap( material, probe,
				{ reflections, refraction: { ior: 1.33, thickness: 0.5, dispersion: 1, absorption: new Color( 0.5, 0.7, 0.9 ) } } );
			const pbr = ( material as unknown as { isMeshStandardMaterial?: boolean } ).isMeshStandardMaterial === true;
			// PBR refraction samples the probe's PMREM: it comes with the first capture (none here).
			expect( slots.backdropNode ? 'set' : 'none', material.type ).toBe( pbr ? 'none' : 'set' );
			// Basic, Lambert, Phong: three's envmap combine is off while refracting (the WebGL chunk replaces it too).
			if ( ! pbr ) expect( ( slots.setupEnvironment as () => unknown )() ).toBe( null );
			WebGPU.removeLocalCubemap( material );
			const after = [ 'backdropNode', 'backdropAlphaNode', 'setupEnvironment',
				'envNode' ].map( ( k ) => [ k, Object.prototype.hasOwnProperty.call( material, k ), slots[ k ] ] );
			expect( after, material.type ).toEqual( before );

		}

		// New optics on the same binding: uniform values, the same nodes, no rebuild.
		const water = new T.MeshBasicNodeMaterial();
		WebGPU.applyLocalCubemap( water, probe, { refraction: { ior: 1.33 } } );
		const { backdropNode, version } = water as unknown as { backdropNode: unknown; version: number };
		WebGPU.applyLocalCubemap( water, probe,
			{ refraction: { ior: 1.5, thickness: 1, dispersion: 2, absorption: new Color( 0.5, 0.6, 0.7 ) } } );
		expect( ( water as unknown as { backdropNode: unknown } ).backdropNode ).toBe( backdropNode );
		expect( water.version ).toBe( version );
		WebGPU.removeLocalCubemap( water );

		// A transmissive Physical material: the refraction takes over transmission as in the main entry, and gives it back.
		for ( const glass of [ new T.MeshPhysicalNodeMaterial( { transmission: 0.6 } ), new MeshPhysicalMaterial( { transmission: 0.6 } ) ] ) {

			WebGPU.applyLocalCubemap( glass, probe, { refraction: { ior: 1.5 } } );
			expect( glass.transmission ).toBe( 0 );
			glass.transmission = 0.8;
			WebGPU.removeLocalCubemap( glass );
			expect( glass.transmission ).toBe( 0.8 );
			expect( Object.prototype.hasOwnProperty.call( glass, 'transmission' ) ).toBe( false );

		}

		probe.dispose();

	} );

} );
