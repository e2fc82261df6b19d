// A box room whose six walls carry a coarse checker of distinct colours, described once so
// the scene builder and the CPU oracle agree on which cell has which colour — and nothing else.
import { Matrix4, Vector3 } from 'three';

export const CELLS = 3;
const LEVELS = [ 0.1, 0.5, 0.9 ];
const WALL_LEVELS = [ 0.0, 0.2, 0.4, 0.6, 0.8, 1.0 ];

/** Wall index: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z. */
export interface CellHit {
	wall: number;
	i: number;
	j: number;
	/** Distance to the nearest cell edge, in cell sizes (0 on an edge, 0.5 at the centre). */
	edge: number;
}

export interface CheckerRoomDescription {
	/** Box-space corners. */
	min: Vector3;
	max: Vector3;
	/** Box space → world. */
	matrix: Matrix4;
}

/** The two in-wall axes of wall w, in a fixed order. */
export function wallAxes( wall: number ): [ number, number, number ] {

	const axis = Math.floor( wall / 2 );
	return [ axis, ( axis + 1 ) % 3, ( axis + 2 ) % 3 ];

}

export function cellIndex( hit: Pick<CellHit, 'wall' | 'i' | 'j'> ): number {

	return ( hit.wall * CELLS + hit.i ) * CELLS + hit.j;

}

export const CELL_COUNT = 6 * CELLS * CELLS;

/** Linear RGB of a cell: R and G from the cell, B from the wall; all 54 at least 0.2 apart. */
export function cellColour( index: number ): [ number, number, number ] {

	const wall = Math.floor( index / ( CELLS * CELLS ) );
	const i = Math.floor( index / CELLS ) % CELLS;
	const j = index % CELLS;
	return [ LEVELS[ i ], LEVELS[ j ], WALL_LEVELS[ wall ] ];

}

/** Nearest palette entry to a linear RGB colour (0..1). */
export function classifyColour( r: number, g: number, b: number ): number {

	let best = - 1;
	let bestDistance = Infinity;
	for ( let index = 0; index < CELL_COUNT; index ++ ) {

		const [ cr, cg, cb ] = cellColour( index );
		const d = ( r - cr ) ** 2 + ( g - cg ) ** 2 + ( b - cb ) ** 2;
		if ( d < bestDistance ) {

			bestDistance = d;
			best = index;

		}

	}

	return best;

}

/** Which cell a box-space point on the wall belongs to. */
export function cellAt( room: CheckerRoomDescription, local: Vector3 ): CellHit {

	const p = [ local.x, local.y, local.z ];
	const lo = [ room.min.x, room.min.y, room.min.z ];
	const hi = [ room.max.x, room.max.y, room.max.z ];

	// The wall is the face the point is nearest to.
	let wall = 0;
	let nearest = Infinity;
	for ( let axis = 0; axis < 3; axis ++ ) {

		const toMax = Math.abs( hi[ axis ] - p[ axis ] );
		const toMin = Math.abs( p[ axis ] - lo[ axis ] );
		if ( toMax < nearest ) {

			nearest = toMax;
			wall = axis * 2;

		}

		if ( toMin < nearest ) {

			nearest = toMin;
			wall = axis * 2 + 1;

		}

	}

	const [ , a, b ] = wallAxes( wall );
	const u = ( p[ a ] - lo[ a ] ) / ( hi[ a ] - lo[ a ] ) * CELLS;
	const v = ( p[ b ] - lo[ b ] ) / ( hi[ b ] - lo[ b ] ) * CELLS;
	const i = Math.min( CELLS - 1, Math.max( 0, Math.floor( u ) ) );
	const j = Math.min( CELLS - 1, Math.max( 0, Math.floor( v ) ) );
	const edge = Math.min( u - Math.floor( u ), Math.ceil( u ) - u, v - Math.floor( v ), Math.ceil( v ) - v );
	return { wall, i, j, edge };

}
