// The reflection oracle's scene and its judge, shared by the WebGL page (reflection-oracle.ts) and
// the WebGPU one (webgpu-reflection-oracle.ts): a checker room, an off-centre mirror sphere, a
// probe baked off-centre. Every sphere pixel's expected wall cell comes from a CPU ray trace; a
// 4×4 supersampled trace of every sphere pixel measures the filtering too (blur and aliasing).
import { Box3, CubeTexture, DataTexture, LinearSRGBColorSpace, Matrix4, PerspectiveCamera, RGBAFormat, Vector3 } from 'three';
import { cellAt, cellIndex, classifyColour, type CheckerRoomDescription } from '../../oracle/checkerRoom.js';
import { exitBox, intersectSphere, reflect } from '../../oracle/raytrace.js';
import { traceRoom } from './checkerRoomWalls.js';

export interface OracleResult {
	considered: number;
	matched: number;
	fraction: number;
	spherePixels: number;
	/** Mean colour difference between horizontal neighbours on the sphere: how sharp the reflection is. */
	sharpness: number;
	/** Mean |rendered − 4×4 supersampled trace| over every sphere pixel and channel, in 1/255. */
	supersampledError: number;
	/** The same over the silhouette band (|cos| < 0.3), where a mirror minifies the room most. */
	silhouetteError: number;
}

export const WIDTH = 320;
export const HEIGHT = 240;

export const LOCAL_MIN = new Vector3( - 2.1, - 1.3, - 1.9 );
export const LOCAL_MAX = new Vector3( 2.3, 1.4, 2.0 );
export const PROBE_LOCAL = new Vector3( 0.6, - 0.35, 0.5 );
export const SPHERE_LOCAL = new Vector3( - 0.9, - 0.2, - 0.5 );
export const SPHERE_RADIUS = 0.75;
export const CAMERA_LOCAL = new Vector3( 1.7, 0.45, 1.65 );

export function roomMatrix( oriented: boolean ): Matrix4 {

	const m = oriented ? new Matrix4().makeRotationY( 0.45 ).multiply( new Matrix4().makeRotationX( 0.12 ) ) : new Matrix4();
	return m.setPosition( 1.3, 0.9, - 0.6 );

}

/**
 * A CubeTexture as a loader would give it, painted by the CPU. WebGL's cube-face table gives the
 * GL direction of each texel; three.js samples a non-render-target CubeTexture with x mirrored,
 * so the world direction is (-gx, gy, gz).
 */
export function paintCubeTexture( room: CheckerRoomDescription, probeWorld: Vector3, size: number ): CubeTexture {

	const faces: DataTexture[] = [];
	for ( let face = 0; face < 6; face ++ ) {

		const data = new Uint8Array( size * size * 4 );
		for ( let row = 0; row < size; row ++ ) for ( let col = 0; col < size; col ++ ) {

			const sc = 2 * ( col + 0.5 ) / size - 1;
			const tc = 2 * ( row + 0.5 ) / size - 1;
			const g = [
				[ 1, - tc, - sc ], [ - 1, - tc, sc ], [ sc, 1, tc ], [ sc, - 1, - tc ], [ sc, - tc, 1 ], [ - sc, - tc, - 1 ],
			][ face ];
			const colour = traceRoom( room, probeWorld, new Vector3( - g[ 0 ], g[ 1 ], g[ 2 ] ).normalize() );
			const k = ( row * size + col ) * 4;
			data[ k ] = Math.round( colour[ 0 ] * 255 );
			data[ k + 1 ] = Math.round( colour[ 1 ] * 255 );
			data[ k + 2 ] = Math.round( colour[ 2 ] * 255 );
			data[ k + 3 ] = 255;

		}

		const texture = new DataTexture( data, size, size, RGBAFormat );
		texture.needsUpdate = true;
		faces.push( texture );

	}

	const cube = new CubeTexture( faces as unknown as HTMLImageElement[] );
	cube.colorSpace = LinearSRGBColorSpace;
	cube.generateMipmaps = false;
	cube.needsUpdate = true;
	return cube;

}

/** The room of a variant: its matrix, description, and the probe's and the sphere's world positions. */
export function oracleRoom( oriented: boolean ): {
	matrix: Matrix4; room: CheckerRoomDescription; probeWorld: Vector3; sphereWorld: Vector3;
} {

	const matrix = roomMatrix( oriented );
	return { matrix, room: { min: LOCAL_MIN, max: LOCAL_MAX, matrix }, probeWorld: PROBE_LOCAL.clone().applyMatrix4( matrix ),
		sphereWorld: SPHERE_LOCAL.clone().applyMatrix4( matrix ) };

}

/** The probe's box: an axis-aligned room as a world box, the rotated one as a box-space box plus its matrix. */
export function oracleProbeBox( oriented: boolean, matrix: Matrix4 ): { box: Box3; boxMatrix: Matrix4 | undefined } {

	const box = new Box3( LOCAL_MIN.clone(), LOCAL_MAX.clone() );
	return oriented ? { box, boxMatrix: matrix } : { box: box.applyMatrix4( matrix ), boxMatrix: undefined };

}

/** The camera every variant looks through. */
export function oracleCamera( matrix: Matrix4, sphereWorld: Vector3 ): PerspectiveCamera {

	const camera = new PerspectiveCamera( 50, WIDTH / HEIGHT, 0.05, 50 );
	camera.position.copy( CAMERA_LOCAL ).applyMatrix4( matrix );
	camera.up.set( 0, 1, 0 ).transformDirection( matrix );
	camera.lookAt( sphereWorld );
	camera.updateMatrixWorld();
	return camera;

}

/** What the CPU trace says of one pixel; the same for every variant rendered from one camera in one room. */
interface TracedPixel {
	/** The 4×4 supersampled truth, linear 0–1 per channel. */
	expected: [ number, number, number ];
	/** Grazing view: its error counts as silhouette, and it is left out of the cell count. */
	silhouette: boolean;
	/** The checker cell the centre ray's reflection lands in, or -1 on a cell edge (left out). */
	cell: number;
}

/** The trace of every pixel (null off the sphere), cached per camera and room: the variants only differ in the render. */
const traces = new Map<string, Array<TracedPixel | null>>();

function tracePixels( camera: PerspectiveCamera, room: CheckerRoomDescription ): Array<TracedPixel | null> {

	const key = [ ...camera.matrixWorld.elements, ...camera.projectionMatrix.elements, ...room.matrix.elements ].join( ',' );
	const cached = traces.get( key );
	if ( cached !== undefined ) return cached;

	const matrix = room.matrix;
	const inverse = matrix.clone().invert();
	const sphereLocal = SPHERE_LOCAL;
	const cameraLocal = camera.position.clone().applyMatrix4( inverse );
	const truth = ( px: number, py: number ): [ number, number, number ] => {

		const through = new Vector3( px / WIDTH * 2 - 1, py / HEIGHT * 2 - 1, 0.5 ).unproject( camera ).applyMatrix4( inverse );
		const direction = through.sub( cameraLocal ).normalize();
		const hit = intersectSphere( { origin: cameraLocal, direction }, SPHERE_LOCAL, SPHERE_RADIUS );
		if ( hit === null ) return traceRoom( { ...room, matrix: new Matrix4() }, cameraLocal, direction );
		const point = cameraLocal.clone().addScaledVector( direction, hit );
		const normal = point.clone().sub( SPHERE_LOCAL ).divideScalar( SPHERE_RADIUS );
		return traceRoom( { ...room, matrix: new Matrix4() }, point, reflect( direction, normal ) );

	};

	const pixels: Array<TracedPixel | null> = [];
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

		const ndc = new Vector3( ( x + 0.5 ) / WIDTH * 2 - 1, ( y + 0.5 ) / HEIGHT * 2 - 1, 0.5 );
		const through = ndc.unproject( camera );
		const origin = camera.position.clone().applyMatrix4( inverse );
		const direction = through.applyMatrix4( inverse ).sub( origin ).normalize();
		const t = intersectSphere( { origin, direction }, sphereLocal, SPHERE_RADIUS );
		if ( t === null ) {

			pixels.push( null );
			continue;

		}

		const hit = origin.clone().addScaledVector( direction, t );
		const normal = hit.clone().sub( sphereLocal ).divideScalar( SPHERE_RADIUS );

		// The supersampled truth of every sphere pixel: 4×4 rays, averaged.
		const expected: [ number, number, number ] = [ 0, 0, 0 ];
		for ( let sy = 0; sy < 4; sy ++ ) for ( let sx = 0; sx < 4; sx ++ ) {

			const c = truth( x + ( sx + 0.5 ) / 4, y + ( sy + 0.5 ) / 4 );
			for ( let ch = 0; ch < 3; ch ++ ) expected[ ch ] += c[ ch ] / 16;

		}

		const silhouette = Math.abs( direction.dot( normal ) ) < 0.3;
		const reflected = reflect( direction, normal );
		const exit = exitBox( { origin: hit, direction: reflected }, LOCAL_MIN, LOCAL_MAX );
		const cell = cellAt( room, hit.clone().addScaledVector( reflected, exit ) );
		pixels.push( { expected, silhouette, cell: cell.edge < 0.12 ? - 1 : cellIndex( cell ) } );

	}

	traces.set( key, pixels );
	return pixels;

}

/** Judges a rendered image (RGBA8, bottom row first, as gl.readPixels gives it) against the CPU trace. */
export function scoreReflection( pixels: Uint8Array, camera: PerspectiveCamera, room: CheckerRoomDescription ): OracleResult {

	const traced = tracePixels( camera, room );
	let considered = 0, matched = 0, spherePixels = 0, contrast = 0, pairs = 0;
	let error = 0, silhouetteError = 0, silhouettePixels = 0;

	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

		const pixel = traced[ y * WIDTH + x ];
		if ( pixel === null ) continue;
		const k = ( y * WIDTH + x ) * 4;
		if ( x > 0 && traced[ y * WIDTH + x - 1 ] !== null ) {

			contrast += Math.abs( pixels[ k ] - pixels[ k - 4 ] ) + Math.abs( pixels[ k + 1 ] - pixels[ k - 3 ] )
				+ Math.abs( pixels[ k + 2 ] - pixels[ k - 2 ] );
			pairs ++;

		}

		spherePixels ++;
		const { expected } = pixel;
		const pixelError = ( Math.abs( pixels[ k ] - 255 * expected[ 0 ] ) + Math.abs( pixels[ k + 1 ] - 255 * expected[ 1 ] )
			+ Math.abs( pixels[ k + 2 ] - 255 * expected[ 2 ] ) ) / 3;
		error += pixelError;
		if ( pixel.silhouette ) {

			silhouetteError += pixelError;
			silhouettePixels ++;
			continue; // silhouette: left out of the cell count

		}

		if ( pixel.cell < 0 ) continue; // cell edges: leave out

		considered ++;
		if ( classifyColour( pixels[ k ] / 255, pixels[ k + 1 ] / 255, pixels[ k + 2 ] / 255 ) === pixel.cell ) matched ++;

	}

	return {
		considered, matched, fraction: considered ? matched / considered : 0, spherePixels, sharpness: pairs ? contrast / pairs : 0,
		supersampledError: spherePixels ? error / spherePixels : 0, silhouetteError: silhouettePixels ? silhouetteError / silhouettePixels : 0,
	};

}
