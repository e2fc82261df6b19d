// Every refusal of the main entry's applyLocalCubemap, made on a material bound to probe (or group)
// A with probe (or group) B: the material is exactly what it was (own properties by identity, so the
// same hooks, envMap and defines; the same program key; the same program and uniforms when three
// compiles it), still bound to A, and neither A nor B gained or lost a listener. The probes and
// groups of the WebGPU entry are refused in webgpuRefusedBinding.test.ts (that entry loads on r187+).
import { describe, expect, it } from 'vitest';
import {
	Box3, LinearFilter, MeshBasicMaterial, MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, MeshToonMaterial, PointLight,
	REVISION, Vector3, WebGLCubeRenderTarget,
} from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap, getLocalCubemap, type LocalCubemapMaterial } from 'three-local-cubemap';
import {
	badMaterialOptions, errorOf, expectSameState, listenerState, materialState, optionsLabel, webglProgramState as programState,
} from './bindingState.js';

// 0.170 has no PMREM cube lookup for a group's PBR blend.
const LEGACY = Number( REVISION ) < 171;

function room( x0: number, options: { texture?: WebGLCubeRenderTarget } = {} ): LocalCubemap {

	const box = new Box3( new Vector3( x0, 0, - 2 ), new Vector3( x0 + 4, 3, 2 ) );
	return new LocalCubemap( { position: box.getCenter( new Vector3() ), box, resolution: 16, ...options } );

}

const unmipmapped = () => room( 8, { texture: new WebGLCubeRenderTarget( 16, { generateMipmaps: false, minFilter: LinearFilter } ) } );

interface Refusal {
	name: string;
	/** The call, with the other probe or group; the material bound to A, or one that cannot be bound. */
	call: ( material: LocalCubemapMaterial, b: { probe: LocalCubemap; group: LocalCubemapGroup } ) => unknown;
	error: RegExp;
	/** The bound material (default a MeshPhongMaterial). */
	material?: () => LocalCubemapMaterial;
	/** Bound to a probe only (a group cannot take this material here). */
	probeOnly?: boolean;
}

const light = new PointLight();
const shadows = ( softness: number ) => ( { shadows: [ { light, softness } ] } );

const REFUSALS: Refusal[] = [
	{
		name: 'a number for the probe', call: ( m ) => applyLocalCubemap( m, 42 as never ),
		error: /applyLocalCubemap: probe must be a LocalCubemap or a LocalCubemapGroup, got number 42/,
	},
	...badMaterialOptions( light ).map( ( options ): Refusal => ( {
		name: `options ${optionsLabel( options )}`, call: ( m, b ) => applyLocalCubemap( m, b.probe, options as never ),
		error: /^three-local-cubemap: applyLocalCubemap: ./,
	} ) ),
	{
		name: 'shadows on a MeshBasicMaterial', material: () => new MeshBasicMaterial(),
		call: ( m, b ) => applyLocalCubemap( m, b.probe, shadows( 0 ) ), error: /MeshBasicMaterial has no direct lighting to shadow/,
	},
	{
		name: 'soft shadows from an unmipmapped probe', call: ( m ) => applyLocalCubemap( m, unmipmapped(), shadows( 1 ) ),
		error: /softness > 0 needs a mipmapped cubemap, but the probe's texture has no mipmaps/,
	},
	{
		name: 'soft shadows from a group with an unmipmapped probe',
		call: ( m ) => applyLocalCubemap( m, new LocalCubemapGroup( [ unmipmapped() ] ), shadows( 1 ) ), error: /but the texture of a probe of the group has no mipmaps/,
	},
	{
		name: 'a group with nothing to bind', call: ( m, b ) => applyLocalCubemap( m, b.group, { reflections: false } ),
		error: /reflections: false with no shadows and no refraction binds nothing of the LocalCubemapGroup/,
	},
	{
		name: 'a group with no probes', call: ( m ) => applyLocalCubemap( m, new LocalCubemapGroup( [] ) ),
		error: /applyLocalCubemap: the LocalCubemapGroup has no probes/,
	},
	{
		name: 'a group whose shadows need more samplers than there are',
		call: ( m ) => applyLocalCubemap( m, new LocalCubemapGroup( [ room( 8 ) ], { maxProbesPerMaterial: 8 } ), shadows( 0 ) ),
		error: /needs 16 texture samplers with these options/,
	},
];

if ( LEGACY ) {

	// The group's PBR blend samples each PMREM as a cube: 0.170's cube-UV chunk has no line for it.
	const pbrGroup = /THREE\.ShaderChunk\.envmap_physical_pars_fragment lacks the line the group blend replaces onto .*this three\.js version is not supported/;
	REFUSALS.push(
		{
			name: 'a PBR group on three 0.170', material: () => new MeshStandardMaterial(), probeOnly: true,
			call: ( m, b ) => applyLocalCubemap( m, b.group ), error: pbrGroup,
		},
		{
			name: 'a PBR group\'s refraction on three 0.170 (transmission taken over)', probeOnly: true,
			material: () => new MeshPhysicalMaterial( { transmission: 0.5 } ),
			call: ( m, b ) => applyLocalCubemap( m, b.group, { reflections: false, refraction: { ior: 1.5 } } ), error: pbrGroup,
		},
	);

}

describe( 'a refused applyLocalCubemap (main entry) leaves the material exactly as it was', () => {

	for ( const refusal of REFUSALS ) for ( const boundTo of refusal.probeOnly ? [ 'probe' ] as const : [ 'probe', 'group' ] as const ) {

		it( `${refusal.name}, bound to a ${boundTo}`, () => {

			const material = refusal.material?.() ?? new MeshPhongMaterial();
			const lit = material.type !== 'MeshBasicMaterial';
			const a = boundTo === 'probe' ? room( 0 ) : new LocalCubemapGroup( [ room( 0 ), room( 4 ) ] );
			const b = { probe: room( 4 ), group: new LocalCubemapGroup( [ room( 4 ), room( 8 ) ] ) };
			// A probe binding with everything it can own: shadow and refraction uniforms, a taken-over transmission.
			applyLocalCubemap( material, a, boundTo === 'probe' ? { shadows: lit ? shadows( 1 ).shadows : [], refraction: { ior: 1.33 } } : {} );
			const state = () => [
				...materialState( material ), ...programState( material ),
				...listenerState( 'A', a ), ...listenerState( 'B.probe', b.probe ), ...listenerState( 'B.group', b.group ),
			];
			const before = state();

			expect( errorOf( () => refusal.call( material, b ) ) ).toMatch( refusal.error );
			expect( getLocalCubemap( material ) ).toBe( a );
			expectSameState( state(), before, refusal.name );

		} );

	}

	it( 'a material that cannot be extended, or none: nothing is touched', () => {

		const toon = new MeshToonMaterial();
		const b = room( 4 );
		const before = [ ...materialState( toon ), ...listenerState( 'B', b ) ];
		expect( errorOf( () => applyLocalCubemap( toon as never, b ) ) ).toMatch( /applyLocalCubemap: MeshToonMaterial cannot be extended; use MeshBasicMaterial/ );
		expect( errorOf( () => applyLocalCubemap( null as never, b ) ) ).toMatch( /applyLocalCubemap: material must be a THREE\.Material, got null/ );
		expect( getLocalCubemap( toon ) ).toBeNull();
		expectSameState( [ ...materialState( toon ), ...listenerState( 'B', b ) ], before, 'MeshToonMaterial' );

	} );

	// The negative control: an accepted call with B does change what the refusals must keep.
	it( 'an accepted call with B rebinds: the state differs', () => {

		const material = new MeshPhongMaterial();
		const a = room( 0 ), b = room( 4 );
		applyLocalCubemap( material, a, shadows( 1 ) );
		const before = [ ...materialState( material ), ...programState( material ) ];
		applyLocalCubemap( material, b, shadows( 1 ) );
		expect( getLocalCubemap( material ) ).toBe( b );
		const after = [ ...materialState( material ), ...programState( material ) ];
		expect( errorOf( () => expectSameState( after, before, 'rebound' ) ) ).toMatch( /rebound: / );

	} );

} );
