// The two-room oracle scene as meshes: each room's six checker walls facing into the room (front
// faces only, so the two coincident halves of the shared wall never fight), with the doorway cut
// out of both halves.
import { BufferGeometry, Float32BufferAttribute, FrontSide, Mesh, MeshBasicMaterial, Vector3 } from 'three';
import { CELLS, wallAxes } from '../../oracle/checkerRoom.js';
import { roomCellColour, type TwoRooms } from '../../oracle/twoRooms.js';

/** One mesh per room, vertex-coloured; the caller disposes geometry and material. */
export function buildTwoRoomWalls( scene: TwoRooms ): Mesh[] {

	return scene.rooms.map( ( room, r ) => {

		const lo = [ room.min.x, room.min.y, room.min.z ];
		const hi = [ room.max.x, room.max.y, room.max.z ];
		const inside = room.min.clone().lerp( room.max, 0.5 );
		const positions: number[] = [];
		const colours: number[] = [];
		// The shared wall: +x (wall 0) of the west room, -x (wall 1) of the east room.
		const sharedWall = r === 0 ? 0 : 1;
		const door = scene.door;

		for ( let wall = 0; wall < 6; wall ++ ) {

			const [ axis, a, b ] = wallAxes( wall );
			const fixed = wall % 2 === 0 ? hi[ axis ] : lo[ axis ];
			const point = ( u: number, v: number ) => {

				const p = [ 0, 0, 0 ];
				p[ axis ] = fixed; p[ a ] = u; p[ b ] = v;
				return new Vector3( ...p );

			};

			// The doorway in this wall's (a, b) coordinates, or none.
			const hole = wall === sharedWall ? { a: a === 1 ? door.y : door.z, b: b === 1 ? door.y : door.z } : null;

			for ( let i = 0; i < CELLS; i ++ ) for ( let j = 0; j < CELLS; j ++ ) {

				const colour = roomCellColour( room, { wall, i, j } );
				const a0 = lo[ a ] + ( hi[ a ] - lo[ a ] ) * i / CELLS, a1 = lo[ a ] + ( hi[ a ] - lo[ a ] ) * ( i + 1 ) / CELLS;
				const b0 = lo[ b ] + ( hi[ b ] - lo[ b ] ) * j / CELLS, b1 = lo[ b ] + ( hi[ b ] - lo[ b ] ) * ( j + 1 ) / CELLS;
				// Cut the cell at the doorway's edges and leave out the pieces inside it.
				const cutsA = [ a0, ...( hole ? hole.a.filter( ( x ) => x > a0 && x < a1 ) : [] ), a1 ];
				const cutsB = [ b0, ...( hole ? hole.b.filter( ( x ) => x > b0 && x < b1 ) : [] ), b1 ];
				for ( let s = 0; s + 1 < cutsA.length; s ++ ) for ( let t = 0; t + 1 < cutsB.length; t ++ ) {

					const [ u0, u1, v0, v1 ] = [ cutsA[ s ], cutsA[ s + 1 ], cutsB[ t ], cutsB[ t + 1 ] ];
					if ( hole ) {

						const um = ( u0 + u1 ) / 2, vm = ( v0 + v1 ) / 2;
						if ( um > hole.a[ 0 ] && um < hole.a[ 1 ] && vm > hole.b[ 0 ] && vm < hole.b[ 1 ] ) continue;

					}

					let quad = [ point( u0, v0 ), point( u1, v0 ), point( u1, v1 ), point( u0, v0 ), point( u1, v1 ), point( u0, v1 ) ];
					// Wind the triangles so their front faces look into the room.
					const normal = quad[ 1 ].clone().sub( quad[ 0 ] ).cross( quad[ 2 ].clone().sub( quad[ 0 ] ) );
					if ( normal.dot( inside.clone().sub( quad[ 0 ] ) ) < 0 ) quad = [ quad[ 0 ], quad[ 2 ], quad[ 1 ], quad[ 3 ], quad[ 5 ], quad[ 4 ] ];
					for ( const p of quad ) {

						positions.push( p.x, p.y, p.z );
						colours.push( ...colour );

					}

				}

			}

		}

		const geometry = new BufferGeometry();
		geometry.setAttribute( 'position', new Float32BufferAttribute( positions, 3 ) );
		geometry.setAttribute( 'color', new Float32BufferAttribute( colours, 3 ) );
		const mesh = new Mesh( geometry, new MeshBasicMaterial( { vertexColors: true, side: FrontSide } ) );
		mesh.name = `${room.name} room`;
		return mesh;

	} );

}
