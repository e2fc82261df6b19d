// What used to go wrong without a word, on both entries: a PBR material bound before the probe's
// first capture, a capture on layers nothing is on, a probe disposed while in a group, and an
// envMap / envNode set by hand on a bound material. Each now warns (src/core/warnings.ts) or the
// package's lookup wins; each test has its control that stays silent. The GPU bake is stubbed:
// what is tested is what happens around it (the rendering is the browser specs').
import type { BakeSteps } from '../../src/core/probe/bakeSteps.js';
import {
	Box3, CubeTexture, Layers, Mesh, MeshBasicMaterial, MeshStandardMaterial, Object3D, REVISION, Scene, Vector3, type Material,
} from 'three';
import { afterEach, beforeEach, describe, expect, it, vi, type MockInstance } from 'vitest';
import * as WebGL from 'three-local-cubemap';

const MODERN = Number( REVISION ) >= 187;
/** A group's PBR blend needs three r171 (0.170 refuses it by name: tests/unit/refusedBinding.test.ts). */
const PBR_GROUPS = Number( REVISION ) >= 171;
const WebGPU = MODERN ? await import( 'three-local-cubemap/webgpu' ) : null;
const Nodes = MODERN ? await import( 'three/webgpu' ) : null;

const room = ( x0 = - 2 ) => ( {
	position: new Vector3( x0 + 2, 1, 0 ), box: new Box3( new Vector3( x0, 0, - 2 ), new Vector3( x0 + 4, 3, 2 ) ), resolution: 16,
} );

interface Entry {
	name: string;
	where: string;
	slot: 'envMap' | 'envNode';
	probe( x0?: number ): WebGL.LocalCubemap;
	group( probes: WebGL.LocalCubemap[] ): WebGL.LocalCubemapGroup;
	pbr(): Material;
	basic(): Material;
	apply( material: Material, source: unknown ): void;
	bound( material: Material ): unknown;
	/** A renderer capture() takes, for a probe whose bake is stubbed. */
	renderer: unknown;
	/** What the material shows through the slot, and something to set by hand there. */
	slotValue( material: Material ): unknown;
	ownValue(): unknown;
}

const webgl: Entry = {
	name: 'main entry', where: 'applyLocalCubemap', slot: 'envMap',
	probe: ( x0 ) => new WebGL.LocalCubemap( room( x0 ) ),
	group: ( probes ) => new WebGL.LocalCubemapGroup( probes ),
	pbr: () => new MeshStandardMaterial( { metalness: 1, roughness: 0, name: 'ball' } ),
	basic: () => new MeshBasicMaterial(),
	apply: ( material, source ) => WebGL.applyLocalCubemap( material as never, source as never ),
	bound: ( material ) => WebGL.getLocalCubemap( material ),
	renderer: { isWebGLRenderer: true, capabilities: { maxCubemapSize: 4096 } },
	slotValue: ( material ) => ( material as MeshStandardMaterial ).envMap,
	ownValue: () => new CubeTexture(),
};

const entries: Entry[] = [ webgl ];
if ( WebGPU && Nodes ) {

	const { cubeTexture } = await import( 'three/tsl' );
	entries.push( {
		name: 'WebGPU entry', where: 'applyLocalCubemap (WebGPU)', slot: 'envNode',
		probe: ( x0 ) => new WebGPU.LocalCubemap( room( x0 ) ) as never,
		group: ( probes ) => new WebGPU.LocalCubemapGroup( probes as never ) as never,
		pbr: () => new Nodes.MeshStandardNodeMaterial( { metalness: 1, roughness: 0, name: 'ball' } ),
		basic: () => new Nodes.MeshBasicNodeMaterial(),
		apply: ( material, source ) => WebGPU.applyLocalCubemap( material as never, source as never ),
		bound: ( material ) => WebGPU.getLocalCubemap( material ),
		renderer: { isWebGPURenderer: true, hasInitialized: () => true },
		slotValue: ( material ) => ( material as unknown as { envNode: unknown } ).envNode,
		ownValue: () => cubeTexture( new CubeTexture() ),
	} );

}

/** capture() with the GPU part stubbed: `environment` is what the bake would leave for PBR materials (its PMREM). */
function stubBake( probe: WebGL.LocalCubemap, environment: CubeTexture | null = new CubeTexture() ): void {

	const stubbed = probe as unknown as { bakeSteps(): BakeSteps; prefiltered(): unknown };
	let baked = false;
	vi.spyOn( stubbed, 'bakeSteps' ).mockImplementation( () => ( { steps: [ { name: 'colour', run: () => {

		baked = true;

	} } ], abort: () => {} } ) );
	vi.spyOn( stubbed, 'prefiltered' ).mockImplementation( () => ( baked ? environment : null ) );

}

const endOfTask = () => new Promise<void>( ( resolve ) => setTimeout( resolve, 0 ) );

let warn: MockInstance<typeof console.warn>;
beforeEach( () => {

	warn = vi.spyOn( console, 'warn' ).mockImplementation( () => {} );

} );
afterEach( () => vi.restoreAllMocks() );

const warnings = () => warn.mock.calls.map( ( call ) => String( call[ 0 ] ) );

for ( const entry of entries ) describe( `no silent black (${entry.name})`, () => {

	const uncaptured = `three-local-cubemap: ${entry.where}: the MeshStandard${entry.slot === 'envNode' ? 'Node' : ''}Material "ball" is ` +
		`bound to a probe that has not been captured yet: it has no ${entry.slot} and renders without the reflection (a metal renders ` +
		'black) until probe.capture( renderer, scene ), which gives every PBR material bound meanwhile the probe\'s prefiltered cubemap';

	it( 'a PBR material bound to a probe that gets no capture in the same task: one warning for the probe, naming the material', async () => {

		const probe = entry.probe();
		const balls = [ entry.pbr(), entry.pbr() ];
		for ( const ball of balls ) entry.apply( ball, probe );
		expect( warnings() ).toEqual( [] ); // not before the end of the task: a capture may follow
		await endOfTask();
		expect( warnings() ).toEqual( [ uncaptured ] );

	} );

	it( 'controls: bound then captured in the same task, bound after the capture, a basic material, unbound meanwhile: no warning', async () => {

		const probe = entry.probe();
		stubBake( probe );
		const ball = entry.pbr();
		entry.apply( ball, probe );
		probe.capture( entry.renderer as never, new Scene() );
		expect( entry.slotValue( ball ) ).toBeTruthy(); // the capture installed the probe's lookup
		entry.apply( entry.pbr(), probe );
		entry.apply( entry.basic(), entry.probe() );
		const unbound = entry.pbr();
		entry.apply( unbound, entry.probe() );
		( entry === webgl ? WebGL.removeLocalCubemap : WebGPU!.removeLocalCubemap )( unbound as never );
		await endOfTask();
		expect( warnings() ).toEqual( [] );

	} );

	it( 'bound, then a captureAsync() started after an await (a page building its scene, then baking): no warning', async () => {

		const probe = entry.probe();
		stubBake( probe );
		const ball = entry.pbr();
		entry.apply( ball, probe );
		await Promise.resolve();
		const capture = probe.captureAsync( entry.renderer as never, new Scene() );
		expect( probe.capturing ).toBe( true );
		await endOfTask();
		expect( warnings() ).toEqual( [] );
		await capture;
		expect( probe.capturing ).toBe( false );
		expect( entry.slotValue( ball ) ).toBeTruthy();

	} );

	it.runIf( PBR_GROUPS )( 'a PBR material bound to a group whose probes get no capture in the same task: one warning for the group, naming the material', async () => {

		const group = entry.group( [ entry.probe(), entry.probe( 2 ) ] );
		for ( const ball of [ entry.pbr(), entry.pbr() ] ) entry.apply( ball, group );
		expect( warnings() ).toEqual( [] );
		await endOfTask();
		expect( warnings() ).toEqual( [ `three-local-cubemap: ${entry.where}: the MeshStandard${entry.slot === 'envNode' ? 'Node' : ''}Material ` +
			`"ball" is bound to a group whose probes have not been captured yet: it has no ${entry.slot} and renders without the reflection ` +
			'(a metal renders black) until group.capture( renderer, scene ), which gives every PBR material bound meanwhile the blend of ' +
			'the probes\' prefiltered cubemaps' ] );

	} );

	it.runIf( PBR_GROUPS )( 'bound to a group, then its captureAsync() started after an await: no warning', async () => {

		const probes = [ entry.probe(), entry.probe( 2 ) ];
		probes.forEach( ( probe ) => stubBake( probe ) );
		const group = entry.group( probes );
		entry.apply( entry.pbr(), group );
		await Promise.resolve();
		const capture = group.captureAsync( entry.renderer as never, new Scene() );
		expect( group.capturing ).toBe( true );
		await endOfTask();
		expect( warnings() ).toEqual( [] );
		await capture;
		expect( group.capturing ).toBe( false );

	} );

	it.runIf( PBR_GROUPS )( 'controls for a group: bound then captured in the same task, a basic material, unbound meanwhile: no warning', async () => {

		const probes = [ entry.probe(), entry.probe( 2 ) ];
		probes.forEach( ( probe ) => stubBake( probe ) );
		const group = entry.group( probes );
		const ball = entry.pbr();
		entry.apply( ball, group );
		group.capture( entry.renderer as never, new Scene() );
		expect( entry.slotValue( ball ) ).toBeTruthy(); // the capture installed the group's blend
		entry.apply( entry.basic(), entry.group( [ entry.probe() ] ) );
		const unbound = entry.pbr();
		entry.apply( unbound, entry.group( [ entry.probe() ] ) );
		( entry === webgl ? WebGL.removeLocalCubemap : WebGPU!.removeLocalCubemap )( unbound as never );
		await endOfTask();
		expect( warnings() ).toEqual( [] );

	} );

	it( `an ${entry.slot} set by hand after applyLocalCubemap and before the first capture: the probe's lookup wins, with a warning`, () => {

		const probe = entry.probe();
		stubBake( probe );
		const ball = entry.pbr();
		entry.apply( ball, probe );
		const own = entry.ownValue();
		Object.assign( ball, { [ entry.slot ]: own } );
		probe.capture( entry.renderer as never, new Scene() );
		expect( entry.slotValue( ball ) ).not.toBe( own );
		expect( entry.slotValue( ball ) ).toBeTruthy();
		expect( entry.bound( ball ) ).toBe( probe );
		expect( warnings() ).toEqual( [ `three-local-cubemap: ${entry.where}: the MeshStandard${entry.slot === 'envNode' ? 'Node' : ''}` +
			`Material "ball"'s ${entry.slot} was set by hand while the material is bound to a probe; the probe's lookup replaces it` +
			`${entry.slot === 'envNode' ? ' at the probe\'s capture' : ''} (call removeLocalCubemap( material ) first to give it an ` +
			`${entry.slot} of your own)` ] );
		// Control: removeLocalCubemap first, and the material keeps what it is given.
		( entry === webgl ? WebGL.removeLocalCubemap : WebGPU!.removeLocalCubemap )( ball as never );
		Object.assign( ball, { [ entry.slot ]: own } );
		probe.capture( entry.renderer as never, new Scene() );
		expect( entry.slotValue( ball ) ).toBe( own );
		expect( warnings() ).toHaveLength( 1 );

	} );

	it( 'capture( …, { layers } ) with layers no object is on warns once, naming the mask; an object on them silences it', () => {

		const probe = entry.probe();
		stubBake( probe );
		const scene = new Scene();
		const wall = new Mesh( undefined, new MeshBasicMaterial() );
		scene.add( wall, new Object3D() );
		const layers = new Layers();
		layers.set( 2 );
		layers.enable( 5 );
		probe.capture( entry.renderer as never, scene, { layers } );
		probe.capture( entry.renderer as never, scene, { layers } ); // once per probe and mask
		const where = entry.where === 'applyLocalCubemap' ? 'LocalCubemap' : 'LocalCubemap (WebGPU)';
		expect( warnings() ).toEqual( [ `three-local-cubemap: ${where}: capture(): no visible object of the scene is on the capture's ` +
			'layers (mask 36: layers 2, 5); the cubemap is empty (transparent black: black reflections, no shadow). Enable those layers on ' +
			'the objects to capture ( object.layers.enable( n ) ), or capture without the layers option' ] );
		// Controls: the default layer (the wall is on 0), and the wall on layer 5.
		probe.capture( entry.renderer as never, scene );
		wall.layers.enable( 5 );
		const other = entry.probe();
		stubBake( other );
		other.capture( entry.renderer as never, scene, { layers } );
		expect( warnings() ).toHaveLength( 1 );

	} );

	it( 'disposing a probe that is in a group: it leaves the group with a warning saying what the group\'s materials lose', () => {

		const [ a, b ] = [ entry.probe(), entry.probe() ];
		const group = entry.group( [ a, b ] );
		entry.apply( entry.basic(), group );
		a.dispose();
		expect( group.probes ).toEqual( [ b ] );
		const where = entry.where === 'applyLocalCubemap' ? 'LocalCubemapGroup' : 'LocalCubemapGroup (WebGPU)';
		expect( warnings() ).toEqual( [ `three-local-cubemap: ${where}: a probe of the group was disposed while in it; it left the group ` +
			'(1 probe remains), and the materials bound to the group no longer blend it: where only it reached they show black (the group ' +
			'has no fallback). Call group.remove( probe ) before probe.dispose() to take a probe out on purpose' ] );
		// Controls: removed first, then disposed; the group's own dispose(): the materials-unbound warning only.
		const c = entry.probe();
		group.add( c );
		group.remove( c );
		c.dispose();
		expect( warnings() ).toHaveLength( 1 );
		group.dispose();
		expect( warnings() ).toHaveLength( 2 );
		expect( warnings()[ 1 ] ).toMatch( /LocalCubemapGroup.dispose\(\)( \(WebGPU\))?: 1 material was still bound to the group/ );

	} );

} );
