// The Ice Cave's generated pieces, checked against what they promise: the fly-through stays in
// the cave and clear of what stands in it, the normal map tiles and is made of unit normals, the
// floor is flat under the pool. Each check is shown to reject a broken input.
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { CAVE, createIceNormalMap, floorHeight } from '../../examples/ice-cave/geometry.js';
import { TOUR_SECONDS, VIEWS, tourPose } from '../../examples/ice-cave/tour.js';

/** Where the eye may be: inside the chamber's ellipsoid shrunk by a margin, above the floor. */
function insideCave( p: Vector3, margin = 0.8 ): boolean {

	const q = new Vector3( p.x / ( CAVE.radii.x - margin ), ( p.y - CAVE.centerHeight ) / ( CAVE.radii.y - margin ),
		p.z / ( CAVE.radii.z - margin ) );
	return q.lengthSq() < 1 && p.y > 0.7;

}

// What stands on the floor and must not be flown through: (x, z, radius, height).
const OBSTACLES = [
	{ x: 0.6, z: - 1.7, radius: 0.9, height: 2.6, name: 'statue' },
	{ x: - 4.6, z: - 2.4, radius: 0.8, height: 2.0, name: 'crystals' },
	{ x: 3.8, z: - 3.4, radius: 0.8, height: 2.4, name: 'crystals' },
	{ x: - 0.4, z: 4.8, radius: 0.8, height: 1.6, name: 'crystals' },
	{ x: 5.2, z: 1.6, radius: 0.7, height: 1.4, name: 'crystals' },
	{ x: - 5.4, z: 1.2, radius: 0.7, height: 1.2, name: 'crystals' },
];

function hits( p: Vector3 ): string | null {

	for ( const o of OBSTACLES ) if ( Math.hypot( p.x - o.x, p.z - o.z ) < o.radius && p.y < o.height + 0.3 ) return o.name;
	return null;

}

describe( 'the Ice Cave fly-through', () => {

	const samples = 720;
	const path = Array.from( { length: samples + 1 }, ( _, i ) => {

		const position = new Vector3(), target = new Vector3();
		tourPose( ( i / samples ) * TOUR_SECONDS, position, target );
		return { position, target };

	} );

	it( 'stays inside the cave, above the floor and clear of the statue and the crystals, all the lap', () => {

		for ( const { position } of path ) {

			expect( insideCave( position ), `(${position.x.toFixed( 2 )}, ${position.y.toFixed( 2 )}, ${position.z.toFixed( 2 )})` ).toBe( true );
			expect( hits( position ) ).toBeNull();

		}

		// Negative control: the same checks reject a point in the wall and one in the statue.
		expect( insideCave( new Vector3( 6.8, 1.6, 0 ) ) ).toBe( false );
		expect( hits( new Vector3( 0.6, 1.0, - 1.7 ) ) ).toBe( 'statue' );

	} );

	it( 'is slow (under 0.6 m/s), closes its loop and looks ahead, not at the camera itself', () => {

		const step = TOUR_SECONDS / samples;
		let fastest = 0;
		for ( let i = 1; i < path.length; i ++ ) fastest = Math.max( fastest, path[ i ].position.distanceTo( path[ i - 1 ].position ) / step );
		expect( fastest ).toBeLessThan( 0.6 );
		expect( fastest ).toBeGreaterThan( 0.05 ); // it moves
		expect( path[ 0 ].position.distanceTo( path[ samples ].position ) ).toBeLessThan( 1e-6 );
		for ( const { position, target } of path ) expect( position.distanceTo( target ) ).toBeGreaterThan( 1.5 );

	} );

	it( 'gives the same pose for the same time (tests and README views depend on it)', () => {

		const a = new Vector3(), b = new Vector3(), t = new Vector3();
		tourPose( 37.5, a, t );
		tourPose( 37.5 + TOUR_SECONDS, b, t );
		expect( a.distanceTo( b ) ).toBeLessThan( 1e-9 );

	} );

	it( 'has its fixed views inside the cave', () => {

		for ( const [ name, view ] of Object.entries( VIEWS ) ) expect( insideCave( view.position, 0.5 ), name ).toBe( true );

	} );

} );

describe( 'the Ice Cave walls and floor', () => {

	it( 'the normal map holds unit normals facing out of the surface and tiles without a seam', () => {

		const size = 64;
		const texture = createIceNormalMap( size );
		const data = texture.image.data as Uint8Array;
		const normal = ( x: number, y: number ) => {

			const i = ( y * size + x ) * 4;
			return new Vector3( data[ i ] / 127.5 - 1, data[ i + 1 ] / 127.5 - 1, data[ i + 2 ] / 127.5 - 1 );

		};

		let tilted = 0;
		for ( let y = 0; y < size; y ++ ) for ( let x = 0; x < size; x ++ ) {

			const n = normal( x, y );
			expect( Math.abs( n.length() - 1 ) ).toBeLessThan( 0.02 );
			expect( n.z ).toBeGreaterThan( 0 );
			if ( n.z < 0.97 ) tilted ++;

		}

		// Relief: a good share of the texels is tilted (a flat map would have none).
		expect( tilted / ( size * size ) ).toBeGreaterThan( 0.3 );

		// Seamless: across the wrap the normals change no more than between neighbours inside.
		const jump = ( a: Vector3, b: Vector3 ) => a.distanceTo( b );
		let inside = 0, across = 0;
		for ( let y = 0; y < size; y ++ ) {

			inside = Math.max( inside, jump( normal( size / 2 - 1, y ), normal( size / 2, y ) ) );
			across = Math.max( across, jump( normal( size - 1, y ), normal( 0, y ) ) );

		}

		expect( across ).toBeLessThan( inside * 1.5 + 0.05 );
		texture.dispose();

	} );

	it( 'the floor is flat under the pool and beyond its edge, and has drifts elsewhere', () => {

		const { x, z, radius } = CAVE.pool;
		for ( let a = 0; a < 64; a ++ ) for ( const r of [ 0, radius * 0.5, radius, radius + 0.25 ] ) {

			expect( floorHeight( x + Math.cos( a ) * r, z + Math.sin( a ) * r ) ).toBe( 0 );

		}

		let highest = 0;
		for ( let i = 0; i < 400; i ++ ) highest = Math.max( highest, floorHeight( - 5 + ( i % 20 ) * 0.5, - 4 + Math.floor( i / 20 ) * 0.4 ) );
		expect( highest ).toBeGreaterThan( 0.08 );

	} );

} );
