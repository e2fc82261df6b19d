// Every refusal of the WebGPU entry's applyLocalCubemap, made on a node material bound to probe (or
// group) A with probe (or group) B: the material is exactly what it was (own properties by identity:
// envNode, backdrop, setupLightingModel, a taken-over transmission; the cache key three builds by;
// the version), still bound to A, and neither A nor B gained or lost a listener.
import { Box3, CubeTexture, LinearFilter, MeshPhongMaterial, MeshToonMaterial, PointLight, REVISION, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import * as WebGL from 'three-local-cubemap';
import {
	badMaterialOptions, errorOf, expectSameState, listenerState, materialState, optionsLabel, webglProgramState,
} from './bindingState.js';

// Loaded only where it can load: r170's three/webgpu build needs browser globals at import.
const MODERN = Number( REVISION ) >= 187;
const WebGPU = MODERN ? await import( 'three-local-cubemap/webgpu' ) : ( null as never as typeof import( 'three-local-cubemap/webgpu' ) );
const Nodes = MODERN ? await import( 'three/webgpu' ) : ( null as never as typeof import( 'three/webgpu' ) );

type Probe = InstanceType<typeof WebGPU.LocalCubemap>;
type Group = InstanceType<typeof WebGPU.LocalCubemapGroup>;
type Material = import( 'three-local-cubemap/webgpu' ).LocalCubemapNodeMaterial;

const roomOptions = ( x0: number ) => {

	const box = new Box3( new Vector3( x0, 0, - 2 ), new Vector3( x0 + 4, 3, 2 ) );
	return { position: box.getCenter( new Vector3() ), box, resolution: 16 };

};

function room( x0: number, texture?: CubeTexture ): Probe {

	return new WebGPU.LocalCubemap( texture ? { ...roomOptions( x0 ), texture } : roomOptions( x0 ) );

}

/** A loaded cube without mipmaps: its own texture is the coverage the shadows sample. */
function unmipmapped(): Probe {

	const texture = new CubeTexture();
	texture.generateMipmaps = false;
	texture.minFilter = LinearFilter;
	return room( 8, texture );

}

interface Refusal {
	name: string;
	call: ( material: Material, b: { probe: Probe; group: Group } ) => unknown;
	error: RegExp;
	/** The bound material (default a MeshPhongNodeMaterial). */
	material?: () => Material;
}

const light = new PointLight();
const shadows = ( softness: number ) => ( { shadows: [ { light, softness } ] } );
const mainEntry = /applyLocalCubemap \(WebGPU\): probe is a LocalCubemap or LocalCubemapGroup of the main entry \(WebGLRenderer\); make it with the one of three-local-cubemap\/webgpu/;
const glRoom = () => new WebGL.LocalCubemap( roomOptions( 8 ) );

const REFUSALS: Refusal[] = [
	{
		name: 'a number for the probe', call: ( m ) => WebGPU.applyLocalCubemap( m, 42 as never ),
		error: /applyLocalCubemap \(WebGPU\): probe must be a LocalCubemap or a LocalCubemapGroup, got number 42/,
	},
	{ name: 'a probe of the main entry', call: ( m ) => WebGPU.applyLocalCubemap( m, glRoom() as never ), error: mainEntry },
	{
		name: 'a group of the main entry', call: ( m ) => WebGPU.applyLocalCubemap( m, new WebGL.LocalCubemapGroup( [ glRoom() ] ) as never ),
		error: mainEntry,
	},
	...badMaterialOptions( light ).map( ( options ): Refusal => ( {
		name: `options ${optionsLabel( options )}`, call: ( m, b ) => WebGPU.applyLocalCubemap( m, b.probe, options as never ),
		error: /^three-local-cubemap: applyLocalCubemap \(WebGPU\): ./,
	} ) ),
	{
		name: 'shadows on a MeshBasicNodeMaterial', material: () => new Nodes.MeshBasicNodeMaterial(),
		call: ( m, b ) => WebGPU.applyLocalCubemap( m, b.probe, shadows( 0 ) ), error: /MeshBasicMaterial has no direct lighting to shadow/,
	},
	{
		name: 'soft shadows from an unmipmapped probe', call: ( m ) => WebGPU.applyLocalCubemap( m, unmipmapped(), shadows( 1 ) ),
		error: /softness > 0 needs a mipmapped cubemap, but the probe's texture has no mipmaps/,
	},
	{
		name: 'shadows from a group', call: ( m, b ) => WebGPU.applyLocalCubemap( m, b.group, shadows( 0 ) ),
		error: /option shadows: soft shadows from a group are not in the WebGPU entry yet/,
	},
	{
		name: 'refraction from a group', call: ( m, b ) => WebGPU.applyLocalCubemap( m, b.group, { refraction: { ior: 1.5 } } ),
		error: /option refraction: refraction from a group is not in the WebGPU entry yet/,
	},
	{
		name: 'a group with no probes', call: ( m ) => WebGPU.applyLocalCubemap( m, new WebGPU.LocalCubemapGroup( [] ) ),
		error: /applyLocalCubemap \(WebGPU\): the LocalCubemapGroup has no probes/,
	},
	{
		name: 'a group with nothing to bind', call: ( m, b ) => WebGPU.applyLocalCubemap( m, b.group, { reflections: false } ),
		error: /reflections: false with no shadows and no refraction binds nothing of the LocalCubemapGroup/,
	},
];

describe.runIf( MODERN )( 'a refused applyLocalCubemap (WebGPU entry, three r187+) leaves the material exactly as it was', () => {

	for ( const refusal of REFUSALS ) for ( const boundTo of [ 'probe', 'group' ] as const ) {

		it( `${refusal.name}, bound to a ${boundTo}`, () => {

			const material = refusal.material?.() ?? new Nodes.MeshPhongNodeMaterial();
			const lit = material.type !== 'MeshBasicNodeMaterial';
			const a = boundTo === 'probe' ? room( 0 ) : new WebGPU.LocalCubemapGroup( [ room( 0 ), room( 4 ) ] );
			const b = { probe: room( 4 ), group: new WebGPU.LocalCubemapGroup( [ room( 4 ), room( 8 ) ] ) };
			// A probe binding with everything it can own: envNode, the refraction's backdrop, the shadow hook and its key.
			const options = { shadows: lit ? shadows( 1 ).shadows : [], refraction: { ior: 1.33 } };
			WebGPU.applyLocalCubemap( material, a, boundTo === 'probe' ? options : {} );
			const state = () => [
				...materialState( material ),
				...listenerState( 'A', a ), ...listenerState( 'B.probe', b.probe ), ...listenerState( 'B.group', b.group ),
			];
			const before = state();

			expect( errorOf( () => refusal.call( material, b ) ) ).toMatch( refusal.error );
			expect( WebGPU.getLocalCubemap( material ) ).toBe( a );
			expectSameState( state(), before, refusal.name );

		} );

	}

	it( 'a transmissive MeshPhysicalNodeMaterial refracting A keeps its transmission taken over', () => {

		const glass = new Nodes.MeshPhysicalNodeMaterial( { transmission: 0.6 } );
		const a = room( 0 ), group = new WebGPU.LocalCubemapGroup( [ room( 4 ) ] );
		WebGPU.applyLocalCubemap( glass, a, { refraction: { ior: 1.5 } } );
		const before = [ ...materialState( glass ), ...listenerState( 'A', a ), ...listenerState( 'B', group ) ];
		expect( errorOf( () => WebGPU.applyLocalCubemap( glass, group, { refraction: { ior: 1.5 } } ) ) ).toMatch( /refraction from a group is not in the WebGPU entry yet/ );
		expect( glass.transmission ).toBe( 0 );
		expect( WebGPU.getLocalCubemap( glass ) ).toBe( a );
		expectSameState( [ ...materialState( glass ), ...listenerState( 'A', a ), ...listenerState( 'B', group ) ], before, 'glass' );

	} );

	it( 'a material that cannot be extended, or none: nothing is touched', () => {

		const b = room( 4 );
		for ( const toon of [ new MeshToonMaterial(), new Nodes.MeshToonNodeMaterial() ] ) {

			const before = [ ...materialState( toon ), ...listenerState( 'B', b ) ];
			const refused = new RegExp( `applyLocalCubemap \\(WebGPU\\): ${toon.type} cannot be extended` );
			expect( errorOf( () => WebGPU.applyLocalCubemap( toon as never, b ) ) ).toMatch( refused );
			expect( WebGPU.getLocalCubemap( toon ) ).toBeNull();
			expectSameState( [ ...materialState( toon ), ...listenerState( 'B', b ) ], before, toon.type );

		}

		expect( errorOf( () => WebGPU.applyLocalCubemap( null as never, b ) ) ).toMatch( /applyLocalCubemap \(WebGPU\): material must be a THREE\.Material, got null/ );

	} );

	// The negative control: an accepted call with B does change what the refusals must keep.
	it( 'an accepted call with B rebinds: the state differs', () => {

		const material = new Nodes.MeshPhongNodeMaterial();
		const a = room( 0 ), b = room( 4 );
		WebGPU.applyLocalCubemap( material, a );
		const before = materialState( material );
		WebGPU.applyLocalCubemap( material, b );
		expect( WebGPU.getLocalCubemap( material ) ).toBe( b );
		expect( errorOf( () => expectSameState( materialState( material ), before, 'rebound' ) ) ).toMatch( /rebound: envNode\.value/ );

	} );

} );

describe.runIf( MODERN )( 'the main entry\'s applyLocalCubemap refuses this entry\'s probes and groups, and changes nothing', () => {

	const other = /^three-local-cubemap: applyLocalCubemap: probe is a LocalCubemap or LocalCubemapGroup of three-local-cubemap\/webgpu \(WebGPURenderer\); make it with the one of three-local-cubemap$/;
	for ( const boundTo of [ 'probe', 'group' ] as const ) for ( const source of [ 'probe', 'group' ] as const ) {

		it( `a ${source} of the WebGPU entry, bound to a ${boundTo} of the main entry`, () => {

			const material = new MeshPhongMaterial();
			const glProbe = new WebGL.LocalCubemap( roomOptions( 0 ) );
			const a = boundTo === 'probe' ? glProbe : new WebGL.LocalCubemapGroup( [ glProbe ] );
			const b = source === 'probe' ? room( 4 ) : new WebGPU.LocalCubemapGroup( [ room( 4 ) ] );
			WebGL.applyLocalCubemap( material, a, boundTo === 'probe' ? { ...shadows( 1 ), refraction: { ior: 1.33 } } : {} );
			const state = () => [
				...materialState( material ), ...webglProgramState( material ), ...listenerState( 'A', a ), ...listenerState( 'B', b ),
			];
			const before = state();
			expect( errorOf( () => WebGL.applyLocalCubemap( material, b as never ) ) ).toMatch( other );
			expect( WebGL.getLocalCubemap( material ) ).toBe( a );
			expectSameState( state(), before, source );

		} );

	}

} );
