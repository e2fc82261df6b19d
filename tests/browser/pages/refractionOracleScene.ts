// The refraction oracles' scene, CPU trace and judge, shared by the WebGL page (refraction-oracle.ts)
// and the WebGPU one (webgpu-refraction-oracle.ts): the reflection oracle's checker room seen
// through a flat water surface (one interface) and through a solid glass sphere (two). Each
// pixel's expected colour comes from a CPU ray trace (tests/oracle, never src/): Snell at every
// interface, the box exit, the wall cell, per colour channel with its own ior (dispersion) and
// Beer–Lambert over the way inside.
import { Box3, Color, Matrix4, PerspectiveCamera, SphereGeometry, Vector3, type BufferGeometry } from 'three';
import type { LocalCubemapRefractionOptions } from 'three-local-cubemap';
import { cellAt, cellColour, cellIndex, type CheckerRoomDescription } from '../../oracle/checkerRoom.js';
import { exitBox, intersectSphere, snell } from '../../oracle/raytrace.js';
import { roomLevelPlane } from './checkerRoomWalls.js';

export type RefractionMaterial = 'basic' | 'lambert' | 'phong' | 'standard' | 'physical';

export interface RefractionSettings {
	ior: number;
	thickness?: number;
	dispersion?: number;
	absorption?: [ number, number, number ];
}

export interface RefractionVariant {
	scene: 'water' | 'sphere';
	material: RefractionMaterial;
	/** What the material gets; 'plain': three.js's own CubeRefractionMapping, refractionRatio 1 / truth.ior (negative control). */
	refraction: RefractionSettings | 'plain';
	/** The optics the image is held to: the water's one interface, or the sphere's two. */
	truth: Omit<RefractionSettings, 'thickness'>;
	/** Other optics: the pixels where they and the truth see a different cell in some channel are counted apart. */
	rival?: Omit<RefractionSettings, 'thickness'>;
}

export interface RefractionResult {
	/** Object pixels away from cell edges and the silhouette. */
	considered: number;
	matched: number;
	fraction: number;
	/** Of those, the pixels where the rival optics would see a different cell in some channel. */
	discriminating: number;
	discriminatingMatched: number;
}

export interface FresnelResult {
	normalPixels: number;
	grazingPixels: number;
	/** Largest |combined − mix( refraction-only, reflection-only, F )| in 1/255, near normal incidence and at grazing angles. */
	normalError: number;
	grazingError: number;
	/** The same with a hand-set constant mix (F at normal incidence everywhere): the negative control. */
	constantNormalError: number;
	constantGrazingError: number;
}

export const WIDTH = 320;
export const HEIGHT = 240;
export const OBJECT_LAYER = 1; // not in the capture: the probe sees the room without the refracting object

export const ROOM: CheckerRoomDescription = { min: new Vector3( - 2.1, - 1.3, - 1.9 ), max: new Vector3( 2.3, 1.4, 2.0 ),
	matrix: new Matrix4() };
const WATER_Y = - 0.45;
const WATER_PROBE = new Vector3( 0.6, 0.2, 0.4 );
const WATER_CAMERA = new Vector3( 1.8, 1.0, 1.7 );
const WATER_TARGET = new Vector3( - 0.6, WATER_Y, - 0.7 );
const SPHERE = new Vector3( - 0.9, - 0.2, - 0.5 );
export const SPHERE_RADIUS = 0.75;
const SPHERE_CAMERA = new Vector3( 1.7, 0.45, 1.65 );
const UP = new Vector3( 0, 1, 0 );

/** What a stage of either renderer is made of: the object's geometry (out of the capture), where the probe is, the camera. */
export interface StageLayout {
	geometry: BufferGeometry;
	probePosition: Vector3;
	box: Box3;
	camera: PerspectiveCamera;
}

export function stageLayout( kind: 'water' | 'sphere' ): StageLayout {

	const geometry = kind === 'water'
		? roomLevelPlane( ROOM, WATER_Y, 64 )
		: new SphereGeometry( SPHERE_RADIUS, 256, 128 ).translate( SPHERE.x, SPHERE.y, SPHERE.z );
	// The sphere: ARM's set-up, the probe at the object's centre, the box the room.
	const probePosition = ( kind === 'water' ? WATER_PROBE : SPHERE ).clone();

	const camera = new PerspectiveCamera( 50, WIDTH / HEIGHT, 0.05, 50 );
	camera.layers.enable( OBJECT_LAYER );
	camera.position.copy( kind === 'water' ? WATER_CAMERA : SPHERE_CAMERA );
	camera.lookAt( kind === 'water' ? WATER_TARGET : SPHERE );
	camera.updateMatrixWorld();

	return { geometry, probePosition, box: new Box3( ROOM.min.clone(), ROOM.max.clone() ), camera };

}

export function toOptions( settings: RefractionSettings ): LocalCubemapRefractionOptions {

	const a = settings.absorption;
	return { ior: settings.ior, thickness: settings.thickness ?? 0, dispersion: settings.dispersion ?? 0,
		absorption: a ? new Color( a[ 0 ], a[ 1 ], a[ 2 ] ) : undefined };

}

export function cameraRay( camera: PerspectiveCamera, x: number, y: number ): { origin: Vector3; direction: Vector3 } {

	const through = new Vector3( ( x + 0.5 ) / WIDTH * 2 - 1, ( y + 0.5 ) / HEIGHT * 2 - 1, 0.5 ).unproject( camera );
	return { origin: camera.position.clone(), direction: through.sub( camera.position ).normalize() };

}

export interface Surface {
	point: Vector3;
	/** Outward unit normal. */
	normal: Vector3;
	/** |cos| of the view ray to the normal. */
	cosine: number;
}

export function hitSurface( kind: 'water' | 'sphere', ray: { origin: Vector3; direction: Vector3 } ): Surface | null {

	if ( kind === 'water' ) {

		if ( ray.direction.y >= 0 ) return null;
		const t = ( WATER_Y - ray.origin.y ) / ray.direction.y;
		const point = ray.origin.clone().addScaledVector( ray.direction, t );
		if ( point.x < ROOM.min.x || point.x > ROOM.max.x || point.z < ROOM.min.z || point.z > ROOM.max.z ) return null;
		return { point, normal: UP.clone(), cosine: - ray.direction.y };

	}

	const t = intersectSphere( ray, SPHERE, SPHERE_RADIUS );
	if ( t === null ) return null;
	const point = ray.origin.clone().addScaledVector( ray.direction, t );
	const normal = point.clone().sub( SPHERE ).divideScalar( SPHERE_RADIUS );
	return { point, normal, cosine: - ray.direction.dot( normal ) };

}

/** One channel's way through the object: where it meets the wall and how far it went inside. */
function traceChannel(
	kind: 'water' | 'sphere', surface: Surface, direction: Vector3, ior: number,
): { local: Vector3; inside: number } | null {

	const inward = snell( direction, surface.normal, 1 / ior );
	if ( ! inward ) return null;
	if ( kind === 'water' ) {

		const t = exitBox( { origin: surface.point, direction: inward }, ROOM.min, ROOM.max );
		return { local: surface.point.clone().addScaledVector( inward, t ), inside: t };

	}

	const start = surface.point.clone().addScaledVector( inward, 1e-5 );
	const chord = intersectSphere( { origin: start, direction: inward }, SPHERE, SPHERE_RADIUS );
	if ( chord === null ) return null;
	const exit = start.addScaledVector( inward, chord );
	const outwardNormal = exit.clone().sub( SPHERE ).divideScalar( SPHERE_RADIUS );
	const out = snell( inward, outwardNormal.negate(), ior );
	if ( ! out ) return null;
	const t = exitBox( { origin: exit, direction: out }, ROOM.min, ROOM.max );
	return { local: exit.clone().addScaledVector( out, t ), inside: exit.distanceTo( surface.point ) };

}

/** The documented spread: ±( ior − 1 )·0.025·dispersion for red and blue (three.js's and glTF's). */
function channelIors( ior: number, dispersion: number ): [ number, number, number ] {

	const half = ( ior - 1 ) * 0.025 * dispersion;
	return [ ior - half, ior, ior + half ];

}

/** Holds a render (RGBA, bottom row first) of a refraction variant to the CPU trace. */
export function scoreRefraction( pixels: Uint8Array, camera: PerspectiveCamera, variant: RefractionVariant ): RefractionResult {

	const stage = { camera };
	const iors = channelIors( variant.truth.ior, variant.truth.dispersion ?? 0 );
	const rivalIors = variant.rival ? channelIors( variant.rival.ior, variant.rival.dispersion ?? 0 ) : null;
	const absorption = variant.truth.absorption ?? [ 1, 1, 1 ];
	let considered = 0, matched = 0, discriminating = 0, discriminatingMatched = 0;
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

		const ray = cameraRay( stage.camera, x, y );
		const surface = hitSurface( variant.scene, ray );
		if ( ! surface || surface.cosine < 0.25 ) continue; // silhouette: leave out

		let usable = true, matches = true, split = false;
		for ( let channel = 0; channel < 3 && usable; channel ++ ) {

			const path = traceChannel( variant.scene, surface, ray.direction, iors[ channel ] );
			if ( ! path ) {

				usable = false;
				break;

			}

			const cell = cellAt( ROOM, path.local );
			if ( cell.edge < 0.12 ) usable = false; // cell edges: leave out
			const index = cellIndex( cell );
			if ( rivalIors ) {

				const rivalPath = traceChannel( variant.scene, surface, ray.direction, rivalIors[ channel ] );
				const rivalCell = rivalPath ? cellAt( ROOM, rivalPath.local ) : null;
				if ( ! rivalCell || rivalCell.edge < 0.12 ) usable = false;
				else if ( cellIndex( rivalCell ) !== index ) split = true;

			}

			const expected = cellColour( index )[ channel ] * Math.pow( absorption[ channel ], path.inside );
			if ( Math.abs( pixels[ ( y * WIDTH + x ) * 4 + channel ] / 255 - expected ) > 0.08 ) matches = false;

		}

		if ( ! usable ) continue;
		considered ++;
		if ( matches ) matched ++;
		if ( split ) {

			discriminating ++;
			if ( matches ) discriminatingMatched ++;

		}

	}

	return { considered, matched, fraction: considered ? matched / considered : 0, discriminating, discriminatingMatched };

}

/** The combined render against the Schlick mix of the refraction-only and reflection-only renders of the sphere. */
export function scoreFresnel( combined: Uint8Array, reflected: Uint8Array, refracted: Uint8Array, camera: PerspectiveCamera,
	ior: number ): FresnelResult {

	const IOR = ior;
	const stage = { camera };
	const f0 = ( ( IOR - 1 ) / ( IOR + 1 ) ) ** 2;
	const result: FresnelResult = { normalPixels: 0, grazingPixels: 0, normalError: 0, grazingError: 0, constantNormalError: 0,
		constantGrazingError: 0 };
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

		const surface = hitSurface( 'sphere', cameraRay( stage.camera, x, y ) );
		if ( ! surface ) continue;
		const normal = surface.cosine > 0.95;
		const grazing = surface.cosine > 0.2 && surface.cosine < 0.4;
		if ( ! normal && ! grazing ) continue;

		const fresnel = f0 + ( 1 - f0 ) * ( 1 - surface.cosine ) ** 5;
		let error = 0, constantError = 0;
		for ( let channel = 0; channel < 3; channel ++ ) {

			const k = ( y * WIDTH + x ) * 4 + channel;
			error = Math.max( error, Math.abs( combined[ k ] - ( refracted[ k ] * ( 1 - fresnel ) + reflected[ k ] * fresnel ) ) );
			constantError = Math.max( constantError, Math.abs( combined[ k ] - ( refracted[ k ] * ( 1 - f0 ) + reflected[ k ] * f0 ) ) );

		}

		if ( normal ) {

			result.normalPixels ++;
			result.normalError = Math.max( result.normalError, error );
			result.constantNormalError = Math.max( result.constantNormalError, constantError );

		} else {

			result.grazingPixels ++;
			result.grazingError = Math.max( result.grazingError, error );
			result.constantGrazingError = Math.max( result.constantGrazingError, constantError );

		}

	}

	return result;

}
