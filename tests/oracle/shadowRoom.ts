// A box room with one rectangular window in its +x wall, lit from outside: described once so the
// scene builder (tests/browser/pages/shadows.ts) and the CPU oracle agree on the geometry, and
// nothing else. The oracle is plain segment–rectangle geometry, independent of the cubemap.

export type Vec3 = [ number, number, number ];

export interface Window {
	/** The wall plane x = wallX. */
	wallX: number;
	y: [ number, number ];
	z: [ number, number ];
}

export interface ShadowRoom {
	min: Vec3;
	max: Vec3;
	window: Window;
	/** Where the cubemap is baked (off centre on purpose). */
	probe: Vec3;
	/** Cube face size. */
	resolution: number;
	/** Square top-down render of the whole floor, this many pixels a side. */
	size: number;
}

export const ORACLE_ROOM: ShadowRoom = {
	min: [ - 2, 0, - 2 ], max: [ 2, 3, 2 ],
	window: { wallX: 2, y: [ 1.2, 2.4 ], z: [ - 0.7, 0.5 ] },
	probe: [ 0.3, 1.1, - 0.6 ],
	resolution: 256,
	size: 256,
};

/** A tall window for the softness test: its vertical edges throw long side edges across the floor. */
export const SOFTNESS_ROOM: ShadowRoom = {
	...ORACLE_ROOM,
	window: { wallX: 2, y: [ 0.3, 2.9 ], z: [ - 0.7, 0.5 ] },
};

/**
 * Two rooms side by side along z, each with its window in the +x wall, one point light outside
 * both (the group shadow test): the west room is ORACLE_ROOM's box with its window near the shared
 * wall z = 2, the east room the next 4 m. Each room's truth is windowCrossing() on its own room.
 */
export const GROUP_SHADOW_ROOMS: { rooms: [ ShadowRoom, ShadowRoom ]; light: Vec3 } = {
	rooms: [
		{ ...ORACLE_ROOM, window: { wallX: 2, y: [ 1.2, 2.4 ], z: [ 1.0, 1.9 ] }, probe: [ 0.3, 1.1, - 0.6 ] },
		{ ...ORACLE_ROOM, min: [ - 2, 0, 2 ], max: [ 2, 3, 6 ], window: { wallX: 2, y: [ 1.2, 2.4 ], z: [ 3.0, 4.2 ] },
			probe: [ 0.2, 1.2, 4.4 ] },
	],
	light: [ 4.5, 4.2, 3.0 ],
};

/** The floor point (y = min.y) at the centre of pixel (column i, row j from the top; top = -z). */
export function floorPoint( room: ShadowRoom, i: number, j: number ): Vec3 {

	const [ x0, , z0 ] = room.min;
	const [ x1, , z1 ] = room.max;
	return [ x0 + ( i + 0.5 ) * ( x1 - x0 ) / room.size, room.min[ 1 ], z0 + ( j + 0.5 ) * ( z1 - z0 ) / room.size ];

}

/** Pixel (column, row) whose centre is nearest a floor point. */
export function floorPixel( room: ShadowRoom, x: number, z: number ): [ number, number ] {

	const i = Math.round( ( x - room.min[ 0 ] ) / ( room.max[ 0 ] - room.min[ 0 ] ) * room.size - 0.5 );
	const j = Math.round( ( z - room.min[ 2 ] ) / ( room.max[ 2 ] - room.min[ 2 ] ) * room.size - 0.5 );
	return [ i, j ];

}

export interface WindowCrossing {
	/** Where the segment (or ray) meets the wall plane, or null when it never does. */
	point: Vec3 | null;
	/** Through the window rectangle. */
	lit: boolean;
	/** Distance in the wall plane from the crossing to the window's outline (0 on it). */
	edgeDistance: number;
	/** |crossing - from|. */
	distance: number;
}

/**
 * From a floor point toward the light: a point light at `light` (segment) or, with
 * `directional`, along the unit direction `light` (ray). The room is a convex box, so the
 * segment leaves it exactly once; through the window iff it crosses the wall plane inside it.
 */
export function windowCrossing( room: ShadowRoom, from: Vec3, light: Vec3, directional = false ): WindowCrossing {

	const d: Vec3 = directional ? light : [ light[ 0 ] - from[ 0 ], light[ 1 ] - from[ 1 ], light[ 2 ] - from[ 2 ] ];
	const w = room.window;
	if ( Math.abs( d[ 0 ] ) < 1e-12 ) return { point: null, lit: false, edgeDistance: Infinity, distance: Infinity };
	const t = ( w.wallX - from[ 0 ] ) / d[ 0 ];
	if ( t < 0 || ( ! directional && t > 1 ) ) return { point: null, lit: false, edgeDistance: Infinity, distance: Infinity };

	const point: Vec3 = [ from[ 0 ] + t * d[ 0 ], from[ 1 ] + t * d[ 1 ], from[ 2 ] + t * d[ 2 ] ];
	const inside = point[ 1 ] >= w.y[ 0 ] && point[ 1 ] <= w.y[ 1 ] && point[ 2 ] >= w.z[ 0 ] && point[ 2 ] <= w.z[ 1 ];

	// Distance to the rectangle's outline, inside or out.
	const dy = Math.max( w.y[ 0 ] - point[ 1 ], 0, point[ 1 ] - w.y[ 1 ] );
	const dz = Math.max( w.z[ 0 ] - point[ 2 ], 0, point[ 2 ] - w.z[ 1 ] );
	const edgeDistance = inside
		? Math.min( point[ 1 ] - w.y[ 0 ], w.y[ 1 ] - point[ 1 ], point[ 2 ] - w.z[ 0 ], w.z[ 1 ] - point[ 2 ] )
		: Math.hypot( dy, dz );

	const distance = Math.hypot( point[ 0 ] - from[ 0 ], point[ 1 ] - from[ 1 ], point[ 2 ] - from[ 2 ] );
	return { point, lit: inside, edgeDistance, distance };

}

/**
 * Half-width, in the wall plane, of the band around the window's outline left out of the
 * comparison: two texels of the mip level the shader picks (level = softness · distance) seen
 * from the probe, plus a floor pixel mapped onto the wall and a centimetre.
 */
export function penumbraBand( room: ShadowRoom, crossing: WindowCrossing, softness: number, light: Vec3, from: Vec3,
	directional = false ): number {

	const maxLevel = Math.log2( room.resolution );
	const level = Math.min( Math.max( softness * crossing.distance, 0 ), maxLevel );
	const axisDistance = room.window.wallX - room.probe[ 0 ];
	const texel = 2 * axisDistance / room.resolution; // one level-0 texel on the wall, at the face centre
	const pixel = ( room.max[ 0 ] - room.min[ 0 ] ) / room.size;
	// A point light's segment maps floor onto wall scaled by (1 - t) (t at the wall).
	const t = directional ? 0 : ( room.window.wallX - from[ 0 ] ) / ( light[ 0 ] - from[ 0 ] );
	return 2 * Math.pow( 2, level ) * texel + pixel * Math.SQRT2 * ( 1 - t ) + 0.01;

}

/** Where the uncorrected lookup looks: the ray from the probe along the fragment's light direction. */
export function uncorrectedLit( room: ShadowRoom, from: Vec3, light: Vec3 ): boolean {

	const d: Vec3 = [ light[ 0 ] - from[ 0 ], light[ 1 ] - from[ 1 ], light[ 2 ] - from[ 2 ] ];
	const c = room.probe;
	let exit = Infinity;
	for ( let a = 0; a < 3; a ++ ) {

		if ( Math.abs( d[ a ] ) < 1e-12 ) continue;
		const t = ( ( d[ a ] > 0 ? room.max[ a ] : room.min[ a ] ) - c[ a ] ) / d[ a ];
		exit = Math.min( exit, t );

	}

	const p: Vec3 = [ c[ 0 ] + exit * d[ 0 ], c[ 1 ] + exit * d[ 1 ], c[ 2 ] + exit * d[ 2 ] ];
	const w = room.window;
	return Math.abs( p[ 0 ] - w.wallX ) < 1e-9 && p[ 1 ] >= w.y[ 0 ] && p[ 1 ] <= w.y[ 1 ] && p[ 2 ] >= w.z[ 0 ] && p[ 2 ] <= w.z[ 1 ];

}

export interface Agreement {
	agreement: number;
	compared: number;
	excluded: number;
	litFraction: number;
}

/**
 * Lit/dark of a rendered visibility image (row-major, top row first) against the segment test,
 * leaving out the penumbra band (scaled by bandScale). Lit in the render: visibility > 0.5.
 */
export function compareLitDark( room: ShadowRoom, visibility: ArrayLike<number>, light: Vec3, softness: number, bandScale = 1,
	include: ( from: Vec3 ) => boolean = () => true ): Agreement {

	let agree = 0, compared = 0, excluded = 0, lit = 0;
	for ( let j = 0; j < room.size; j ++ ) for ( let i = 0; i < room.size; i ++ ) {

		const from = floorPoint( room, i, j );
		if ( ! include( from ) ) continue;
		const crossing = windowCrossing( room, from, light );
		if ( crossing.point && crossing.edgeDistance < bandScale * penumbraBand( room, crossing, softness, light, from ) ) {

			excluded ++;
			continue;

		}

		const renderedLit = visibility[ j * room.size + i ] > 0.5;
		compared ++;
		if ( crossing.lit ) lit ++;
		if ( renderedLit === crossing.lit ) agree ++;

	}

	return { agreement: agree / compared, compared, excluded, litFraction: lit / compared };

}
