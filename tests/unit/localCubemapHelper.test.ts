import { describe, expect, it, vi } from 'vitest';
import { Box3, Matrix4, Vector3 } from 'three';
import { LocalCubemap } from 'three-local-cubemap';
import { HELPER_SEGMENTS_PER_PROBE, LocalCubemapHelper, type LocalCubemapHelperProbe } from '../../src/core/helpers/LocalCubemapHelper.js';

function probeLike( overrides: Partial<LocalCubemapHelperProbe> = {} ): LocalCubemapHelperProbe {

	return {
		position: new Vector3( 0.5, 1, 0 ),
		box: new Box3( new Vector3( - 2, 0, - 1 ), new Vector3( 2, 3, 1 ) ),
		boxMatrix: new Matrix4(),
		...overrides,
	};

}

/** The vertices of probe p's part k (0 box, 1 influence, 2 blend zone, 3 the cross at C). */
function part( helper: LocalCubemapHelper, p: number, k: number ): Vector3[] {

	const array = helper.lines.geometry.getAttribute( 'position' ).array;
	const first = p * HELPER_SEGMENTS_PER_PROBE * 2 + k * 24;
	const count = k === 3 ? 6 : 24;
	return Array.from( { length: count }, ( _, i ) => new Vector3().fromArray( array, ( first + i ) * 3 ) );

}

function bounds( points: Vector3[] ): Box3 {

	return new Box3().setFromPoints( points );

}

function expectBox( actual: Box3, min: [ number, number, number ], max: [ number, number, number ] ): void {

	expect( actual.min.toArray().map( ( x ) => + x.toFixed( 5 ) ) ).toEqual( min );
	expect( actual.max.toArray().map( ( x ) => + x.toFixed( 5 ) ) ).toEqual( max );

}

describe( 'LocalCubemapHelper', () => {

	it( 'draws the projection box, the influence box, the blend zone and C of a probe', () => {

		const probe = probeLike( { influence: new Box3( new Vector3( - 3, - 0.5, - 2 ), new Vector3( 3, 3.5, 2 ) ), blendDistance: 0.5 } );
		const helper = new LocalCubemapHelper( probe );
		expect( helper.type ).toBe( 'LocalCubemapHelper' );
		expect( helper.lines.geometry.getAttribute( 'position' ).count ).toBe( HELPER_SEGMENTS_PER_PROBE * 2 );

		const box = part( helper, 0, 0 );
		expectBox( bounds( box ), [ - 2, 0, - 1 ], [ 2, 3, 1 ] );
		// 12 distinct edges, each along one axis, between corners of the box.
		const edges = new Set<string>();
		for ( let i = 0; i < 24; i += 2 ) {

			const d = box[ i + 1 ].clone().sub( box[ i ] );
			expect( [ d.x, d.y, d.z ].filter( ( c ) => c !== 0 ) ).toHaveLength( 1 );
			edges.add( [ box[ i ], box[ i + 1 ] ].map( ( v ) => v.toArray().join() ).sort().join( '|' ) );

		}

		expect( edges.size ).toBe( 12 );
		expectBox( bounds( part( helper, 0, 1 ) ), [ - 3, - 0.5, - 2 ], [ 3, 3.5, 2 ] );
		expectBox( bounds( part( helper, 0, 2 ) ), [ - 2.5, 0, - 1.5 ], [ 2.5, 3, 1.5 ] );
		expectBox( bounds( part( helper, 0, 3 ) ), [ 0.35, 0.85, - 0.15 ], [ 0.65, 1.15, 0.15 ] );
		helper.dispose();

	} );

	it( 'follows boxMatrix for the box and the influence, and collapses a blend zone thinner than twice the distance', () => {

		const matrix = new Matrix4().makeRotationY( Math.PI / 2 ).setPosition( 10, 0, 0 );
		const probe = probeLike( { boxMatrix: matrix, position: new Vector3( 10, 1, 0 ),
			influence: new Box3( new Vector3( - 2, 0, - 1 ), new Vector3( 2, 3, 1 ) ), blendDistance: 1.2 } );
		const helper = new LocalCubemapHelper( probe );
		// Box-space x (-2..2) runs along world -z; box z (-1..1) along world x around 10.
		expectBox( bounds( part( helper, 0, 0 ) ), [ 9, 0, - 2 ], [ 11, 3, 2 ] );
		expectBox( bounds( part( helper, 0, 1 ) ), [ 9, 0, - 2 ], [ 11, 3, 2 ] );
		// Inner box: x -0.8..0.8, y 1.2..1.8, z collapsed to 0 (width 2 < 2.4).
		expectBox( bounds( part( helper, 0, 2 ) ), [ 10, 1.2, - 0.8 ], [ 10, 1.8, 0.8 ] );
		helper.dispose();

	} );

	it( 'draws no separate influence or blend zone when the probe has none', () => {

		const helper = new LocalCubemapHelper( probeLike() );
		for ( const k of [ 1, 2 ] ) for ( const p of part( helper, 0, k ) ) expect( p.toArray() ).toEqual( [ 0.5, 1, 0 ] );
		helper.dispose();

	} );

	it( 'update() follows a moved probe and a group that grows and shrinks', () => {

		const probes = [ probeLike(), probeLike( { position: new Vector3( 5, 1, 0 ),
			box: new Box3( new Vector3( 3, 0, - 1 ), new Vector3( 7, 3, 1 ) ) } ) ];
		const group = { probes };
		const helper = new LocalCubemapHelper( group );
		expect( helper.lines.geometry.getAttribute( 'position' ).count ).toBe( 2 * HELPER_SEGMENTS_PER_PROBE * 2 );
		expectBox( bounds( part( helper, 1, 0 ) ), [ 3, 0, - 1 ], [ 7, 3, 1 ] );

		probes[ 1 ].box.translate( new Vector3( 0, 0, 4 ) );
		probes[ 1 ].position.z += 4;
		helper.update();
		expectBox( bounds( part( helper, 1, 0 ) ), [ 3, 0, 3 ], [ 7, 3, 5 ] );

		probes.push( probeLike( { position: new Vector3( 0, 5, 0 ), box: new Box3( new Vector3( - 1, 4, - 1 ), new Vector3( 1, 6, 1 ) ) } ) );
		helper.update();
		expect( helper.lines.geometry.getAttribute( 'position' ).count ).toBe( 3 * HELPER_SEGMENTS_PER_PROBE * 2 );
		expectBox( bounds( part( helper, 2, 0 ) ), [ - 1, 4, - 1 ], [ 1, 6, 1 ] );
		probes.splice( 0, 2 );
		helper.update();
		expect( helper.lines.geometry.getAttribute( 'position' ).count ).toBe( HELPER_SEGMENTS_PER_PROBE * 2 );
		helper.dispose();

	} );

	it( 'shows a mirror ball at each C with the probe\'s cubemap, on request', () => {

		const probe = new LocalCubemap( { position: new Vector3( 0.5, 1, 0 ),
			box: new Box3( new Vector3( - 2, 0, - 1 ), new Vector3( 2, 3, 1 ) ), resolution: 8 } );
		const group = { probes: [ probe, probeLike( { position: new Vector3( 1, 2, 0 ) } ) ] };
		const helper = new LocalCubemapHelper( group, { mirrorBall: 0.2 } );
		expect( helper.balls ).toHaveLength( 2 );
		expect( helper.balls[ 0 ].position.toArray() ).toEqual( [ 0.5, 1, 0 ] );
		expect( helper.balls[ 0 ].material.envMap ).toBe( probe.texture );
		expect( helper.balls[ 1 ].material.envMap ).toBeNull();
		expect( helper.balls[ 0 ].geometry.parameters.radius ).toBe( 0.2 );
		expect( new LocalCubemapHelper( probe ).balls ).toHaveLength( 0 );
		group.probes.pop();
		helper.update();
		expect( helper.balls ).toHaveLength( 1 );
		expect( helper.children.filter( ( c ) => c.name === 'LocalCubemapHelper.mirrorBall' ) ).toHaveLength( 1 );
		helper.dispose();
		probe.dispose();

	} );

	it( 'dispose() frees its geometry and materials', () => {

		const helper = new LocalCubemapHelper( { probes: [ probeLike(), probeLike() ] }, { mirrorBall: 0.1 } );
		const disposed = vi.fn();
		helper.lines.geometry.addEventListener( 'dispose', disposed );
		helper.lines.material.addEventListener( 'dispose', disposed );
		for ( const ball of helper.balls ) ball.material.addEventListener( 'dispose', disposed );
		helper.balls[ 0 ].geometry.addEventListener( 'dispose', disposed );
		helper.dispose();
		expect( disposed ).toHaveBeenCalledTimes( 5 );
		expect( helper.balls ).toHaveLength( 0 );

	} );

	it( 'rejects what is not a probe or a group, and unknown options, by name', () => {

		expect( () => new LocalCubemapHelper( {} as never ) )
			.toThrow( /LocalCubemapHelper: source must be a LocalCubemap or a LocalCubemapGroup, got Object/ );
		expect( () => new LocalCubemapHelper( probeLike(), { mirrorball: 1 } as never ) ).toThrow( /unknown key "mirrorball"/ );
		expect( () => new LocalCubemapHelper( probeLike(), { mirrorBall: - 1 } ) ).toThrow( /mirrorBall must be a radius >= 0/ );
		expect( () => new LocalCubemapHelper( { probes: [ {} as never ] } ) ).toThrow( /every probe needs position, box and boxMatrix/ );

	} );

} );
