// Two checker rooms side by side, joined by a doorway in the wall they share (the plane x = 0),
// a probe in each: described once so the scene builder (tests/browser/pages/twoRoomWalls.ts) and
// the CPU oracle agree on the geometry and on which cell has which colour, and nothing else. The
// trace is plain ray–box geometry (tests/oracle/raytrace.ts), independent of src/.
import { Matrix4, Vector3 } from 'three';
import { CELL_COUNT, cellAt, cellColour, cellIndex, type CellHit, type CheckerRoomDescription } from './checkerRoom.js';
import { exitBox, type Ray } from './raytrace.js';

export interface OracleRoom extends CheckerRoomDescription {
	name: string;
	/** Room colours are the checker palette shifted by this much, so the rooms never look alike. */
	paletteOffset: number;
	/** Where the room's probe is baked (off centre on purpose). */
	probe: Vector3;
	/** A mirror sphere deep inside the room, away from the doorway. */
	sphere: Vector3;
	/**
	 * The probe's influence box (world space): the room's box grown by blendDistance on every side,
	 * so the weight is 1 everywhere in the room and fades out over blendDistance into the other one.
	 */
	influenceMin: Vector3;
	influenceMax: Vector3;
	blendDistance: number;
}

export interface Doorway {
	/** The shared wall's plane. */
	x: number;
	y: [ number, number ];
	z: [ number, number ];
}

export interface TwoRooms {
	rooms: [ OracleRoom, OracleRoom ];
	door: Doorway;
	sphereRadius: number;
}

const identity = new Matrix4();

/** Room 0 (x < 0) and room 1 (x > 0): different sizes and heights, one doorway between them. */
export const TWO_ROOMS: TwoRooms = {
	rooms: [
		{
			name: 'west', paletteOffset: 0, matrix: identity,
			min: new Vector3( - 4.2, 0, - 2 ), max: new Vector3( 0, 2.8, 2 ),
			probe: new Vector3( - 1.6, 1.1, 0.5 ), sphere: new Vector3( - 2.9, 1.2, - 0.6 ),
			influenceMin: new Vector3( - 5.2, - 1, - 3 ), influenceMax: new Vector3( 1, 3.8, 3 ), blendDistance: 1,
		},
		{
			name: 'east', paletteOffset: 31, matrix: identity,
			min: new Vector3( 0, 0, - 1.6 ), max: new Vector3( 3.6, 3.2, 2.4 ),
			probe: new Vector3( 1.5, 1.4, 0.9 ), sphere: new Vector3( 2.5, 1.3, 1.1 ),
			influenceMin: new Vector3( - 1, - 1, - 2.6 ), influenceMax: new Vector3( 4.6, 4.2, 3.4 ), blendDistance: 1,
		},
	],
	door: { x: 0, y: [ 0, 2.1 ], z: [ - 0.7, 0.7 ] },
	sphereRadius: 0.6,
};

/** The palette index of a cell of a room. */
export function roomColourIndex( room: OracleRoom, cell: Pick<CellHit, 'wall' | 'i' | 'j'> ): number {

	return ( cellIndex( cell ) + room.paletteOffset ) % CELL_COUNT;

}

export function roomCellColour( room: OracleRoom, cell: Pick<CellHit, 'wall' | 'i' | 'j'> ): [ number, number, number ] {

	return cellColour( roomColourIndex( room, cell ) );

}

/** Distance from a point on the shared wall to the doorway's outline: > 0 inside the opening, < 0 outside. */
export function doorDistance( door: Doorway, point: Vector3 ): number {

	return Math.min( point.y - door.y[ 0 ], door.y[ 1 ] - point.y, point.z - door.z[ 0 ], door.z[ 1 ] - point.z );

}

export interface TwoRoomHit {
	/** The room whose wall the ray hits. */
	room: number;
	cell: CellHit;
	/** Palette index of the colour seen. */
	colour: number;
	point: Vector3;
	/** Whether the ray crossed the doorway on its way. */
	throughDoor: boolean;
	/**
	 * Where the ray meets the starting room's box: the distance of that point to the doorway's
	 * outline when it lies on the shared wall (signed as doorDistance), else Infinity.
	 */
	doorMargin: number;
}

function onSharedWall( scene: TwoRooms, point: Vector3 ): boolean {

	return Math.abs( point.x - scene.door.x ) < 1e-9;

}

/**
 * What a ray from a point inside room `start` sees: the wall where it leaves the room, or, when it
 * leaves through the doorway, the wall of the other room where it leaves that one.
 */
export function traceTwoRooms( scene: TwoRooms, start: number, origin: Vector3, direction: Vector3 ): TwoRoomHit {

	const first = scene.rooms[ start ];
	const ray: Ray = { origin, direction };
	const exit = origin.clone().addScaledVector( direction, exitBox( ray, first.min, first.max ) );
	const margin = onSharedWall( scene, exit ) ? doorDistance( scene.door, exit ) : Infinity;
	if ( margin > 0 && margin !== Infinity ) {

		const other = 1 - start;
		const room = scene.rooms[ other ];
		const far = exit.clone().addScaledVector( direction, exitBox( { origin: exit, direction }, room.min, room.max ) );
		const cell = cellAt( room, far );
		return { room: other, cell, colour: roomColourIndex( room, cell ), point: far, throughDoor: true, doorMargin: margin };

	}

	const cell = cellAt( first, exit );
	return { room: start, cell, colour: roomColourIndex( first, cell ), point: exit, throughDoor: false, doorMargin: margin };

}
