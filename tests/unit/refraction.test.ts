import { describe, expect, it } from 'vitest';
import { Box3, Color, Matrix4, MeshBasicMaterial, MeshPhysicalMaterial, MeshStandardMaterial, Vector3 } from 'three';
import {
	LocalCubemap, LocalCubemapUniforms, applyLocalCubemap, dispersionIors, refractDirection, refractRay, refractedLookup,
	removeLocalCubemap, schlickFresnel, transmittance, type LocalCubemapRefractionOptions,
} from 'three-local-cubemap';
import { distanceBasedRoughness } from '../../src/core/math/distanceRoughness.js';
import { intersectSphere, snell } from '../oracle/raytrace.js';

const BOX = new LocalCubemapUniforms().updateFrom( { position: new Vector3( 0.3, 0.2, 0.1 ),
	box: new Box3( new Vector3( - 2, - 1, - 3 ), new Vector3( 2, 2, 3 ) ), boxMatrix: new Matrix4() } );
const probe = () => new LocalCubemap( { position: new Vector3( 0.5, 1, 0.2 ),
	box: new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) ) } );
const unit = ( x: number, y: number, z: number ) => new Vector3( x, y, z ).normalize();

describe( 'refraction models (the TypeScript twin of the GLSL)', () => {

	it( 'refracts by Snell\'s law, unit length, and gives the zero vector on total internal reflection', () => {

		const normal = new Vector3( 0, 1, 0 );
		for ( const angle of [ 0, 0.3, 0.8, 1.3 ] ) {

			const incident = new Vector3( Math.sin( angle ), - Math.cos( angle ), 0 );
			const out = refractDirection( incident, normal, 1 / 1.33 );
			expect( out.length() ).toBeCloseTo( 1, 12 );
			expect( Math.hypot( out.x, out.z ) * 1.33 ).toBeCloseTo( Math.sin( angle ), 12 );
			expect( out.toArray() ).toEqual( ( snell( incident, normal, 1 / 1.33 ) as Vector3 ).toArray().map( ( v ) => expect.closeTo( v, 12 ) ) );

		}

		expect( refractDirection( unit( 0.9, - 0.3, 0 ), new Vector3( 0, 1, 0 ), 1.5 ).lengthSq() ).toBe( 0 );

	} );

	it( 'Schlick\'s Fresnel: F0 at normal incidence, 1 at grazing, rising in between', () => {

		expect( schlickFresnel( 1, 1.5 ) ).toBeCloseTo( 0.04, 12 );
		expect( schlickFresnel( 0, 1.5 ) ).toBe( 1 );
		expect( schlickFresnel( 0.5, 1.5 ) ).toBeGreaterThan( schlickFresnel( 0.9, 1.5 ) );

	} );

	it( 'spreads the ior as three.js and glTF do (dispersion = 20 / Abbe number)', () => {

		const [ r, g, b ] = dispersionIors( 1.5, 8 );
		expect( [ r, g, b ] ).toEqual( [ expect.closeTo( 1.4, 12 ), 1.5, expect.closeTo( 1.6, 12 ) ] );
		expect( dispersionIors( 1.5, 0 ) ).toEqual( [ 1.5, 1.5, 1.5 ] );

	} );

	it( 'absorbs by Beer–Lambert', () => {

		expect( transmittance( 1, 7 ) ).toBe( 1 );
		expect( transmittance( 0.5, 2 ) ).toBeCloseTo( 0.25, 12 );
		expect( transmittance( 0, 0 ) ).toBe( 1 );

	} );

	it( 'one interface: the ray goes on inside to the box, the way there is the distance inside', () => {

		const position = new Vector3( 0.5, 0, - 0.4 );
		const view = unit( - 0.3, - 1, 0.2 );
		const ray = refractRay( BOX, position, view, new Vector3( 0, 1, 0 ), 1.33, 0 );
		expect( ray.origin.toArray() ).toEqual( position.toArray() );
		const wall = ray.origin.clone().addScaledVector( ray.direction, ray.inside );
		expect( wall.y ).toBeCloseTo( - 1, 9 ); // the floor of the box

	} );

	it( 'two interfaces: exact for a sphere of diameter thickness (against an independent trace)', () => {

		const centre = new Vector3( 0.2, 0.3, - 0.5 );
		const radius = 0.7;
		for ( const [ x, y ] of [[ 0, 0 ], [ 0.3, 0.1 ], [ - 0.5, 0.4 ], [ 0.1, - 0.62 ]] ) {

			const origin = new Vector3( x + centre.x, y + centre.y, 3 );
			const view = new Vector3( 0, 0, - 1 );
			const t = intersectSphere( { origin, direction: view }, centre, radius ) as number;
			const point = origin.clone().addScaledVector( view, t );
			const normal = point.clone().sub( centre ).divideScalar( radius );
			const ray = refractRay( BOX, point, view, normal, 1.5, 2 * radius );

			const inward = snell( view, normal, 1 / 1.5 ) as Vector3;
			const chord = intersectSphere( { origin: point.clone().addScaledVector( inward, 1e-9 ), direction: inward }, centre, radius ) as number;
			const exit = point.clone().addScaledVector( inward, chord + 1e-9 );
			const out = snell( inward, exit.clone().sub( centre ).divideScalar( - radius ), 1.5 ) as Vector3;
			expect( ray.origin.distanceTo( exit ) ).toBeLessThan( 1e-7 );
			expect( ray.direction.distanceTo( out ) ).toBeLessThan( 1e-7 );
			expect( ray.inside ).toBeCloseTo( exit.distanceTo( point ), 7 );

		}

	} );

	it( 'looks up the corrected direction: from C to where the refracted ray meets the box', () => {

		const position = new Vector3( 0.5, 0, - 0.4 );
		const { direction } = refractedLookup( BOX, BOX.position, position, unit( - 0.3, - 1, 0.2 ), new Vector3( 0, 1, 0 ), 1.33, 0 );
		expect( BOX.position.clone().add( direction ).y ).toBeCloseTo( - 1, 9 );

	} );

} );

describe( 'distance-based roughness', () => {

	const surface = new Vector3( 0, 0, 0 );
	const c = new Vector3( 0, 1, 0 );

	it( 'amount 0 gives the roughness back exactly', () => {

		expect( distanceBasedRoughness( new Vector3( 0, 0, - 0.1 ), surface, c, 0.37, 0 ) ).toBe( 0.37 );

	} );

	it( 'at the contact it falls to PR² (HDRP\'s lerp( 0, PR, PR )); a hit as far from the surface as from C keeps PR', () => {

		expect( distanceBasedRoughness( new Vector3( 0, 0, 0 ), surface, c, 0.3, 1 ) ).toBeCloseTo( 0.09, 12 );
		expect( distanceBasedRoughness( new Vector3( 0, 0.5, - 3 ), surface, c, 0.3, 1 ) ).toBe( 0.3 );
		expect( distanceBasedRoughness( new Vector3( 0, 0, - 1 ), surface, c, 0.3, 0.5 ) ).toBeLessThan( 0.3 );

	} );

} );

describe( 'applyLocalCubemap( …, { refraction } )', () => {

	const bad: Array<[ unknown, RegExp ]> = [
		[ { ior: 1 }, /refraction\.ior must be a finite number above 1/ ],
		[ { ior: 0.8 }, /refraction\.ior/ ],
		[ { ior: Number.NaN }, /refraction\.ior/ ],
		[ { ior: Infinity }, /refraction\.ior/ ],
		[ {}, /refraction\.ior/ ],
		[ { ior: 1.5, thickness: - 0.1 }, /refraction\.thickness must be a finite number ≥ 0/ ],
		[ { ior: 1.5, dispersion: - 1 }, /refraction\.dispersion/ ],
		[ { ior: 1.5, absorption: [ 1, 0, 0 ] }, /refraction\.absorption must be a THREE\.Color/ ],
		[ { ior: 1.5, absorption: new Color( 2, 0, 0 ) }, /refraction\.absorption channels must lie in 0\.\.1/ ],
		[ { ior: 1.5, ioor: 1.4 }, /option refraction has unknown key "ioor"/ ],
		[ 1.5, /option refraction must be an object/ ],
	];

	for ( const [ options, message ] of bad ) {

		it( `rejects ${JSON.stringify( options )} with a clear Error`, () => {

			const material = new MeshBasicMaterial();
			expect( () => applyLocalCubemap( material, probe(), { refraction: options as LocalCubemapRefractionOptions } ) ).toThrow( message );
			expect( material.defines ).toBeUndefined(); // nothing half-applied

		} );

	}

	it( 'one define for every optics; ior and the rest are uniforms', () => {

		const a = applyLocalCubemap( new MeshStandardMaterial(), probe(), { refraction: { ior: 1.3 } } );
		const b = applyLocalCubemap( new MeshStandardMaterial(), probe(),
			{ refraction: { ior: 1.7, thickness: 2, dispersion: 1, absorption: new Color( 0.5, 0.5, 0.5 ) } } );
		expect( a.defines ).toEqual( b.defines );
		expect( a.customProgramCacheKey() ).toBe( b.customProgramCacheKey() );
		expect( 'LOCAL_CUBEMAP_REFRACTION' in ( a.defines as object ) ).toBe( true );

	} );

	it( 'takes over a MeshPhysicalMaterial\'s transmission while bound and puts it back', () => {

		const glass = new MeshPhysicalMaterial( { transmission: 0.8 } );
		const before = glass.version;
		applyLocalCubemap( glass, probe(), { refraction: { ior: 1.5 } } );
		expect( glass.transmission ).toBe( 0 ); // three sees no transmission: no transmission pass
		expect( glass.version ).toBeGreaterThan( before );
		glass.transmission = 0.6; // the refraction's weight now
		removeLocalCubemap( glass );
		expect( Object.prototype.hasOwnProperty.call( glass, 'transmission' ) ).toBe( false );
		expect( glass.transmission ).toBe( 0.6 );

	} );

	it( 'names the same functions as the GLSL chunk it mirrors (the oracle tests check the GLSL itself)', async () => {

		const { localcubemap_refraction_pars_fragment: glsl } = await import( 'three-local-cubemap/shaders' );
		for ( const name of [ 'localCubemapSchlickFresnel', 'localCubemapRefractRay', 'localCubemapTransmittance',
			'localCubemapRefractedRadiance' ] ) expect( glsl ).toContain( name );
		expect( glsl ).toMatch( /\( ior - 1\.0 \) \* 0\.025 \* localCubemapRefraction\.dispersion/ );

	} );

} );
