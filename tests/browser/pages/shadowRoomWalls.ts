// The walls of a shadow-oracle room as meshes: five solid walls and the +x wall around its window.
import { DoubleSide, Mesh, PlaneGeometry, type Material, type Scene } from 'three';
import type { ShadowRoom } from '../../oracle/shadowRoom.js';

/** Adds the walls to the scene with the given material; returns them (their geometries are the caller's to dispose). */
export function addShadowRoomWalls( scene: Scene, room: ShadowRoom, material: Material ): Mesh[] {

	const [ x0, y0, z0 ] = room.min;
	const [ x1, y1, z1 ] = room.max;
	const w = room.window;
	material.side = DoubleSide;
	const walls: Mesh[] = [];

	// An axis-aligned rectangle on the plane axis = at, spanning [a0,a1] × [b0,b1] on the other two axes.
	const rect = ( axis: 'x' | 'y' | 'z', at: number, a0: number, a1: number, b0: number, b1: number ) => {

		if ( a1 - a0 <= 0 || b1 - b0 <= 0 ) return;
		const mesh = new Mesh( new PlaneGeometry( a1 - a0, b1 - b0 ), material );
		const ca = ( a0 + a1 ) / 2, cb = ( b0 + b1 ) / 2;
		if ( axis === 'x' ) {

			mesh.rotation.y = Math.PI / 2; mesh.position.set( at, cb, - ca );

		} // a = -z, b = y

		if ( axis === 'y' ) {

			mesh.rotation.x = Math.PI / 2; mesh.position.set( ca, at, cb );

		} // a = x, b = z

		if ( axis === 'z' ) {

			mesh.position.set( ca, cb, at );

		} // a = x, b = y

		scene.add( mesh );
		walls.push( mesh );

	};

	rect( 'x', x0, - z1, - z0, y0, y1 );
	rect( 'z', z0, x0, x1, y0, y1 );
	rect( 'z', z1, x0, x1, y0, y1 );
	rect( 'y', y1, x0, x1, z0, z1 );
	// +x wall around the window (a runs along -z).
	rect( 'x', x1, - z1, - w.z[ 1 ], y0, y1 );
	rect( 'x', x1, - w.z[ 0 ], - z0, y0, y1 );
	rect( 'x', x1, - w.z[ 1 ], - w.z[ 0 ], y0, w.y[ 0 ] );
	rect( 'x', x1, - w.z[ 1 ], - w.z[ 0 ], w.y[ 1 ], y1 );
	return walls;

}
