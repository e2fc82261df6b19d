// The cave's geometry, generated: a noisy ellipsoid chamber with a flat floor and openings in
// the rock, and clusters of crystals. Deterministic, so pixel tests can rely on it.
import { BufferAttribute, BufferGeometry, OctahedronGeometry, SphereGeometry, Vector3, Matrix4, Quaternion, Euler } from 'three';

/** A repeatable hash-based value noise in [-1, 1]. */
function hash( x: number, y: number, z: number ): number {

	let h = Math.imul( x, 374761393 ) + Math.imul( y, 668265263 ) + Math.imul( z, 2147483647 );
	h = Math.imul( h ^ ( h >>> 13 ), 1274126177 );
	return ( ( h ^ ( h >>> 16 ) ) & 0xffff ) / 0x7fff - 1;

}

function valueNoise( x: number, y: number, z: number ): number {

	const xi = Math.floor( x ), yi = Math.floor( y ), zi = Math.floor( z );
	const fx = x - xi, fy = y - yi, fz = z - zi;
	const s = ( t: number ) => t * t * ( 3 - 2 * t );
	const u = s( fx ), v = s( fy ), w = s( fz );
	let result = 0;
	for ( let dz = 0; dz < 2; dz ++ ) for ( let dy = 0; dy < 2; dy ++ ) for ( let dx = 0; dx < 2; dx ++ ) {

		const weight = ( dx ? u : 1 - u ) * ( dy ? v : 1 - v ) * ( dz ? w : 1 - w );
		result += weight * hash( xi + dx, yi + dy, zi + dz );

	}

	return result;

}

export function fbm( p: Vector3, octaves = 4 ): number {

	let sum = 0, amplitude = 0.5, frequency = 1;
	for ( let i = 0; i < octaves; i ++ ) {

		sum += amplitude * valueNoise( p.x * frequency, p.y * frequency, p.z * frequency );
		frequency *= 2.03;
		amplitude *= 0.5;

	}

	return sum;

}

export interface Opening {
	/** Direction from the chamber's centre, normalised. */
	direction: Vector3;
	/** Half-angle of the hole, radians. */
	angle: number;
}

export interface CaveShape {
	/** Ellipsoid radii of the chamber. */
	radii: Vector3;
	/** Height of the chamber's centre above the floor. */
	centerHeight: number;
	openings: Opening[];
}

export const CAVE: CaveShape = {
	radii: new Vector3( 7, 4.2, 6 ),
	centerHeight: 1.6,
	openings: [
		{ direction: new Vector3( 0.3, 0.9, - 0.3 ).normalize(), angle: 0.2 },
		{ direction: new Vector3( - 0.55, 0.75, 0.35 ).normalize(), angle: 0.13 },
		{ direction: new Vector3( 0.78, 0.55, 0.3 ).normalize(), angle: 0.1 },
	],
};

/**
 * The chamber: a sphere stretched to the radii, pushed in and out by noise, its lower part
 * flattened into a floor at y = 0, with the triangles that face an opening removed.
 */
export function createChamberGeometry( shape: CaveShape = CAVE, widthSegments = 112, heightSegments = 64 ): BufferGeometry {

	const sphere = new SphereGeometry( 1, widthSegments, heightSegments );
	const position = sphere.getAttribute( 'position' ) as BufferAttribute;
	const p = new Vector3();
	const dir = new Vector3();
	const isOpen: boolean[] = [];
	for ( let i = 0; i < position.count; i ++ ) {

		dir.fromBufferAttribute( position, i ).normalize();
		const bump = 1 + 0.16 * fbm( p.copy( dir ).multiplyScalar( 2.2 ) ) + 0.05 * fbm( p.copy( dir ).multiplyScalar( 7.5 ), 2 );
		p.copy( dir ).multiply( shape.radii ).multiplyScalar( bump );
		p.y += shape.centerHeight;
		if ( p.y < 0 ) p.y = 0; // the floor
		position.setXYZ( i, p.x, p.y, p.z );
		isOpen.push( shape.openings.some( ( o ) => dir.angleTo( o.direction ) < o.angle ) );

	}

	// Keep the triangles none of whose corners lies in an opening.
	const index = sphere.getIndex()!;
	const kept: number[] = [];
	for ( let t = 0; t < index.count; t += 3 ) {

		const a = index.getX( t ), b = index.getX( t + 1 ), c = index.getX( t + 2 );
		if ( ! isOpen[ a ] && ! isOpen[ b ] && ! isOpen[ c ] ) kept.push( a, b, c );

	}

	// Seen from inside: reverse the winding instead of rendering back faces.
	for ( let t = 0; t < kept.length; t += 3 ) [ kept[ t + 1 ], kept[ t + 2 ] ] = [ kept[ t + 2 ], kept[ t + 1 ] ];
	sphere.setIndex( kept );
	sphere.deleteAttribute( 'normal' );
	sphere.computeVertexNormals();
	return sphere;

}

/** Crystal clusters merged into one geometry: one draw call. */
export function createCrystalsGeometry( clusters: Array<{ at: Vector3; count: number; height: number }> ): BufferGeometry {

	const positions: number[] = [];
	const crystal = new OctahedronGeometry( 1, 0 ); // non-indexed already: flat facets
	const source = crystal.getAttribute( 'position' ) as BufferAttribute;
	const m = new Matrix4();
	const v = new Vector3();
	let seed = 17;
	const random = () => ( seed = ( seed * 16807 ) % 2147483647 ) / 2147483647;
	for ( const cluster of clusters ) {

		for ( let k = 0; k < cluster.count; k ++ ) {

			const h = cluster.height * ( 0.5 + 0.6 * random() );
			const tilt = new Quaternion().setFromEuler( new Euler( ( random() - 0.5 ) * 0.9, random() * Math.PI * 2, ( random() - 0.5 ) * 0.9 ) );
			const offset = new Vector3( ( random() - 0.5 ) * 0.9, 0, ( random() - 0.5 ) * 0.9 );
			m.compose( cluster.at.clone().add( offset ), tilt, new Vector3( 0.16 * h, h, 0.16 * h ) );
			for ( let i = 0; i < source.count; i ++ ) {

				v.fromBufferAttribute( source, i ).applyMatrix4( m );
				positions.push( v.x, v.y, v.z );

			}

		}

	}

	crystal.dispose();
	const geometry = new BufferGeometry();
	geometry.setAttribute( 'position', new BufferAttribute( new Float32Array( positions ), 3 ) );
	geometry.computeVertexNormals(); // flat facets: the geometry is non-indexed
	return geometry;

}
