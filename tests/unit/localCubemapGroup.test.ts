import { describe, expect, it, vi } from 'vitest';
import { Box3, EquirectangularReflectionMapping, MeshBasicMaterial, MeshLambertMaterial, PointLight, Texture, Vector3 } from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap, getLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';

function room( x0: number, x1: number, options: { priority?: number; blendDistance?: number; grow?: number } = {} ): LocalCubemap {

	const box = new Box3( new Vector3( x0, 0, - 2 ), new Vector3( x1, 3, 2 ) );
	return new LocalCubemap( {
		position: box.getCenter( new Vector3() ), box, resolution: 8,
		influence: box.clone().expandByScalar( options.grow ?? 0.5 ), blendDistance: options.blendDistance ?? 0.5,
		priority: options.priority ?? 0,
	} );

}

describe( 'LocalCubemapGroup', () => {

	it( 'orders by priority, then smaller influence, then group order, and follows probe updates', () => {

		const a = room( 0, 4 ), b = room( 4, 6 ), c = room( 6, 10, { priority: 1 } ), d = room( 10, 12 );
		const group = new LocalCubemapGroup( [ a, b, c, d ] );
		expect( group.order ).toEqual( [ c, b, d, a ] );
		const onUpdate = vi.fn();
		group.addEventListener( 'update', onUpdate );
		a.priority = 2;
		a.update();
		expect( group.order ).toEqual( [ a, c, b, d ] );
		expect( onUpdate ).toHaveBeenCalledTimes( 1 );
		group.dispose();

	} );

	it( 'gives shares that are the documented rule, and that sum to 1 with the fallback', () => {

		const west = room( - 4, 0 ), east = room( 0, 4, { grow: 1, blendDistance: 1 } );
		const group = new LocalCubemapGroup( [ west, east ] );
		// Equal priority, west's influence is smaller: west first.
		expect( group.order[ 0 ] ).toBe( west );
		const at = group.sharesAt( new Vector3( 0.2, 1.5, 0 ) ); // west: 0.3 inside its face at 0.5, blend 0.5
		expect( at.shares[ 0 ] ).toBeCloseTo( 0.6, 9 );
		expect( at.shares[ 1 ] ).toBeCloseTo( 0.4, 9 );
		expect( at.fallback ).toBeCloseTo( 0, 9 );
		expect( group.sharesAt( new Vector3( 20, 1, 0 ) ) ).toEqual( { shares: [ 0, 0 ], fallback: 1 } );
		group.dispose();

	} );

	it( 'selects per material the first probes in blend order whose influence reaches the objects, up to the maximum', () => {

		const probes = [ 0, 1, 2, 3, 4, 5 ].map( ( i ) => room( i * 4, i * 4 + 4 ) );
		const group = new LocalCubemapGroup( probes, { maxProbesPerMaterial: 2 } );
		const bounds = new Box3( new Vector3( 7, 0, 0 ), new Vector3( 9, 1, 1 ) ); // rooms 1 and 2 (and their grown influences)
		expect( group.select( bounds ) ).toEqual( [ probes[ 1 ], probes[ 2 ] ] );
		expect( group.select( new Box3( new Vector3( 100, 0, 0 ), new Vector3( 101, 1, 1 ) ) ) ).toEqual( [] );
		expect( group.select( null ) ).toHaveLength( 2 );
		group.dispose();

	} );

	it( 'changes binding, restores the material exactly, and unbinds it when the group is disposed', () => {

		const group = new LocalCubemapGroup( [ room( 0, 4 ), room( 4, 8 ) ] );
		const material = new MeshBasicMaterial();
		const ownKeys = Object.keys( material ).sort();
		applyLocalCubemap( material, group );
		expect( getLocalCubemap( material ) ).toBe( group );
		expect( material.defines ).toMatchObject( { LOCAL_CUBEMAP_GROUP: '4', LOCAL_CUBEMAP_REFLECTION: '' } );
		removeLocalCubemap( material );
		expect( Object.keys( material ).sort() ).toEqual( ownKeys );
		applyLocalCubemap( material, group );
		group.dispose();
		expect( getLocalCubemap( material ) ).toBeNull();
		expect( material.defines ).toBeUndefined();

	} );

	it( 'rejects bad input by name, and what is not supported yet', () => {

		const a = room( 0, 4 );
		expect( () => new LocalCubemapGroup( a as never ) ).toThrow( /LocalCubemapGroup: probes must be an array of LocalCubemap/ );
		expect( () => new LocalCubemapGroup( [ a, a ] ) ).toThrow( /already in the group/ );
		expect( () => new LocalCubemapGroup( [ a ], { maxProbesPerMaterial: 9 } ) )
			.toThrow( /maxProbesPerMaterial must be an integer from 1 to 8/ );
		expect( () => new LocalCubemapGroup( [ a ], { fallback: {} as never } ) )
			.toThrow( /option fallback must be an environment texture .* got Object/ );
		expect( () => new LocalCubemapGroup( [ a ], { fallback: new Texture() } ) ).toThrow( /option fallback must be an environment texture/ );
		const equirect = new Texture();
		equirect.mapping = EquirectangularReflectionMapping;
		expect( new LocalCubemapGroup( [ a ], { fallback: equirect } ).fallback ).toBe( equirect );
		expect( () => new LocalCubemapGroup( [ a ], { fallbak: null } as never ) ).toThrow( /unknown key "fallbak"/ );
		expect( () => new LocalCubemapGroup( [ a, new LocalCubemap( { position: new Vector3( 1, 1, 0 ), box: a.box, resolution: 16 } ) ] ) )
			.toThrow( /same cubemap size/ );
		const group = new LocalCubemapGroup( [ a ] );
		expect( () => applyLocalCubemap( new MeshBasicMaterial(), group, { reflections: false } ) )
			.toThrow( /reflections: false with no shadows and no refraction binds nothing/ );
		const light = new PointLight();
		const eight = new LocalCubemapGroup( [ room( 0, 4 ) ], { maxProbesPerMaterial: 8 } );
		expect( () => applyLocalCubemap( new MeshLambertMaterial(), eight, { shadows: [ { light, softness: 0 } ] } ) )
			.toThrow( /needs 16 texture samplers with these options.*maxProbesPerMaterial <= 6/ );
		eight.dispose();
		expect( () => new LocalCubemap( { position: new Vector3( 1, 1, 0 ), box: a.box, blendDistance: - 1 } ) )
			.toThrow( /blendDistance must be a finite number >= 0/ );
		expect( () => new LocalCubemap( { position: new Vector3( 1, 1, 0 ), box: a.box, influence: new Box3() } ) )
			.toThrow( /LocalCubemap: influence is empty/ );
		group.dispose();
		expect( () => group.capture( {} as never, {} as never ) ).toThrow( /the group was disposed/ );

	} );

	it( 'captureAsync bakes each probe in blend order, bounces times round, with the progress over the whole group', async () => {

		const west = room( - 4, 0 ), east = room( 0, 4, { priority: 1 } );
		const group = new LocalCubemapGroup( [ west, east ] );
		const baked: string[] = [];
		for ( const [ name, probe ] of [[ 'west', west ], [ 'east', east ]] as const ) {

			// Each probe's own schedule is tested on its own (captureAsync.test.ts); here only the group's order.
			vi.spyOn( probe, 'captureAsync' ).mockImplementation( async ( _renderer, _scene, options ) => {

				baked.push( name );
				options?.onProgress?.( 1, 'prefilter' );
				return probe;

			} );

		}

		const progress: number[] = [];
		vi.spyOn( group, 'updateFallback' ).mockImplementation( () => group );
		await group.captureAsync( {} as never, {} as never, { bounces: 2, onProgress: ( fraction ) => progress.push( fraction ) } );
		expect( baked ).toEqual( [ 'east', 'west', 'east', 'west' ] );
		expect( progress ).toEqual( [ 0.25, 0.5, 0.75, 1 ] );
		await expect( group.captureAsync( {} as never, {} as never, { onProgress: 'x' as never } ) ).rejects.toThrow( 'onProgress must be a function' );
		group.dispose();

	} );

} );
