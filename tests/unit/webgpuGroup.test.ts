// three-local-cubemap/webgpu's LocalCubemapGroup in Node: the main group's options, errors, blend
// order and shares (one shared implementation), the bindings of node materials and of combined
// mode's StereoReflector, and the refusals of the other entry's probes and groups. The pixels are
// tested in the browser (tests/browser/webgpu-two-rooms.spec.ts, webgpu-combined.spec.ts).
import { Box3, REVISION, Vector3 } from 'three';
import { describe, expect, it, vi } from 'vitest';
import * as WebGL from 'three-local-cubemap';

// Loaded only where it can load: r170's three/webgpu build needs browser globals at import.
const MODERN = Number( REVISION ) >= 187;
const WebGPU = MODERN ? await import( 'three-local-cubemap/webgpu' ) : ( null as never as typeof import( 'three-local-cubemap/webgpu' ) );
const Nodes = MODERN ? await import( 'three/webgpu' ) : ( null as never as typeof import( 'three/webgpu' ) );

/** Two overlapping rooms, the east one with a higher priority and a fade. */
function rooms() {

	return [
		{ position: new Vector3( - 2, 1, 0 ), box: new Box3( new Vector3( - 4, 0, - 2 ), new Vector3( 0, 3, 2 ) ), resolution: 16,
			influence: new Box3( new Vector3( - 4, 0, - 2 ), new Vector3( 0.5, 3, 2 ) ), blendDistance: 0.5 },
		{ position: new Vector3( 2, 1, 0 ), box: new Box3( new Vector3( 0, 0, - 2 ), new Vector3( 4, 3, 2 ) ), resolution: 16,
			influence: new Box3( new Vector3( - 0.5, 0, - 2 ), new Vector3( 4, 3, 2 ) ), blendDistance: 0.5, priority: 1 },
	];

}

function errorOf( make: () => unknown ): string {

	try {

		make();
		return '';

	} catch ( error ) {

		return ( error as Error ).message;

	}

}

describe.runIf( MODERN )( 'LocalCubemapGroup of the WebGPU entry (three r187+)', () => {

	it( 'has the main group\'s options, errors, blend order and shares', () => {

		const gl = rooms().map( ( o ) => new WebGL.LocalCubemap( o ) );
		const gpu = rooms().map( ( o ) => new WebGPU.LocalCubemap( o ) );
		const glGroup = new WebGL.LocalCubemapGroup( gl );
		const gpuGroup = new WebGPU.LocalCubemapGroup( gpu );
		expect( gpuGroup.order.map( ( p ) => gpu.indexOf( p ) ) ).toEqual( glGroup.order.map( ( p ) => gl.indexOf( p ) ) );
		expect( gpuGroup.maxProbesPerMaterial ).toBe( 4 );
		for ( let i = 0; i < 200; i ++ ) {

			const point = new Vector3( Math.random() * 9 - 4.5, Math.random() * 3, Math.random() * 4 - 2 );
			expect( gpuGroup.sharesAt( point ) ).toEqual( glGroup.sharesAt( point ) );

		}

		const refused = [
			{ maxProbesPerMaterial: 0 }, { maxProbesPerMaterial: 9 }, { maxProbesPerMaterial: 2.5 }, { fallback: 42 }, { fallbak: null },
		];
		for ( const bad of refused ) {

			const webgl = errorOf( () => new WebGL.LocalCubemapGroup( [], bad as never ) );
			const webgpu = errorOf( () => new WebGPU.LocalCubemapGroup( [], bad as never ) );
			expect( webgl, JSON.stringify( bad ) ).not.toBe( '' );
			expect( webgpu.replace( 'LocalCubemapGroup (WebGPU):', 'LocalCubemapGroup:' ) ).toBe( webgl );

		}

		// Each entry's group takes its own probes only.
		expect( () => new WebGPU.LocalCubemapGroup( gl as never ) )
			.toThrow( /LocalCubemapGroup \(WebGPU\): add\(\): probe must be a LocalCubemap/ );
		expect( () => new WebGL.LocalCubemapGroup( gpu as never ) ).toThrow( /LocalCubemapGroup: add\(\): probe must be a LocalCubemap/ );
		// A probe's group options are validated at update(), as in the main entry.
		gpu[ 0 ].blendDistance = - 1;
		expect( () => gpu[ 0 ].update() ).toThrow( /LocalCubemap \(WebGPU\): blendDistance must be a finite number >= 0, got number -1/ );
		gpu[ 0 ].blendDistance = 0.5;
		gpu[ 0 ].update();

	} );

	it( 'binds node materials (envNode), unbinds exactly, and refuses the main entry\'s groups', () => {

		const gpu = rooms().map( ( o ) => new WebGPU.LocalCubemap( o ) );
		const group = new WebGPU.LocalCubemapGroup( gpu );
		const basic = new Nodes.MeshBasicNodeMaterial();
		WebGPU.applyLocalCubemap( basic, group );
		expect( ( basic as unknown as { envNode: unknown } ).envNode ).toBeTruthy();
		expect( WebGPU.getLocalCubemap( basic ) ).toBe( group );
		WebGPU.removeLocalCubemap( basic );
		expect( ( basic as unknown as { envNode: unknown } ).envNode ).toBe( null );
		expect( WebGPU.getLocalCubemap( basic ) ).toBe( null );

		// A PBR material waits for the probes' PMREMs (the first capture).
		const standard = WebGPU.applyLocalCubemap( new Nodes.MeshStandardNodeMaterial(), group );
		expect( ( standard as unknown as { envNode: unknown } ).envNode ).toBe( null );
		expect( WebGPU.getLocalCubemap( standard ) ).toBe( group );

		expect( () => WebGPU.applyLocalCubemap( new Nodes.MeshBasicNodeMaterial(), new WebGPU.LocalCubemapGroup( [] ) ) )
			.toThrow( /applyLocalCubemap \(WebGPU\): the LocalCubemapGroup has no probes/ );
		const glGroup = new WebGL.LocalCubemapGroup( rooms().map( ( o ) => new WebGL.LocalCubemap( o ) ) );
		expect( () => WebGPU.applyLocalCubemap( new Nodes.MeshBasicNodeMaterial(), glGroup as never ) )
			.toThrow( /probe is a LocalCubemap or LocalCubemapGroup of the main entry \(WebGLRenderer\)/ );

		// Disposing the group unbinds what is still bound, with one warning for the group (both entries' rule).
		const warn = vi.spyOn( console, 'warn' ).mockImplementation( () => {} );
		WebGPU.applyLocalCubemap( basic, group );
		group.dispose();
		expect( warn ).toHaveBeenCalledTimes( 1 );
		expect( String( warn.mock.calls[ 0 ][ 0 ] ) ).toMatch( /LocalCubemapGroup\.dispose\(\) \(WebGPU\): 2 materials were still bound to the group \(MeshStandardNodeMaterial, MeshBasicNodeMaterial\)/ );
		expect( WebGPU.getLocalCubemap( basic ) ).toBe( null );
		expect( WebGPU.getLocalCubemap( standard ) ).toBe( null );
		warn.mockRestore();

	} );

	it( 'combined mode: StereoReflector takes this entry\'s probe or group and refuses the main entry\'s', () => {

		const gpu = rooms().map( ( o ) => new WebGPU.LocalCubemap( o ) );
		const group = new WebGPU.LocalCubemapGroup( gpu );
		const plain = new WebGPU.StereoReflector();
		const withProbe = new WebGPU.StereoReflector( undefined, { probe: gpu[ 0 ] } );
		const withGroup = new WebGPU.StereoReflector( undefined, { probe: group } );
		expect( withProbe.probe ).toBe( gpu[ 0 ] );
		expect( withGroup.probe ).toBe( group );
		// The colour node changes with the mode (the probe's lookup under the planar pass).
		expect( withProbe.material.colorNode ).not.toBe( plain.material.colorNode );
		withProbe.probe = null;
		expect( withProbe.probe ).toBe( null );
		expect( () => new WebGPU.StereoReflector( undefined, { probe: new WebGL.LocalCubemap( rooms()[ 0 ] ) as never } ) )
			.toThrow( /StereoReflector \(WebGPU\): probe is a LocalCubemap or LocalCubemapGroup of the main entry/ );
		expect( () => new WebGPU.StereoReflector( undefined, { probe: 42 as never } ) )
			.toThrow( /probe must be a LocalCubemap, a LocalCubemapGroup or null, got number 42/ );
		expect( () => new WebGPU.StereoReflector( undefined, { probe: new WebGPU.LocalCubemapGroup( [] ) } ) )
			.toThrow( /the LocalCubemapGroup has no probes/ );
		// A disposed probe or group turns combined mode off, with a warning (as in the WebGL entry).
		const warn = vi.spyOn( console, 'warn' ).mockImplementation( () => {} );
		withProbe.probe = gpu[ 1 ];
		gpu[ 1 ].dispose();
		expect( withProbe.probe ).toBe( null );
		group.dispose();
		expect( withGroup.probe ).toBe( null );
		expect( warn.mock.calls.map( ( call ) => String( call[ 0 ] ) ) ).toEqual( [
			// gpu[ 1 ] is in the group too: it leaves it, with the group's warning.
			expect.stringMatching( /LocalCubemapGroup \(WebGPU\): a probe of the group was disposed while in it; it left the group/ ),
			expect.stringMatching( /StereoReflector \(WebGPU\): its probe was disposed while the mirror used it; combined mode is off/ ),
			expect.stringMatching( /StereoReflector \(WebGPU\): its group was disposed while the mirror used it/ ),
		] );
		warn.mockRestore();
		for ( const mirror of [ plain, withProbe, withGroup ] ) mirror.dispose();

	} );

} );
