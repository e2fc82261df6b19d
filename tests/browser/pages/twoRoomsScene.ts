// The two-room oracle's cameras and judges, shared by the WebGL page (two-rooms.ts) and the WebGPU
// one (webgpu-two-rooms.ts): every sphere pixel's expected wall cell from the CPU ray trace of
// both rooms (tests/oracle/twoRooms.ts), and the blend zone's documented mix of single-probe renders.
import { PerspectiveCamera, Vector3 } from 'three';
import { classifyColour } from '../../oracle/checkerRoom.js';
import { intersectSphere, reflect } from '../../oracle/raytrace.js';
import { TWO_ROOMS, traceTwoRooms as traceOracle } from '../../oracle/twoRooms.js';

export interface TwoRoomResult {
	considered: number;
	matched: number;
	fraction: number;
	/** Sphere pixels left out because their reflection leaves the room through (or at the edge of) the doorway. */
	throughDoor: number;
}

export interface BlendZoneResult {
	/** Sphere pixels compared (silhouette left out). */
	considered: number;
	/** Sphere pixels where both probes have a share in (0.05, 0.95). */
	mixed: number;
	/** Largest |group render - documented mix| over every channel of every considered pixel, in 1/255. */
	maxError: number;
	/** The same against the mix with the blend order reversed (the negative control): fraction within 2/255. */
	reversedWithin: number;
	/** Largest difference between the two single-probe renders: the mix is not trivially either. */
	probeContrast: number;
}

export interface MixResult extends BlendZoneResult {
	/** Largest |group render - probe i alone| over the considered pixels, per probe (west, east). */
	maxErrorAlone: number[];
}

/** What the mix judge reads of a group (either entry's). */
export interface JudgedGroup {
	readonly order: readonly unknown[];
	sharesAt( point: Vector3 ): { shares: number[]; fallback: number };
}

/** A canvas (or render target) size. */
export interface ViewSize {
	width: number;
	height: number;
}

/** Camera offsets from the sphere, inside each room. */
export const CAMERA_OFFSET = [ new Vector3( 1.7, 0.35, 1.9 ), new Vector3( - 1.6, 0.4, - 1.7 ) ];
/** Doorway-outline margin (world units) within which the captured texel may be either side. */
const DOOR_MARGIN = 0.15;

/** A mirror ball in the west room's fade: the east probe's weight runs from about 0.2 to 0.8 across it. */
export const BLEND_SPHERE = new Vector3( - 0.5, 1.1, 0.05 );
export const BLEND_RADIUS = 0.3;

/** The camera looking at the mirror sphere deep in `room`. */
export function roomCamera( room: number, size: ViewSize ): PerspectiveCamera {

	const centre = TWO_ROOMS.rooms[ room ].sphere;
	const camera = new PerspectiveCamera( 50, size.width / size.height, 0.05, 50 );
	camera.position.copy( centre ).add( CAMERA_OFFSET[ room ] );
	camera.lookAt( centre );
	camera.updateMatrixWorld();
	return camera;

}

export function blendZoneCamera( size: ViewSize ): PerspectiveCamera {

	const camera = new PerspectiveCamera( 40, size.width / size.height, 0.05, 50 );
	camera.position.set( - 1.6, 1.5, 1.6 );
	camera.lookAt( BLEND_SPHERE );
	camera.updateMatrixWorld();
	return camera;

}

/** The oracle's answer, or null where a local cubemap cannot be right: through the doorway or at its outline. */
function traceLocal( origin: Vector3, direction: Vector3, room: number ) {

	const seen = traceOracle( TWO_ROOMS, room, origin, direction );
	return seen.throughDoor || Math.abs( seen.doorMargin ) < DOOR_MARGIN ? null : seen;

}

/** Judges a render (RGBA, bottom row first) of the mirror sphere deep in `room` against the CPU trace. */
export function judgeTwoRooms( pixels: Uint8Array, camera: PerspectiveCamera, room: number, size: ViewSize ): TwoRoomResult {

	const { width, height } = size;
	const centre = TWO_ROOMS.rooms[ room ].sphere;
	let considered = 0, matched = 0, throughDoor = 0;
	for ( let y = 0; y < height; y ++ ) for ( let x = 0; x < width; x ++ ) {

		const through = new Vector3( ( x + 0.5 ) / width * 2 - 1, ( y + 0.5 ) / height * 2 - 1, 0.5 ).unproject( camera );
		const origin = camera.position.clone();
		const direction = through.sub( origin ).normalize();
		const t = intersectSphere( { origin, direction }, centre, TWO_ROOMS.sphereRadius );
		if ( t === null ) continue;

		const hit = origin.clone().addScaledVector( direction, t );
		const normal = hit.clone().sub( centre ).divideScalar( TWO_ROOMS.sphereRadius );
		if ( Math.abs( direction.dot( normal ) ) < 0.3 ) continue; // silhouette: leave out

		const seen = traceLocal( hit, reflect( direction, normal ), room );
		if ( seen === null ) {

			throughDoor ++;
			continue;

		}

		if ( seen.cell.edge < 0.12 ) continue; // cell edges: leave out

		const k = ( y * width + x ) * 4;
		considered ++;
		if ( classifyColour( pixels[ k ] / 255, pixels[ k + 1 ] / 255, pixels[ k + 2 ] / 255 ) === seen.colour ) matched ++;

	}

	return { considered, matched, fraction: considered ? matched / considered : 0, throughDoor };

}

/** Each pixel on a sphere seen not too obliquely: the world point and the pixel's byte offset. */
export function forEachSpherePixel( camera: PerspectiveCamera, size: ViewSize, visit: ( hit: Vector3, offset: number ) => void,
	centre = BLEND_SPHERE, radius = BLEND_RADIUS ): void {

	const { width, height } = size;
	for ( let y = 0; y < height; y ++ ) for ( let x = 0; x < width; x ++ ) {

		const origin = camera.position.clone();
		const direction = new Vector3( ( x + 0.5 ) / width * 2 - 1, ( y + 0.5 ) / height * 2 - 1, 0.5 ).unproject( camera ).sub( origin )
			.normalize();
		const t = intersectSphere( { origin, direction }, centre, radius );
		if ( t === null ) continue;
		const hit = origin.clone().addScaledVector( direction, t );
		const normal = hit.clone().sub( centre ).divideScalar( radius );
		if ( Math.abs( direction.dot( normal ) ) < 0.3 ) continue;
		visit( hit, ( y * width + x ) * 4 );

	}

}

/**
 * Every sphere pixel of the group's render (`blended`) against the documented mix of the
 * single-probe renders (`alone`, one per probe of `probes`), against the mix of the other blend
 * order (the negative control), and against each probe alone.
 */
export function judgeMix( group: JudgedGroup, probes: readonly unknown[], blended: Uint8Array, alone: Uint8Array[],
	camera: PerspectiveCamera, size: ViewSize, centre: Vector3, radius: number ): MixResult {

	// Slot of each probe in the blend order.
	const slot = probes.map( ( probe ) => group.order.indexOf( probe ) );

	let considered = 0, mixed = 0, maxError = 0, reversedOk = 0, probeContrast = 0;
	const maxErrorAlone = [ 0, 0 ];
	forEachSpherePixel( camera, size, ( hit, k ) => {

		const { shares } = group.sharesAt( hit );
		const weights = probes.map( ( _, i ) => shares[ slot[ i ] ] );
		// The other blend order (west first): west, inside its room, takes everything.
		const reversed = [ Math.min( weights[ 0 ] + weights[ 1 ], 1 ), 0 ];
		if ( weights.every( ( w ) => w > 0.05 && w < 0.95 ) ) mixed ++;
		considered ++;

		let reversedError = 0;
		for ( let c = 0; c < 3; c ++ ) {

			const expected = weights[ 0 ] * alone[ 0 ][ k + c ] + weights[ 1 ] * alone[ 1 ][ k + c ];
			const wrong = reversed[ 0 ] * alone[ 0 ][ k + c ] + reversed[ 1 ] * alone[ 1 ][ k + c ];
			maxError = Math.max( maxError, Math.abs( blended[ k + c ] - expected ) );
			reversedError = Math.max( reversedError, Math.abs( blended[ k + c ] - wrong ) );
			probeContrast = Math.max( probeContrast, Math.abs( alone[ 0 ][ k + c ] - alone[ 1 ][ k + c ] ) );
			for ( const i of [ 0, 1 ] ) maxErrorAlone[ i ] = Math.max( maxErrorAlone[ i ], Math.abs( blended[ k + c ] - alone[ i ][ k + c ] ) );

		}

		if ( reversedError <= 2 ) reversedOk ++;

	}, centre, radius );

	return { considered, mixed, maxError, reversedWithin: considered ? reversedOk / considered : 0, probeContrast, maxErrorAlone };

}
