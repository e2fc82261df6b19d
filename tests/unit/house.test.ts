// The house scene builder (examples/house/house.ts): walls face into their rooms, openings cut
// through every wall they lie in, rooms differ.
import { describe, expect, it } from 'vitest';
import { Box3, Vector3, type BufferGeometry, type Mesh } from 'three';
import { BLEND_DISTANCE, OPENINGS, ROOMS, buildHouse } from '../../examples/house/house.js';

function triangles( geometry: BufferGeometry ): Array<[ Vector3, Vector3, Vector3, Vector3 ]> {

	const p = geometry.getAttribute( 'position' );
	const n = geometry.getAttribute( 'normal' );
	const out: Array<[ Vector3, Vector3, Vector3, Vector3 ]> = [];
	for ( let i = 0; i < p.count; i += 3 ) {

		out.push( [ new Vector3().fromBufferAttribute( p, i ), new Vector3().fromBufferAttribute( p, i + 1 ),
			new Vector3().fromBufferAttribute( p, i + 2 ), new Vector3().fromBufferAttribute( n, i ) ] );

	}

	return out;

}

describe( 'the house', () => {

	const house = buildHouse();

	it( 'has three or more rooms and a corridor, of different colours, sizes and heights', () => {

		expect( house.rooms.length ).toBeGreaterThanOrEqual( 4 );
		expect( new Set( ROOMS.map( ( r ) => r.colour ) ).size ).toBe( ROOMS.length );
		expect( new Set( ROOMS.map( ( r ) => r.max[ 1 ] ) ).size ).toBe( ROOMS.length );
		const volumes = house.rooms.map( ( r ) => r.box.getSize( new Vector3() ) ).map( ( s ) => s.x * s.y * s.z );
		expect( new Set( volumes ).size ).toBe( ROOMS.length );
		for ( const room of house.rooms ) {

			expect( room.box.containsPoint( room.probe ) ).toBe( true );
			expect( room.influence.equals( room.box.clone().expandByScalar( BLEND_DISTANCE ) ) ).toBe( true );

		}

	} );

	it( 'winds every wall, ceiling and floor triangle to face into its room, its normal along the face', () => {

		for ( const room of house.rooms ) {

			const centre = room.box.getCenter( new Vector3() );
			for ( const mesh of [ house.group.getObjectByName( `${room.spec.name} walls` ) as Mesh, room.floor ] ) {

				const list = triangles( mesh.geometry );
				expect( list.length ).toBeGreaterThan( 0 );
				for ( const [ a, b, c, n ] of list ) {

					const face = b.clone().sub( a ).cross( c.clone().sub( a ) ).normalize();
					expect( face.dot( n ) ).toBeCloseTo( 1, 6 );
					expect( face.dot( centre.clone().sub( a ) ) ).toBeGreaterThan( 0 );
					expect( room.box.clone().expandByScalar( 1e-5 ).containsPoint( a ) ).toBe( true ); // float32 positions

				}

			}

		}

	} );

	it( 'leaves every opening open in each wall it lies in, and each door joins two rooms', () => {

		for ( const opening of OPENINGS ) {

			const middle = ( opening.along[ 0 ] + opening.along[ 1 ] ) / 2;
			const centre = opening.axis === 'x'
				? new Vector3( opening.at, ( opening.y[ 0 ] + opening.y[ 1 ] ) / 2, middle )
				: new Vector3( middle, ( opening.y[ 0 ] + opening.y[ 1 ] ) / 2, opening.at );
			const rooms = house.rooms.filter( ( r ) => r.box.clone().expandByScalar( 1e-9 ).containsPoint( centre ) );
			expect( rooms.length ).toBe( opening.kind === 'door' ? 2 : 1 );
			for ( const room of rooms ) {

				const walls = house.group.getObjectByName( `${room.spec.name} walls` ) as Mesh;
				const covered = triangles( walls.geometry )
					.some( ( [ a, b, c ] ) => new Box3().setFromPoints( [ a, b, c ] ).expandByScalar( 1e-5 ).containsPoint( centre )
						&& Math.abs( b.clone().sub( a ).cross( c.clone().sub( a ) ).normalize().dot( centre.clone().sub( a ) ) ) < 1e-5
							&& insideTriangle( centre, a, b, c ) );
				expect( covered, `${opening.kind} at ${centre.toArray()} in the ${room.spec.name}` ).toBe( false );

			}

		}

	} );

	it( 'has a glass table and disposes of everything it made', () => {

		expect( house.table.top.material.transmission ).toBeGreaterThan( 0 );
		expect( house.table.legs ).toHaveLength( 4 );
		let disposed = 0;
		for ( const m of house.materials ) m.addEventListener( 'dispose', () => disposed ++ );
		house.dispose();
		expect( disposed ).toBe( house.materials.length );

	} );

} );

function insideTriangle( p: Vector3, a: Vector3, b: Vector3, c: Vector3 ): boolean {

	const n = b.clone().sub( a ).cross( c.clone().sub( a ) );
	const side = ( u: Vector3, v: Vector3 ) => v.clone().sub( u ).cross( p.clone().sub( u ) ).dot( n );
	return side( a, b ) >= 0 && side( b, c ) >= 0 && side( c, a ) >= 0;

}
