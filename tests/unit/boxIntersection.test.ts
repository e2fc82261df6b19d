import { describe, expect, it } from 'vitest';
import { Box3, Matrix4, Vector3 } from 'three';
import { LocalCubemapUniforms, boxContains, boxExitDistance, boxExitPoint, correctDirection } from 'three-local-cubemap';

function uniformsFor( min: Vector3, max: Vector3, matrix = new Matrix4(), position = min.clone().lerp( max, 0.5 ) ) {

	return new LocalCubemapUniforms().updateFrom( { position, box: new Box3( min, max ), boxMatrix: matrix } );

}

describe( 'box exit distance (the TypeScript twin of the GLSL)', () => {

	const box = uniformsFor( new Vector3( - 1, - 2, - 3 ), new Vector3( 4, 5, 6 ) );

	it( 'leaves through the face the ray heads to', () => {

		expect( boxExitDistance( box, new Vector3( 0, 0, 0 ), new Vector3( 1, 0, 0 ) ) ).toBeCloseTo( 4 );
		expect( boxExitDistance( box, new Vector3( 0, 0, 0 ), new Vector3( 0, - 1, 0 ) ) ).toBeCloseTo( 2 );
		expect( boxExitDistance( box, new Vector3( 0, 0, 0 ), new Vector3( 0, 0, 2 ) ) ).toBeCloseTo( 3 ); // t in units of dir

	} );

	it( 'matches brute-force marching along random rays', () => {

		let seed = 7;
		const random = () => ( seed = ( seed * 16807 ) % 2147483647 ) / 2147483647;
		for ( let n = 0; n < 500; n ++ ) {

			const origin = new Vector3( - 1 + 5 * random(), - 2 + 7 * random(), - 3 + 9 * random() );
			const dir = new Vector3( random() - 0.5, random() - 0.5, random() - 0.5 ).normalize();
			const t = boxExitDistance( box, origin, dir );
			const inside = ( s: number ) => boxContains( { ...box, insideMin: box.boxMin, insideMax: box.boxMax },
				origin.clone().addScaledVector( dir, s ) );
			expect( inside( t - 1e-4 ) ).toBe( true );
			expect( inside( t + 1e-4 ) ).toBe( false );

		}

	} );

	it( 'gives finite answers when direction components are zero', () => {

		for ( const dir of [ new Vector3( 1, 0, 0 ), new Vector3( 0, 1, 0 ), new Vector3( 0, 0, - 1 ), new Vector3( 0, 0, 0 ) ] ) {

			const t = boxExitDistance( box, new Vector3( 0, 0, 0 ), dir );
			expect( Number.isNaN( t ) ).toBe( false );
			const p = boxExitPoint( box, new Vector3( 0, 0, 0 ), dir );
			expect( [ p.x, p.y, p.z ].every( Number.isFinite ) ).toBe( true );

		}

	} );

	it( 'gives the same t in box space and world space for an oriented box', () => {

		const matrix = new Matrix4().makeRotationY( 0.7 ).setPosition( 3, - 1, 2 );
		const oriented = uniformsFor( new Vector3( - 1, - 1, - 1 ), new Vector3( 1, 1, 1 ), matrix, new Vector3( 3, - 1, 2 ) );
		const origin = new Vector3( 0.2, 0.1, - 0.3 ).applyMatrix4( matrix );
		const localDir = new Vector3( 1, 0, 0 );
		const worldDir = localDir.clone().transformDirection( matrix );
		expect( boxExitDistance( oriented, origin, worldDir ) ).toBeCloseTo( 0.8 );
		const exit = boxExitPoint( oriented, origin, worldDir ).applyMatrix4( matrix.clone().invert() );
		expect( exit.x ).toBeCloseTo( 1 );

	} );

} );

describe( 'corrected direction', () => {

	const min = new Vector3( 0, 0, 0 ), max = new Vector3( 10, 4, 8 );
	const probe = new Vector3( 2, 1, 3 );
	const box = uniformsFor( min, max, new Matrix4(), probe );

	it( 'points from C to where the ray leaves the box', () => {

		const d = correctDirection( box, probe, new Vector3( 5, 2, 4 ), new Vector3( 1, 0, 0 ) );
		expect( d.toArray() ).toEqual( [ 8, 1, 1 ] ); // P = (10, 2, 4), C = (2, 1, 3)

	} );

	it( 'outside the box, points to where the ray leaves the far side, or to the origin when it heads away', () => {

		// From x = 11 back into the box along -x: it crosses the box and leaves at x = 0.
		expect( correctDirection( box, probe, new Vector3( 11, 2, 4 ), new Vector3( - 1, 0, 0 ) ).toArray() ).toEqual( [ - 2, 1, 1 ] );
		// Heading away from the box: t = 0, the origin itself, not the uncorrected direction.
		expect( correctDirection( box, probe, new Vector3( 11, 2, 4 ), new Vector3( 0, 1, 0 ) ).toArray() ).toEqual( [ 9, 1, 1 ] );

	} );

	it( 'is continuous through every face of the box (no jump where the origin leaves it)', () => {

		let seed = 11;
		const random = () => ( seed = ( seed * 16807 ) % 2147483647 ) / 2147483647;
		const size = max.clone().sub( min );
		const step = 5e-3; // beyond the containment tolerance (1e-4 of the diagonal), which the old rule kept inside
		for ( let n = 0; n < 300; n ++ ) {

			// A point on a random face, a random direction, and the origin just inside and just outside that face.
			const axis = n % 3, side = n % 2;
			const onFace = new Vector3( random(), random(), random() ).multiply( size ).add( min );
			onFace.setComponent( axis, side ? max.getComponent( axis ) : min.getComponent( axis ) );
			const outward = new Vector3().setComponent( axis, side ? 1 : - 1 );
			const dir = new Vector3();
			do dir.set( random() - 0.5, random() - 0.5, random() - 0.5 ).normalize();
			while ( Math.min( Math.abs( dir.x ), Math.abs( dir.y ), Math.abs( dir.z ) ) < 0.05 ); // slope below 21
			const inside = correctDirection( box, probe, onFace.clone().addScaledVector( outward, - step ), dir );
			const outside = correctDirection( box, probe, onFace.clone().addScaledVector( outward, step ), dir );
			// P = X + t·dir with t = (plane − X_k) / dir_k on the exit axis k: moving X by δ moves P
			// by at most δ·(1 + 1/|dir_k|). The old fallback (dir itself outside) jumped by ~|C→P|.
			const slope = 1 + 1 / Math.min( Math.abs( dir.x ), Math.abs( dir.y ), Math.abs( dir.z ) );
			expect( inside.distanceTo( outside ) ).toBeLessThanOrEqual( 2 * step * slope + 1e-9 );
			expect( inside.distanceTo( dir ) ).toBeGreaterThan( 2 * step * slope ); // the old jump fails the bound

		}

	} );

	it( 'falls back to the uncorrected direction only where C is the exit point', () => {

		const onWall = uniformsFor( min, max, new Matrix4(), new Vector3( 10, 1, 3 ) );
		const dir = new Vector3( 1, 0, 0 );
		expect( correctDirection( onWall, onWall.position, new Vector3( 5, 1, 3 ), dir ).toArray() ).toEqual( [ 1, 0, 0 ] );

	} );

	it( 'counts a point lying on a wall as inside (a floor at box.min.y)', () => {

		expect( boxContains( box, new Vector3( 5, 0, 4 ) ) ).toBe( true );
		expect( boxContains( box, new Vector3( 5, - 1e-5, 4 ) ) ).toBe( true );
		expect( boxContains( box, new Vector3( 5, - 0.1, 4 ) ) ).toBe( false );

	} );

	it( 'names the same functions and slab step as the GLSL chunk it mirrors (the oracle tests check the GLSL itself)', async () => {

		const { localcubemap_pars_fragment: glsl } = await import( 'three-local-cubemap/shaders' );
		const names = [
			'localCubemapContains', 'localCubemapExitDistance', 'localCubemapExitPoint', 'localCubemapCorrectDirection', 'localCubemapSafeDirection',
		];
		for ( const name of names ) {

			expect( glsl ).toContain( name );

		}

		expect( glsl ).toMatch( /max\(\s*toMax,\s*toMin\s*\)/ );
		expect( glsl ).toMatch( /1e-8/ );

	} );

} );
