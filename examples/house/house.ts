// The house, generated in code: three rooms of different colours, sizes and heights off one
// corridor, doorways between them, windows in the outer walls, a reflective floor in every room
// (one material per room, so each floor's probes are chosen for its own room) and a glass table.
// Only geometry and descriptions live here; main.ts makes the probes and the materials' effects.
import {
	Box3, BoxGeometry, BufferGeometry, Color, ConeGeometry, CylinderGeometry, DataTexture, Float32BufferAttribute, FrontSide,
	Group, LinearFilter, LinearMipmapLinearFilter, Mesh, MeshLambertMaterial, MeshPhysicalMaterial, MeshStandardMaterial,
	PlaneGeometry, RepeatWrapping, RGBAFormat, SphereGeometry, SRGBColorSpace, Vector3, type Material,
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
	/** Wooden planks, or tiles (the kitchen). */
	floorKind: 'planks' | 'tiles';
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
	/** The room's wall material (the sun's soft shadows from the room's probe). */
	walls: MeshLambertMaterial;
	/** The room's furniture materials (the sun's patches from three's shadow map, like the floors). */
	furniture: MeshStandardMaterial[];
}

export interface House {
	group: Group;
	rooms: HouseRoom[];
	/** Doorways and windows, every one in world space. */
	openings: Opening[];
	windows: Opening[];
	/** The glass table in the living room: its top and the glass ball on it refract (main.ts binds them). */
	table: { top: Mesh<BoxGeometry, MeshPhysicalMaterial>; ball: Mesh<SphereGeometry, MeshPhysicalMaterial>; legs: Mesh[]; room: number };
	/** Everything static that casts into three's shadow map (the floors' sun patches). */
	casters: Mesh[];
	/** Every material the house made, for binding and disposal. */
	materials: Material[];
	dispose(): void;
}

export const BLEND_DISTANCE = 0.6;
const DOOR_HEIGHT = 2.15;

export const ROOMS: RoomSpec[] = [
	{ name: 'corridor', min: [ - 6, 0, - 1 ], max: [ 6, 2.6, 1 ], colour: '#efe6d2', floorColour: '#a87a4c', floorKind: 'planks',
		probe: [ 0.3, 1.3, 0.1 ], priority: 0 },
	{ name: 'kitchen', min: [ - 6, 0, 1 ], max: [ - 1, 3.0, 6 ], colour: '#f3d27a', floorColour: '#e8e4dc', floorKind: 'tiles',
		probe: [ - 3.2, 1.4, 3.9 ], priority: 1 },
	{ name: 'living room', min: [ - 1, 0, 1 ], max: [ 6, 3.4, 7.5 ], colour: '#8fb4e3', floorColour: '#c89a66', floorKind: 'planks',
		probe: [ 2.4, 1.5, 4.0 ], priority: 1 },
	{ name: 'bedroom', min: [ - 3, 0, - 6 ], max: [ 3.5, 2.8, - 1 ], colour: '#a8d49a', floorColour: '#d2ad84', floorKind: 'planks',
		probe: [ 0.6, 1.3, - 3.4 ], priority: 1 },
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

/** A deterministic value noise in [0, 1): a few octaves of smoothed lattice noise, tileable over `size`. */
function noiseField( size: number, seed: number, cells: number[] ): Float32Array {

	const field = new Float32Array( size * size );
	let s = seed * 7919 + 104729;
	const random = () => ( s = ( s * 16807 ) % 2147483647 ) / 2147483647;
	let total = 0;
	for ( const n of cells ) {

		const lattice = Array.from( { length: n * n }, random );
		const at = ( i: number, j: number ) => lattice[ ( ( j % n ) * n ) + ( i % n ) ];
		const weight = 1 / n;
		total += weight;
		for ( let y = 0; y < size; y ++ ) for ( let x = 0; x < size; x ++ ) {

			const u = x / size * n, v = y / size * n;
			const i = Math.floor( u ), j = Math.floor( v );
			const fu = ( u - i ) * ( u - i ) * ( 3 - 2 * ( u - i ) ), fv = ( v - j ) * ( v - j ) * ( 3 - 2 * ( v - j ) );
			const value = at( i, j ) * ( 1 - fu ) * ( 1 - fv ) + at( i + 1, j ) * fu * ( 1 - fv ) + at( i, j + 1 ) * ( 1 - fu ) * fv
				+ at( i + 1, j + 1 ) * fu * fv;
			field[ y * size + x ] += value * weight;

		}

	}

	for ( let i = 0; i < field.length; i ++ ) field[ i ] /= total;
	return field;

}

function colourTexture( size: number, texel: ( x: number, y: number ) => [ number, number, number ] ): DataTexture {

	const data = new Uint8Array( size * size * 4 );
	for ( let y = 0; y < size; y ++ ) for ( let x = 0; x < size; x ++ ) {

		const [ r, g, b ] = texel( x, y );
		const i = ( y * size + x ) * 4;
		data[ i ] = Math.round( 255 * Math.min( 1, Math.max( 0, r ) ) );
		data[ i + 1 ] = Math.round( 255 * Math.min( 1, Math.max( 0, g ) ) );
		data[ i + 2 ] = Math.round( 255 * Math.min( 1, Math.max( 0, b ) ) );
		data[ i + 3 ] = 255;

	}

	const texture = new DataTexture( data, size, size, RGBAFormat );
	texture.colorSpace = SRGBColorSpace;
	texture.wrapS = texture.wrapT = RepeatWrapping;
	texture.magFilter = LinearFilter;
	texture.minFilter = LinearMipmapLinearFilter;
	texture.generateMipmaps = true;
	texture.needsUpdate = true;
	return texture;

}

/** The texels are sRGB: a Color's components are linear (three's working space). */
function srgb( colour: Color ): Color {

	return colour.clone().convertLinearToSRGB();

}

/** Painted plaster: the room's colour with a faint cloudy variation. */
function plasterTexture( colour: Color, seed: number ): DataTexture {

	const size = 128;
	const noise = noiseField( size, seed, [ 4, 8, 16, 32 ] );
	colour = srgb( colour );
	return colourTexture( size, ( x, y ) => {

		const k = 0.92 + 0.12 * noise[ y * size + x ];
		return [ colour.r * k, colour.g * k, colour.b * k ];

	} );

}

/** Wooden planks: six boards across the 2 m tile, staggered joints, grain along the boards. */
function plankTexture( colour: Color, seed: number ): DataTexture {

	const size = 256;
	const grain = noiseField( size, seed, [ 4, 16, 64 ] );
	const boards = 8;
	colour = srgb( colour );
	return colourTexture( size, ( x, y ) => {

		const board = Math.floor( y / size * boards );
		const along = ( x / size + ( ( board * 0.37 ) % 1 ) ) % 1;
		const gap = y % ( size / boards ) === 0 || Math.abs( along - 0.5 ) < 0.003;
		if ( gap ) return [ colour.r * 0.35, colour.g * 0.35, colour.b * 0.35 ];
		const tone = 0.82 + 0.2 * ( ( board * 0.618 ) % 1 );
		const streak = grain[ ( y * size + Math.floor( x * 0.25 ) ) % ( size * size ) ];
		const k = tone * ( 0.85 + 0.3 * streak );
		return [ colour.r * k, colour.g * k, colour.b * k ];

	} );

}

/** One wall face of a room: a rectangle on the plane axis = at, facing `inward`, minus the openings in it. */
function addWall( positions: number[], normals: number[], uvs: number[], axis: 'x' | 'y' | 'z', at: number,
	a: [ number, number ], b: [ number, number ], inward: 1 | - 1, holes: Array<{ a: [ number, number ]; b: [ number, number ] }> ): void {

	// Axis → the (a, b) axes in the plane; uv from world coordinates so the tiles line up across walls.
	const [ ia, ib ] = axis === 'x' ? [ 2, 1 ] : axis === 'y' ? [ 0, 2 ] : [ 0, 1 ];
	const ifix = axis === 'x' ? 0 : axis === 'y' ? 1 : 2;
	const cut = ( range: [ number, number ], key: 'a' | 'b' ) => {

		const inside = holes.flatMap( ( h ) => h[ key ] ).filter( ( x ) => x > range[ 0 ] && x < range[ 1 ] );
		return [ ...new Set( [ range[ 0 ], range[ 1 ], ...inside ] ) ].sort( ( p, q ) => p - q );

	};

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

		let quad = [[ u0, v0 ], [ u1, v0 ], [ u1, v1 ], [ u0, v0 ], [ u1, v1 ], [ u0, v1 ]];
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
	const casters: Mesh[] = [];
	const ceilingMaterial = new MeshLambertMaterial( { color: '#f4f1ea', emissive: '#4d4a44' } );
	ceilingMaterial.name = 'ceilings';
	materials.push( ceilingMaterial );

	const rooms: HouseRoom[] = ROOMS.map( ( spec, index ) => {

		const [ x0, y0, z0 ] = spec.min;
		const [ x1, y1, z1 ] = spec.max;
		const positions: number[] = [], normals: number[] = [], uvs: number[] = [];
		addWall( positions, normals, uvs, 'x', x0, [ z0, z1 ], [ y0, y1 ], 1, holesIn( spec, 'x', x0 ) );
		addWall( positions, normals, uvs, 'x', x1, [ z0, z1 ], [ y0, y1 ], - 1, holesIn( spec, 'x', x1 ) );
		addWall( positions, normals, uvs, 'z', z0, [ x0, x1 ], [ y0, y1 ], 1, holesIn( spec, 'z', z0 ) );
		addWall( positions, normals, uvs, 'z', z1, [ x0, x1 ], [ y0, y1 ], - 1, holesIn( spec, 'z', z1 ) );

		const walls = new MeshLambertMaterial( { map: plasterTexture( new Color( spec.colour ), index + 1 ), side: FrontSide } );
		walls.name = `${spec.name} walls`;
		const wallMesh = new Mesh( geometryOf( positions, normals, uvs ), walls );
		wallMesh.name = `${spec.name} walls`;
		// The walls take the sun from their room's probe, not from three's shadow map; they cast into it.
		wallMesh.castShadow = true;
		group.add( wallMesh );
		casters.push( wallMesh );

		// A white ceiling: the sun never reaches its underside, so it needs no shadows (a faint
		// emissive stands in for the light the floors bounce up).
		const cp: number[] = [], cn: number[] = [], cu: number[] = [];
		addWall( cp, cn, cu, 'y', y1, [ x0, x1 ], [ z0, z1 ], - 1, [] );
		const ceiling = new Mesh( geometryOf( cp, cn, cu ), ceilingMaterial );
		ceiling.name = `${spec.name} ceiling`;
		ceiling.castShadow = true;
		group.add( ceiling );
		casters.push( ceiling );

		const fp: number[] = [], fn: number[] = [], fu: number[] = [];
		addWall( fp, fn, fu, 'y', y0, [ x0, x1 ], [ z0, z1 ], 1, [] );
		const floorColour = new Color( spec.floorColour );
		const floorMap = spec.floorKind === 'tiles' ? tileTexture( srgb( floorColour ), 8, 128, 11 + index )
			: plankTexture( floorColour, 11 + index );
		const floorMaterial = new MeshStandardMaterial( { map: floorMap, roughness: floorRoughness, metalness: 0 } );
		floorMaterial.name = `${spec.name} floor`;
		const floor = new Mesh( geometryOf( fp, fn, fu ), floorMaterial );
		floor.name = `${spec.name} floor`;
		// Until a group gives shadows, the floors take the sun's patches from three's shadow map.
		floor.receiveShadow = true;
		group.add( floor );
		materials.push( walls, floorMaterial );

		const box = new Box3( new Vector3( ...spec.min ), new Vector3( ...spec.max ) );
		return {
			spec, box, influence: box.clone().expandByScalar( BLEND_DISTANCE ), blendDistance: BLEND_DISTANCE,
			probe: new Vector3( ...spec.probe ), floor, walls, furniture: [],
		};

	} );

	// Door frames (a lintel and two jambs, both faces of the wall) and white window frames with a sill.
	const frameMaterial = new MeshStandardMaterial( { color: '#6b4a32', roughness: 0.55 } );
	const windowMaterial = new MeshStandardMaterial( { color: '#f6f6f2', roughness: 0.4 } );
	materials.push( frameMaterial, windowMaterial );
	const addBar = ( o: Opening, along: number, width: number, y: number, height: number, depth: number, material: Material,
		name: string ) => {

		const bar = new Mesh( o.axis === 'z' ? new BoxGeometry( width, height, depth ) : new BoxGeometry( depth, height, width ), material );
		bar.position.set( o.axis === 'z' ? along : o.at, y, o.axis === 'z' ? o.at : along );
		bar.name = name;
		bar.castShadow = true;
		group.add( bar );
		casters.push( bar );

	};

	for ( const o of OPENINGS ) {

		const [ a0, a1 ] = o.along, [ y0, y1 ] = o.y;
		const middle = ( a0 + a1 ) / 2, width = a1 - a0;
		if ( o.kind === 'door' ) {

			addBar( o, middle, width + 0.16, y1 + 0.04, 0.08, 0.14, frameMaterial, 'lintel' );
			for ( const a of [ a0 - 0.04, a1 + 0.04 ] ) addBar( o, a, 0.08, y1 / 2, y1, 0.14, frameMaterial, 'jamb' );

		} else {

			addBar( o, middle, width + 0.12, y1 + 0.03, 0.06, 0.1, windowMaterial, 'window frame' );
			addBar( o, middle, width + 0.2, y0 - 0.03, 0.06, 0.2, windowMaterial, 'window sill' );
			for ( const a of [ a0 - 0.03, a1 + 0.03 ] ) addBar( o, a, 0.06, ( y0 + y1 ) / 2, y1 - y0, 0.1, windowMaterial, 'window frame' );
			// A mullion in the middle of the wide windows.
			if ( width > 2 ) addBar( o, middle, 0.05, ( y0 + y1 ) / 2, y1 - y0, 0.06, windowMaterial, 'mullion' );

		}

	}

	// Furniture, static (in the captures): a sofa and a rug in the living room, a counter in the
	// kitchen, a bed in the bedroom, a bench in the corridor. Boxes, each in its room.
	const furniture = ( room: number, colour: string, roughness: number,
		boxes: Array<[ number, number, number, number, number, number ]> ) => {

		const material = new MeshStandardMaterial( { color: colour, roughness, metalness: 0 } );
		material.name = `${ROOMS[ room ].name} furniture`;
		materials.push( material );
		rooms[ room ].furniture.push( material );
		for ( const [ x, y, z, w, h, d ] of boxes ) {

			const mesh = new Mesh( new BoxGeometry( w, h, d ), material );
			mesh.position.set( x, y, z );
			mesh.name = material.name;
			mesh.castShadow = true;
			mesh.receiveShadow = true;
			group.add( mesh );
			casters.push( mesh );

		}

	};

	furniture( 2, '#c0504d', 0.8, [[ 4.6, 0.25, 2.1, 2.6, 0.5, 0.9 ], [ 4.6, 0.62, 1.7, 2.6, 0.45, 0.22 ], [ 3.35, 0.45, 2.1, 0.2, 0.4, 0.9 ],
		[ 5.85, 0.45, 2.1, 0.2, 0.4, 0.9 ]] );
	furniture( 2, '#2f6f73', 0.9, [[ 2.6, 0.006, 4.6, 3.2, 0.012, 2.2 ]] );
	furniture( 1, '#f7f4ee', 0.35, [[ - 5.65, 0.45, 4.8, 0.7, 0.9, 2.2 ], [ - 4.2, 0.45, 5.65, 2.2, 0.9, 0.7 ]] );
	furniture( 1, '#3c6e71', 0.6, [[ - 2.6, 0.45, 4.6, 1.0, 0.9, 0.7 ]] );
	furniture( 3, '#f0ece4', 0.85, [[ - 1.3, 0.25, - 4.4, 1.6, 0.5, 2.2 ]] );
	furniture( 3, '#7b5cae', 0.7, [[ - 1.3, 0.52, - 4.0, 1.64, 0.06, 1.5 ], [ - 1.3, 0.55, - 5.45, 1.6, 1.1, 0.1 ]] );
	furniture( 0, '#7a5a3c', 0.6, [[ - 1.8, 0.22, - 0.75, 1.6, 0.44, 0.4 ]] );

	// The glass table in the living room: a thick glass top on four wooden legs, a glass ball on it.
	// Moving-object layer in main.ts: the refracting glass is not in its own probe's capture.
	const glass = new MeshPhysicalMaterial( { color: '#e8f7ff', roughness: 0.02, metalness: 0, transmission: 1, thickness: 0.1, ior: 1.5 } );
	glass.name = 'glass table';
	const ballGlass = new MeshPhysicalMaterial( { color: '#ffffff', roughness: 0, metalness: 0, transmission: 1, ior: 1.5 } );
	ballGlass.name = 'glass ball';
	const wood = new MeshStandardMaterial( { color: '#4a3322', roughness: 0.5 } );
	materials.push( glass, ballGlass, wood );
	const top = new Mesh( new BoxGeometry( 1.6, 0.1, 0.9 ), glass );
	top.position.set( 2.6, 0.75, 4.6 );
	top.name = 'glass table top';
	group.add( top );
	const ball = new Mesh( new SphereGeometry( 0.22, 48, 24 ), ballGlass );
	ball.position.set( 2.95, 0.8 + 0.22, 4.5 );
	ball.name = 'glass ball';
	group.add( ball );
	const legs: Mesh[] = [];
	for ( const [ dx, dz ] of [[ - 0.7, - 0.38 ], [ 0.7, - 0.38 ], [ - 0.7, 0.38 ], [ 0.7, 0.38 ]] ) {

		const leg = new Mesh( new BoxGeometry( 0.06, 0.7, 0.06 ), wood );
		leg.position.set( top.position.x + dx, 0.35, top.position.z + dz );
		leg.name = 'table leg';
		leg.castShadow = true;
		group.add( leg );
		legs.push( leg );
		casters.push( leg );

	}

	// Outside: a lawn and a few trees, seen through the windows (and in the captures).
	const lawn = new Mesh( new PlaneGeometry( 80, 80 ), new MeshLambertMaterial( { color: '#6d9a4a' } ) );
	lawn.rotation.x = - Math.PI / 2;
	lawn.position.y = - 0.02;
	lawn.name = 'lawn';
	lawn.receiveShadow = true;
	group.add( lawn );
	const bark = new MeshLambertMaterial( { color: '#6a4a30' } );
	const leaves = new MeshLambertMaterial( { color: '#3f7a3a' } );
	materials.push( lawn.material, bark, leaves );
	for ( const [ x, z, h ] of [[ 11, 4, 4 ], [ 9.5, - 3, 3.2 ], [ - 10, 3.5, 3.6 ], [ 2, 12, 4.4 ], [ - 3, - 11, 3.8 ], [ 4, - 10, 3 ]] ) {

		const trunk = new Mesh( new CylinderGeometry( 0.15, 0.2, h * 0.4, 8 ), bark );
		trunk.position.set( x, h * 0.2, z );
		const crown = new Mesh( new ConeGeometry( h * 0.3, h * 0.75, 10 ), leaves );
		crown.position.set( x, h * 0.4 + h * 0.35, z );
		trunk.name = crown.name = 'tree';
		trunk.castShadow = crown.castShadow = true;
		group.add( trunk, crown );
		casters.push( trunk, crown );

	}

	return {
		group, rooms, openings: OPENINGS, windows: OPENINGS.filter( ( o ) => o.kind === 'window' ),
		table: { top, ball, legs, room: 2 }, casters, materials,
		dispose() {

			group.traverse( ( o ) => ( o as Mesh ).geometry?.dispose() );
			for ( const m of materials ) {

				( m as MeshStandardMaterial ).map?.dispose();
				m.dispose();

			}

		},
	};

}
