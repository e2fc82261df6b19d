// The two-room CPU oracle itself: it must see through the doorway and nowhere else.
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { TWO_ROOMS, doorDistance, roomColourIndex, traceTwoRooms } from '../oracle/twoRooms.js';

describe( 'two-room oracle', () => {

	const [ west, east ] = TWO_ROOMS.rooms;

	it( 'puts every probe and sphere inside its own room, the doorway inside both shared walls', () => {

		for ( const room of TWO_ROOMS.rooms ) {

			for ( const p of [ room.probe, room.sphere ] ) {

				expect( p.x - TWO_ROOMS.sphereRadius ).toBeGreaterThan( room.min.x );
				expect( p.x + TWO_ROOMS.sphereRadius ).toBeLessThan( room.max.x );
				expect( p.y ).toBeGreaterThan( room.min.y );
				expect( p.y ).toBeLessThan( room.max.y );

			}

			expect( TWO_ROOMS.door.y[ 1 ] ).toBeLessThan( room.max.y );
			expect( TWO_ROOMS.door.z[ 0 ] ).toBeGreaterThan( room.min.z );
			expect( TWO_ROOMS.door.z[ 1 ] ).toBeLessThan( room.max.z );

		}

	} );

	it( 'a ray through the doorway sees the far wall of the other room', () => {

		const hit = traceTwoRooms( TWO_ROOMS, 0, new Vector3( - 2, 1, 0 ), new Vector3( 1, 0, 0 ) );
		expect( hit.throughDoor ).toBe( true );
		expect( hit.room ).toBe( 1 );
		expect( hit.point.x ).toBeCloseTo( east.max.x, 9 );
		expect( hit.cell.wall ).toBe( 0 );
		expect( hit.colour ).toBe( roomColourIndex( east, hit.cell ) );

		const back = traceTwoRooms( TWO_ROOMS, 1, new Vector3( 2, 1, 0 ), new Vector3( - 1, 0, 0.1 ) );
		expect( back.room ).toBe( 0 );
		expect( back.point.x ).toBeCloseTo( west.min.x, 9 );

	} );

	it( 'a ray beside the doorway stays in its room, on the shared wall', () => {

		const hit = traceTwoRooms( TWO_ROOMS, 0, new Vector3( - 2, 2.5, 0 ), new Vector3( 1, 0, 0 ) );
		expect( hit.throughDoor ).toBe( false );
		expect( hit.room ).toBe( 0 );
		expect( hit.cell.wall ).toBe( 0 );
		expect( hit.doorMargin ).toBeCloseTo( 2.1 - 2.5, 9 );
		expect( traceTwoRooms( TWO_ROOMS, 0, new Vector3( - 2, 1, 0 ), new Vector3( 0, 1, 0 ) ).doorMargin ).toBe( Infinity );
		expect( doorDistance( TWO_ROOMS.door, new Vector3( 0, 1, 0 ) ) ).toBeCloseTo( 0.7, 9 );

	} );

	it( 'gives the two rooms different colours for the same cell', () => {

		for ( let wall = 0; wall < 6; wall ++ ) for ( let i = 0; i < 3; i ++ ) for ( let j = 0; j < 3; j ++ ) {

			expect( roomColourIndex( west, { wall, i, j } ) ).not.toBe( roomColourIndex( east, { wall, i, j } ) );

		}

	} );

} );

describe( 'two-room influences', () => {

	it( 'are each room grown by its blend distance on every side', () => {

		for ( const room of TWO_ROOMS.rooms ) {

			expect( room.influenceMin.toArray() ).toEqual( room.min.clone().subScalar( room.blendDistance ).toArray() );
			expect( room.influenceMax.toArray() ).toEqual( room.max.clone().addScalar( room.blendDistance ).toArray() );

		}

	} );

} );
