// The checker room of the oracles as three.js meshes, and the CPU trace of the colour it shows:
// shared by the reflection and refraction oracle pages so both see the same room.
import {
	BufferGeometry, DoubleSide, Float32BufferAttribute, LinearSRGBColorSpace, Mesh, MeshBasicMaterial, NoToneMapping,
	PlaneGeometry, WebGLRenderer, type Vector3,
} from 'three';
import { CELLS, cellAt, cellColour, cellIndex, wallAxes, type CheckerRoomDescription } from '../../oracle/checkerRoom.js';
import { exitBox } from '../../oracle/raytrace.js';

/** Six walls of CELLS×CELLS flat-coloured quads, in box space. */
export function buildWalls( room: CheckerRoomDescription ): Mesh[] {

	const lo = [ room.min.x, room.min.y, room.min.z ];
	const hi = [ room.max.x, room.max.y, room.max.z ];
	const walls: Mesh[] = [];
	for ( let wall = 0; wall < 6; wall ++ ) {

		const [ axis, a, b ] = wallAxes( wall );
		const fixed = wall % 2 === 0 ? hi[ axis ] : lo[ axis ];
		const positions: number[] = [];
		const colours: number[] = [];
		const corner = ( u: number, v: number ) => {

			const p = [ 0, 0, 0 ];
			p[ axis ] = fixed;
			p[ a ] = lo[ a ] + ( hi[ a ] - lo[ a ] ) * u / CELLS;
			p[ b ] = lo[ b ] + ( hi[ b ] - lo[ b ] ) * v / CELLS;
			return p;

		};

		for ( let i = 0; i < CELLS; i ++ ) for ( let j = 0; j < CELLS; j ++ ) {

			const c = cellColour( cellIndex( { wall, i, j } ) );
			const quad = [ corner( i, j ), corner( i + 1, j ), corner( i + 1, j + 1 ), corner( i, j ), corner( i + 1, j + 1 ), corner( i, j + 1 ) ];
			for ( const p of quad ) {

				positions.push( ...p );
				colours.push( ...c );

			}

		}

		const geometry = new BufferGeometry();
		geometry.setAttribute( 'position', new Float32BufferAttribute( positions, 3 ) );
		geometry.setAttribute( 'color', new Float32BufferAttribute( colours, 3 ) );
		const mesh = new Mesh( geometry, new MeshBasicMaterial( { vertexColors: true, side: DoubleSide } ) );
		mesh.matrixAutoUpdate = false;
		mesh.matrix.copy( room.matrix );
		walls.push( mesh );

	}

	return walls;

}

/** The colour the room shows along a world direction from a world point (CPU trace). */
export function traceRoom( room: CheckerRoomDescription, worldOrigin: Vector3, worldDirection: Vector3 ): [ number, number, number ] {

	const inverse = room.matrix.clone().invert();
	const origin = worldOrigin.clone().applyMatrix4( inverse );
	const direction = worldDirection.clone().transformDirection( inverse );
	const t = exitBox( { origin, direction }, room.min, room.max );
	return cellColour( cellIndex( cellAt( room, origin.addScaledVector( direction, t ) ) ) );

}

/** The oracle pages' renderer: no antialiasing, linear output, no tone mapping, so colours read back as painted. */
export function createOracleRenderer( width: number, height: number ): WebGLRenderer {

	const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
	renderer.setPixelRatio( 1 );
	renderer.setSize( width, height );
	renderer.outputColorSpace = LinearSRGBColorSpace;
	renderer.toneMapping = NoToneMapping;
	document.body.appendChild( renderer.domElement );
	return renderer;

}

/** A horizontal plane at box-space height y spanning the whole room (water, a floor), facing up. */
export function roomLevelPlane( room: CheckerRoomDescription, y: number, segments = 1 ): PlaneGeometry {

	const size = room.max.clone().sub( room.min );
	return new PlaneGeometry( size.x, size.z, segments, segments ).rotateX( - Math.PI / 2 )
		.translate( ( room.min.x + room.max.x ) / 2, y, ( room.min.z + room.max.z ) / 2 );

}
