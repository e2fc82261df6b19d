// The house, generated in code: three rooms of different colours, sizes and heights off one
// corridor, doorways between them, windows in the outer walls, a reflective floor in every room
// (one material per room, so each floor's probes are chosen for its own room) and a glass table.
// Only geometry and descriptions live here; main.ts makes the probes and the materials' effects.
import {
	Box3, BoxGeometry, BufferGeometry, Color, Float32BufferAttribute, FrontSide, Group, Mesh, MeshLambertMaterial,
	MeshPhysicalMaterial, MeshStandardMaterial, Vector3, type Material,
} from 'three';
import { tileTexture } from '../shared/room.js';

/** An opening in a wall: the wall plane axis = at, the opening's extent on the other two axes. */
export interface Opening {
	axis: 'x' | 'z';
	at: number;
	/** Extent along the horizontal axis of the wall (z for an x wall, x for a z wall). */
	along: [ number, number ];
	/** Extent in height. */
	y: [ number, number ];
	kind: 'door' | 'window';
}

export interface RoomSpec {
	name: string;
	/** The room's inner box: walls, floor and ceiling. */
	min: [ number, number, number ];
	max: [ number, number, number ];
	/** Wall colour. */
	colour: string;
	floorColour: string;
	/** Where the room's probe is baked. */
	probe: [ number, number, number ];
	/** Higher-priority probes blend over lower ones (the corridor is lowest). */
	priority: number;
}

export interface HouseRoom {
	spec: RoomSpec;
	/** The projection box of the room's probe: the room itself. */
	box: Box3;
	/** The room grown by blendDistance: weight 1 in the whole room, a fade into the neighbours. */
	influence: Box3;
	blendDistance: number;
	probe: Vector3;
	floor: Mesh<BufferGeometry, MeshStandardMaterial>;
	/** The room's wall and ceiling material (shadow receivers). */
	walls: MeshLambertMaterial;
}

export interface House {
	group: Group;
	rooms: HouseRoom[];
	/** Doorways and windows, every one in world space. */
	openings: Opening[];
	windows: Opening[];
	table: { top: Mesh<BoxGeometry, MeshPhysicalMaterial>; legs: Mesh[] };
	/** Every material the house made, for binding and disposal. */
	materials: Material[];
	dispose(): void;
}

export const BLEND_DISTANCE = 0.6;
const DOOR_HEIGHT = 2.15;

export const ROOMS: RoomSpec[] = [
	{ name: 'corridor', min: [ - 6, 0, - 1 ], max: [ 6, 2.6, 1 ], colour: '#e6e0d4', floorColour: '#8a7a66', probe: [ 0.3, 1.3, 0.1 ], priority: 0 },
	{ name: 'kitchen', min: [ - 6, 0, 1 ], max: [ - 1, 3.0, 6 ], colour: '#e8c15a', floorColour: '#d0c8b8', probe: [ - 3.2, 1.4, 3.9 ], priority: 1 },
	{ name: 'living room', min: [ - 1, 0, 1 ], max: [ 6, 3.4, 7.5 ], colour: '#6f9fd8', floorColour: '#a08060', probe: [ 2.4, 1.5, 4.0 ], priority: 1 },
	{ name: 'bedroom', min: [ - 3, 0, - 6 ], max: [ 3.5, 2.8, - 1 ], colour: '#88c07a', floorColour: '#b8a890', probe: [ 0.6, 1.3, - 3.4 ], priority: 1 },
];

export const OPENINGS: Opening[] = [
	{ axis: 'z', at: 1, along: [ - 4.2, - 3.0 ], y: [ 0, DOOR_HEIGHT ], kind: 'door' }, // corridor ↔ kitchen
	{ axis: 'z', at: 1, along: [ 1.8, 3.2 ], y: [ 0, DOOR_HEIGHT ], kind: 'door' }, // corridor ↔ living room
	{ axis: 'z', at: - 1, along: [ - 0.6, 0.6 ], y: [ 0, DOOR_HEIGHT ], kind: 'door' }, // corridor ↔ bedroom
	{ axis: 'x', at: - 1, along: [ 2.6, 3.8 ], y: [ 0, DOOR_HEIGHT ], kind: 'door' }, // kitchen ↔ living room
	{ axis: 'x', at: - 6, along: [ 2.5, 4.5 ], y: [ 1.0, 2.4 ], kind: 'window' }, // kitchen, west
	{ axis: 'x', at: 6, along: [ 2.2, 5.8 ], y: [ 0.9, 2.9 ], kind: 'window' }, // living room, east
	{ axis: 'z', at: 7.5, along: [ 0.5, 3.5 ], y: [ 1.0, 2.8 ], kind: 'window' }, // living room, north
	{ axis: 'z', at: - 6, along: [ - 1.5, 1.5 ], y: [ 1.0, 2.2 ], kind: 'window' }, // bedroom, south
	{ axis: 'x', at: 6, along: [ - 0.6, 0.6 ], y: [ 0.8, 2.2 ], kind: 'window' }, // corridor, east end
];

/** One wall face of a room: a rectangle on the plane axis = at, facing `inward`, minus the openings in it. */
function addWall( positions: number[], normals: number[], uvs: number[], axis: 'x' | 'y' | 'z', at: number,
	a: [ number, number ], b: [ number, number ], inward: 1 | - 1, holes: Array<{ a: [ number, number ]; b: [ number, number ] }> ): void {

	// Axis → the (a, b) axes in the plane; uv from world coordinates so the tiles line up across walls.
	const [ ia, ib ] = axis === 'x' ? [ 2, 1 ] : axis === 'y' ? [ 0, 2 ] : [ 0, 1 ];
	const ifix = axis === 'x' ? 0 : axis === 'y' ? 1 : 2;
	const cut = ( range: [ number, number ], key: 'a' | 'b' ) => [ ...new Set( [ range[ 0 ], range[ 1 ], ...holes.flatMap( ( h ) => h[ key ] ).filter( ( x ) => x > range[ 0 ] && x < range[ 1 ] ) ] ) ].sort( ( p, q ) => p - q );
	const cutsA = cut( a, 'a' ), cutsB = cut( b, 'b' );
	const corner = ( u: number, v: number ) => {

		const p = [ 0, 0, 0 ];
		p[ ifix ] = at; p[ ia ] = u; p[ ib ] = v;
		return p;

	};

	for ( let s = 0; s + 1 < cutsA.length; s ++ ) for ( let t = 0; t + 1 < cutsB.length; t ++ ) {

		const [ u0, u1, v0, v1 ] = [ cutsA[ s ], cutsA[ s + 1 ], cutsB[ t ], cutsB[ t + 1 ] ];
		const um = ( u0 + u1 ) / 2, vm = ( v0 + v1 ) / 2;
		if ( holes.some( ( h ) => um > h.a[ 0 ] && um < h.a[ 1 ] && vm > h.b[ 0 ] && vm < h.b[ 1 ] ) ) continue;

		let quad = [ [ u0, v0 ], [ u1, v0 ], [ u1, v1 ], [ u0, v0 ], [ u1, v1 ], [ u0, v1 ] ];
		// (a × b) points along +axis for x and z walls' (z, y) / (x, y) pairs as chosen, and -y for the floor plane:
		// flip the winding when that is not the inward side.
		const sign = axis === 'x' ? - 1 : axis === 'y' ? - 1 : 1;
		if ( sign !== inward ) quad = [ quad[ 0 ], quad[ 2 ], quad[ 1 ], quad[ 3 ], quad[ 5 ], quad[ 4 ] ];
		for ( const [ u, v ] of quad ) {

			positions.push( ...corner( u, v ) );
			const n = [ 0, 0, 0 ];
			n[ ifix ] = inward;
			normals.push( ...n );
			uvs.push( u / 2, v / 2 );

		}

	}

}

function geometryOf( positions: number[], normals: number[], uvs: number[] ): BufferGeometry {

	const geometry = new BufferGeometry();
	geometry.setAttribute( 'position', new Float32BufferAttribute( positions, 3 ) );
	geometry.setAttribute( 'normal', new Float32BufferAttribute( normals, 3 ) );
	geometry.setAttribute( 'uv', new Float32BufferAttribute( uvs, 2 ) );
	return geometry;

}

/** The openings lying in a wall of the room, in that wall's (a, b) coordinates. */
function holesIn( spec: RoomSpec, axis: 'x' | 'z', at: number ): Array<{ a: [ number, number ]; b: [ number, number ] }> {

	const [ horizontal ] = axis === 'x' ? [ 2 ] : [ 0 ];
	return OPENINGS
		.filter( ( o ) => o.axis === axis && Math.abs( o.at - at ) < 1e-9 )
		// Only the part of the opening that lies within this room's wall.
		.filter( ( o ) => o.along[ 1 ] > spec.min[ horizontal ] && o.along[ 0 ] < spec.max[ horizontal ] )
		.map( ( o ) => ( { a: o.along, b: o.y } ) );

}

/** Builds the house. `floorRoughness` is the reflective floors' roughness. */
export function buildHouse( floorRoughness = 0.12 ): House {

	const group = new Group();
	group.name = 'house';
	const materials: Material[] = [];

	const rooms: HouseRoom[] = ROOMS.map( ( spec, index ) => {

		const [ x0, y0, z0 ] = spec.min;
		const [ x1, y1, z1 ] = spec.max;
		const positions: number[] = [], normals: number[] = [], uvs: number[] = [];
		addWall( positions, normals, uvs, 'x', x0, [ z0, z1 ], [ y0, y1 ], 1, holesIn( spec, 'x', x0 ) );
		addWall( positions, normals, uvs, 'x', x1, [ z0, z1 ], [ y0, y1 ], - 1, holesIn( spec, 'x', x1 ) );
		addWall( positions, normals, uvs, 'z', z0, [ x0, x1 ], [ y0, y1 ], 1, holesIn( spec, 'z', z0 ) );
		addWall( positions, normals, uvs, 'z', z1, [ x0, x1 ], [ y0, y1 ], - 1, holesIn( spec, 'z', z1 ) );
		addWall( positions, normals, uvs, 'y', y1, [ x0, x1 ], [ z0, z1 ], - 1, [] );

		const wallMap = tileTexture( new Color( spec.colour ), 4, 64, index + 1 );
		const walls = new MeshLambertMaterial( { map: wallMap, side: FrontSide } );
		walls.name = `${spec.name} walls`;
		const wallMesh = new Mesh( geometryOf( positions, normals, uvs ), walls );
		wallMesh.name = `${spec.name} walls`;
		wallMesh.receiveShadow = true;
		group.add( wallMesh );

		const fp: number[] = [], fn: number[] = [], fu: number[] = [];
		addWall( fp, fn, fu, 'y', y0, [ x0, x1 ], [ z0, z1 ], 1, [] );
		const floorMap = tileTexture( new Color( spec.floorColour ), 8, 128, 11 + index );
		const floorMaterial = new MeshStandardMaterial( { map: floorMap, roughness: floorRoughness, metalness: 0 } );
		floorMaterial.name = `${spec.name} floor`;
		const floor = new Mesh( geometryOf( fp, fn, fu ), floorMaterial );
		floor.name = `${spec.name} floor`;
		floor.receiveShadow = true;
		group.add( floor );
		materials.push( walls, floorMaterial );

		const box = new Box3( new Vector3( ...spec.min ), new Vector3( ...spec.max ) );
		return {
			spec, box, influence: box.clone().expandByScalar( BLEND_DISTANCE ), blendDistance: BLEND_DISTANCE,
			probe: new Vector3( ...spec.probe ), floor, walls,
		};

	} );

	// Door frames: a dark lintel strip over each doorway, both sides.
	const frameMaterial = new MeshLambertMaterial( { color: '#5b4636' } );
	materials.push( frameMaterial );
	for ( const o of OPENINGS.filter( ( x ) => x.kind === 'door' ) ) {

		const width = o.along[ 1 ] - o.along[ 0 ];
		const lintel = new Mesh( o.axis === 'z' ? new BoxGeometry( width + 0.16, 0.08, 0.06 ) : new BoxGeometry( 0.06, 0.08, width + 0.16 ), frameMaterial );
		const middle = ( o.along[ 0 ] + o.along[ 1 ] ) / 2;
		lintel.position.set( o.axis === 'z' ? middle : o.at, o.y[ 1 ] + 0.04, o.axis === 'z' ? o.at : middle );
		lintel.name = 'lintel';
		group.add( lintel );

	}

	// The glass table in the living room: a thick glass top on four wooden legs.
	const glass = new MeshPhysicalMaterial( { color: '#dff4ff', roughness: 0.05, metalness: 0, transmission: 1, thickness: 0.08, ior: 1.5 } );
	glass.name = 'glass table';
	const wood = new MeshStandardMaterial( { color: '#6b4a2f', roughness: 0.6 } );
	materials.push( glass, wood );
	const top = new Mesh( new BoxGeometry( 1.6, 0.08, 0.9 ), glass );
	top.position.set( 2.6, 0.74, 4.6 );
	top.name = 'glass table top';
	group.add( top );
	const legs: Mesh[] = [];
	for ( const [ dx, dz ] of [ [ - 0.7, - 0.38 ], [ 0.7, - 0.38 ], [ - 0.7, 0.38 ], [ 0.7, 0.38 ] ] ) {

		const leg = new Mesh( new BoxGeometry( 0.06, 0.7, 0.06 ), wood );
		leg.position.set( top.position.x + dx, 0.35, top.position.z + dz );
		leg.name = 'table leg';
		group.add( leg );
		legs.push( leg );

	}

	return {
		group, rooms, openings: OPENINGS, windows: OPENINGS.filter( ( o ) => o.kind === 'window' ),
		table: { top, legs }, materials,
		dispose() {

			group.traverse( ( o ) => ( o as Mesh ).geometry?.dispose() );
			for ( const m of materials ) {

				( m as MeshStandardMaterial ).map?.dispose();
				m.dispose();

			}

		},
	};

}
