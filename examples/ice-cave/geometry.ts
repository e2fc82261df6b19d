// The cave's geometry, generated: a noisy ellipsoid chamber with ridged ice walls, a floor with
// snow drifts and a rim around the pool, openings in the rock, clusters of crystals, the statue's
// crystal cluster, and the walls' normal map. Deterministic, so pixel tests can rely on it.
import {
	BufferAttribute, BufferGeometry, CylinderGeometry, DataTexture, Euler, LinearMipmapLinearFilter, Matrix4,
	OctahedronGeometry, Quaternion, RepeatWrapping, RGBAFormat, SphereGeometry, Vector3,
} from 'three';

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

/** Ridged noise in [0, 1]: sharp crests where the noise crosses zero (ice ridges, cracks). */
export function ridged( p: Vector3, octaves = 3 ): number {

	let sum = 0, amplitude = 0.5, frequency = 1, norm = 0;
	for ( let i = 0; i < octaves; i ++ ) {

		const n = 1 - Math.abs( valueNoise( p.x * frequency + 11.3, p.y * frequency - 4.1, p.z * frequency + 7.7 ) );
		sum += amplitude * n * n;
		norm += amplitude;
		frequency *= 2.1;
		amplitude *= 0.5;

	}

	return sum / norm;

}

/** A repeatable random sequence in [0, 1) (Park–Miller): the scene's only randomness. */
export function seededRandom( seed: number ): () => number {

	let s = seed % 2147483647;
	if ( s <= 0 ) s += 2147483646;
	return () => ( s = ( s * 16807 ) % 2147483647 ) / 2147483647;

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
	/** The frozen pool on the floor: centre (x, z) and radius. The floor rises into a rim around it. */
	pool: { x: number; z: number; radius: number };
}

export const CAVE: CaveShape = {
	radii: new Vector3( 7, 4.2, 6 ),
	centerHeight: 1.6,
	openings: [
		{ direction: new Vector3( 0.3, 0.9, - 0.3 ).normalize(), angle: 0.2 },
		{ direction: new Vector3( - 0.55, 0.75, 0.35 ).normalize(), angle: 0.13 },
		{ direction: new Vector3( 0.78, 0.55, 0.3 ).normalize(), angle: 0.1 },
	],
	pool: { x: 1.3, z: 1.5, radius: 1.9 },
};

/** Height of the floor at (x, z): low snow drifts, flat under the pool, a rim around it. */
export function floorHeight( x: number, z: number, shape: CaveShape = CAVE ): number {

	// Flat a little beyond the pool's edge: the floor's triangles are ~0.2 m wide, and one that
	// spanned the edge while rising would cut into the pool's disc.
	const d = Math.hypot( x - shape.pool.x, z - shape.pool.z ) - shape.pool.radius - 0.3;
	if ( d < 0 ) return 0;
	const rim = 0.14 * Math.exp( - ( ( d - 0.3 ) ** 2 ) / 0.05 );
	const drift = 0.22 * Math.max( 0, fbm( new Vector3( x * 0.45, 3.1, z * 0.45 ), 3 ) + 0.1 );
	const rise = Math.min( 1, d / 0.6 );
	return rim + drift * rise * rise;

}

/** Where an opening's edge runs: its half-angle, wobbled by noise round the edge so the hole is not a circle. */
function edgeAngle( opening: Opening, dir: Vector3 ): number {

	return opening.angle * ( 1 + 0.45 * fbm( _edge.copy( dir ).multiplyScalar( 9 ), 2 ) );

}

const _edge = new Vector3();
const _across = new Vector3();
/** Directions within this angle outside an opening's edge are pulled onto it: a smooth outline. */
const EDGE_SNAP = 0.05;

/**
 * Whether `dir` lies in an opening (its triangles are removed). A direction just outside an edge
 * is moved onto it, so the hole's outline follows the edge instead of the sphere's grid steps.
 */
function shapeOpening( dir: Vector3, shape: CaveShape ): boolean {

	for ( const o of shape.openings ) {

		const a = dir.angleTo( o.direction ), edge = edgeAngle( o, dir );
		if ( a < edge ) return true;
		if ( a < edge + EDGE_SNAP ) {

			_across.copy( dir ).addScaledVector( o.direction, - Math.cos( a ) ).normalize();
			dir.copy( o.direction ).multiplyScalar( Math.cos( edge ) ).addScaledVector( _across, Math.sin( edge ) );

		}

	}

	return false;

}

/**
 * The chamber: a sphere stretched to the radii, pushed in and out by smooth and ridged noise (ice
 * ridges, rock ledges), its lower part flattened into a floor with drifts, with the triangles
 * that face an opening removed. UVs in metres, for the generated normal map: planar on the floor
 * and on the ceiling's cap, around and up on the walls.
 */
export function createChamberGeometry( shape: CaveShape = CAVE, widthSegments = 200, heightSegments = 120 ): BufferGeometry {

	const sphere = new SphereGeometry( 1, widthSegments, heightSegments );
	const position = sphere.getAttribute( 'position' ) as BufferAttribute;
	const uv = sphere.getAttribute( 'uv' ) as BufferAttribute;
	const p = new Vector3();
	const dir = new Vector3();
	const isOpen: boolean[] = [];
	// Repeats of the normal map around the chamber: an integer, so the seam meets itself.
	const around = Math.round( 2 * Math.PI * 0.5 * ( shape.radii.x + shape.radii.z ) * UV_PER_METRE );
	for ( let i = 0; i < position.count; i ++ ) {

		dir.fromBufferAttribute( position, i ).normalize();
		isOpen.push( shapeOpening( dir, shape ) );
		const broad = 0.16 * fbm( p.copy( dir ).multiplyScalar( 2.2 ) );
		const ridges = 0.075 * ridged( p.copy( dir ).multiplyScalar( 5.5 ), 3 );
		// Strata: ledges that run round the chamber, broken up by noise.
		const strata = 0.018 * Math.sin( dir.y * 38 + 5 * fbm( p.copy( dir ).multiplyScalar( 3 ), 2 ) );
		const fine = 0.02 * fbm( p.copy( dir ).multiplyScalar( 16 ), 2 );
		p.copy( dir ).multiply( shape.radii ).multiplyScalar( 1 + broad + ridges + strata + fine );
		p.y += shape.centerHeight;
		if ( p.y <= 0 ) {

			p.y = floorHeight( p.x, p.z, shape ); // the floor
			uv.setXY( i, p.x * UV_PER_METRE, p.z * UV_PER_METRE );

		} else if ( dir.y > 0.8 ) {

			// The ceiling's cap: planar too, else the map would pinch into a star at the pole.
			uv.setXY( i, p.x * UV_PER_METRE, p.z * UV_PER_METRE );

		} else {

			uv.setXY( i, uv.getX( i ) * around, p.y * UV_PER_METRE );

		}

		position.setXYZ( i, p.x, p.y, p.z );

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

/** Normal-map repeats per metre of wall or floor. */
export const UV_PER_METRE = 0.45;

/**
 * The walls' tangent-space normal map, made at start-up: ridged, periodic value noise (cracks and
 * frost) turned into normals by central differences. Tiles seamlessly; `size` texels square.
 */
export function createIceNormalMap( size = 256, strength = 5 ): DataTexture {

	// Value noise on a lattice of `cells` × `cells` that wraps, so the tile repeats without a seam.
	const noise = ( s: number, t: number, cells: number, salt: number ) => {

		const px = s * cells, py = t * cells;
		const xi = Math.floor( px ), yi = Math.floor( py );
		const fx = px - xi, fy = py - yi;
		const u = fx * fx * ( 3 - 2 * fx ), v = fy * fy * ( 3 - 2 * fy );
		const h = ( ix: number, iy: number ) => hash( ( ( ix % cells ) + cells ) % cells, ( ( iy % cells ) + cells ) % cells, salt );
		return ( h( xi, yi ) * ( 1 - u ) + h( xi + 1, yi ) * u ) * ( 1 - v ) + ( h( xi, yi + 1 ) * ( 1 - u ) + h( xi + 1, yi + 1 ) * u ) * v;

	};

	const height = new Float32Array( size * size );
	for ( let y = 0; y < size; y ++ ) for ( let x = 0; x < size; x ++ ) {

		const s = x / size, t = y / size;
		let value = 0, amplitude = 0.5;
		for ( let octave = 0; octave < 4; octave ++ ) {

			const n = noise( s, t, 6 << octave, octave * 13 + 1 );
			value += amplitude * ( octave < 2 ? 1 - Math.abs( n ) : n ); // ridges at the coarse octaves: cracks
			amplitude *= 0.5;

		}

		height[ y * size + x ] = value;

	}

	const data = new Uint8Array( size * size * 4 );
	const at = ( x: number, y: number ) => height[ ( ( y + size ) % size ) * size + ( ( x + size ) % size ) ];
	const n = new Vector3();
	for ( let y = 0; y < size; y ++ ) for ( let x = 0; x < size; x ++ ) {

		const dx = ( at( x + 1, y ) - at( x - 1, y ) ) * strength;
		const dy = ( at( x, y + 1 ) - at( x, y - 1 ) ) * strength;
		n.set( - dx, - dy, 1 ).normalize();
		const i = ( y * size + x ) * 4;
		data[ i ] = Math.round( ( n.x * 0.5 + 0.5 ) * 255 );
		data[ i + 1 ] = Math.round( ( n.y * 0.5 + 0.5 ) * 255 );
		data[ i + 2 ] = Math.round( ( n.z * 0.5 + 0.5 ) * 255 );
		data[ i + 3 ] = 255;

	}

	const texture = new DataTexture( data, size, size, RGBAFormat );
	texture.name = 'ice normal map';
	texture.wrapS = texture.wrapT = RepeatWrapping;
	texture.generateMipmaps = true;
	texture.minFilter = LinearMipmapLinearFilter;
	texture.needsUpdate = true;
	return texture;

}

/** Crystal clusters merged into one geometry: one draw call. */
export function createCrystalsGeometry( clusters: Array<{ at: Vector3; count: number; height: number }> ): BufferGeometry {

	const positions: number[] = [];
	const crystal = new OctahedronGeometry( 1, 0 ); // non-indexed already: flat facets
	const source = crystal.getAttribute( 'position' ) as BufferAttribute;
	const m = new Matrix4();
	const v = new Vector3();
	const random = seededRandom( 17 );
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

/**
 * The ice statue: a cluster of tall hexagonal crystals with pointed tips around a central spire,
 * merged into one geometry (one draw call), standing on the floor at `at`.
 */
export function createStatueGeometry( at: Vector3, height = 2.4 ): BufferGeometry {

	const positions: number[] = [];
	const random = seededRandom( 29 );
	const m = new Matrix4();
	const v = new Vector3();
	const add = ( radius: number, length: number, tilt: Euler, offset: Vector3 ) => {

		// A hexagonal prism with a pointed tip: a 6-sided cylinder plus a cone, non-indexed (flat facets).
		const prism = new CylinderGeometry( radius, radius * 1.08, length, 6, 1, false ).toNonIndexed();
		const tip = new CylinderGeometry( 0, radius, radius * 2.2, 6, 1, true ).toNonIndexed();
		tip.translate( 0, length / 2 + radius * 1.1, 0 );
		for ( const part of [ prism, tip ] ) {

			part.translate( 0, length / 2, 0 );
			m.compose( at.clone().add( offset ), new Quaternion().setFromEuler( tilt ), new Vector3( 1, 1, 1 ) );
			const source = part.getAttribute( 'position' ) as BufferAttribute;
			for ( let i = 0; i < source.count; i ++ ) {

				v.fromBufferAttribute( source, i ).applyMatrix4( m );
				positions.push( v.x, v.y, v.z );

			}

			part.dispose();

		}

	};

	add( 0.28, height, new Euler( 0, 0.3, 0 ), new Vector3( 0, - 0.05, 0 ) );
	for ( let k = 0; k < 9; k ++ ) {

		const angle = ( k / 9 ) * Math.PI * 2 + random() * 0.4;
		const lean = 0.35 + random() * 0.45;
		const r = 0.12 + random() * 0.14;
		const length = height * ( 0.3 + random() * 0.45 );
		const offset = new Vector3( Math.cos( angle ) * 0.26, - 0.08, Math.sin( angle ) * 0.26 );
		// Lean outwards: rotate about the horizontal axis perpendicular to the direction out.
		const tilt = new Euler( Math.sin( angle ) * lean, random() * Math.PI, - Math.cos( angle ) * lean );
		add( r, length, tilt, offset );

	}

	const geometry = new BufferGeometry();
	geometry.setAttribute( 'position', new BufferAttribute( new Float32Array( positions ), 3 ) );
	geometry.computeVertexNormals();
	return geometry;

}
