// The reflection oracle: a checker room, an off-centre mirror sphere, a probe baked off-centre.
// Every sphere pixel's expected wall cell comes from a CPU ray trace; the test counts matches.
import {
	BufferGeometry, CubeTexture, DataTexture, DoubleSide, Float32BufferAttribute, LinearSRGBColorSpace, Matrix4, Mesh,
	MeshBasicMaterial, MeshStandardMaterial, NoToneMapping, PerspectiveCamera, RGBAFormat, Scene, SphereGeometry, Vector3,
	WebGLRenderer, Box3, type Material,
} from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';
import { CELLS, cellAt, cellColour, cellIndex, classifyColour, wallAxes, type CheckerRoomDescription } from '../../oracle/checkerRoom.js';
import { exitBox, intersectSphere, reflect } from '../../oracle/raytrace.js';

export interface ReflectionVariant {
	material: 'basic' | 'standard';
	/** capture: probe.capture() into a cube render target; cubeTexture: a CubeTexture made from images. */
	source: 'capture' | 'cubeTexture';
	/** false: three.js's plain envMap, the negative control. */
	correction: boolean;
	/** Rotate the room and give the probe a boxMatrix. */
	oriented: boolean;
	/** Standard material only; default 0. */
	roughness?: number;
}

export interface OracleResult {
	considered: number;
	matched: number;
	fraction: number;
	spherePixels: number;
	/** Mean colour difference between horizontal neighbours on the sphere: how sharp the reflection is. */
	sharpness: number;
}

declare global {
	interface Window { runReflectionOracle: ( variant: ReflectionVariant ) => Promise<OracleResult> }
}

const WIDTH = 320;
const HEIGHT = 240;

const LOCAL_MIN = new Vector3( - 2.1, - 1.3, - 1.9 );
const LOCAL_MAX = new Vector3( 2.3, 1.4, 2.0 );
const PROBE_LOCAL = new Vector3( 0.6, - 0.35, 0.5 );
const SPHERE_LOCAL = new Vector3( - 0.9, - 0.2, - 0.5 );
const SPHERE_RADIUS = 0.75;
const CAMERA_LOCAL = new Vector3( 1.7, 0.45, 1.65 );

function roomMatrix( oriented: boolean ): Matrix4 {

	const m = oriented ? new Matrix4().makeRotationY( 0.45 ).multiply( new Matrix4().makeRotationX( 0.12 ) ) : new Matrix4();
	return m.setPosition( 1.3, 0.9, - 0.6 );

}

/** Six walls of CELLS×CELLS flat-coloured quads, in box space. */
function buildWalls( room: CheckerRoomDescription ): Mesh[] {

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
function traceRoom( room: CheckerRoomDescription, worldOrigin: Vector3, worldDirection: Vector3 ): [ number, number, number ] {

	const inverse = room.matrix.clone().invert();
	const origin = worldOrigin.clone().applyMatrix4( inverse );
	const direction = worldDirection.clone().transformDirection( inverse );
	const t = exitBox( { origin, direction }, room.min, room.max );
	return cellColour( cellIndex( cellAt( room, origin.addScaledVector( direction, t ) ) ) );

}

/**
 * A CubeTexture as a loader would give it, painted by the CPU. WebGL's cube-face table gives the
 * GL direction of each texel; three.js samples a non-render-target CubeTexture with x mirrored,
 * so the world direction is (-gx, gy, gz).
 */
function paintCubeTexture( room: CheckerRoomDescription, probeWorld: Vector3, size: number ): CubeTexture {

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

const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
renderer.setPixelRatio( 1 );
renderer.setSize( WIDTH, HEIGHT );
renderer.outputColorSpace = LinearSRGBColorSpace;
renderer.toneMapping = NoToneMapping;
document.body.appendChild( renderer.domElement );

window.runReflectionOracle = async ( variant: ReflectionVariant ): Promise<OracleResult> => {

	const matrix = roomMatrix( variant.oriented );
	const room: CheckerRoomDescription = { min: LOCAL_MIN, max: LOCAL_MAX, matrix };
	const probeWorld = PROBE_LOCAL.clone().applyMatrix4( matrix );
	const sphereWorld = SPHERE_LOCAL.clone().applyMatrix4( matrix );

	const scene = new Scene();
	const walls = buildWalls( room );
	scene.add( ...walls );

	// An axis-aligned room is given as a world box; the rotated one as a box-space box plus its matrix.
	const box = variant.oriented ? new Box3( LOCAL_MIN.clone(), LOCAL_MAX.clone() ) : new Box3( LOCAL_MIN.clone(), LOCAL_MAX.clone() ).applyMatrix4( matrix );
	const boxMatrix = variant.oriented ? matrix : undefined;
	const cubeTexture = variant.source === 'cubeTexture' ? paintCubeTexture( room, probeWorld, 128 ) : undefined;
	const probe = new LocalCubemap( { position: probeWorld, box, boxMatrix, resolution: 256, texture: cubeTexture } );
	if ( variant.source === 'capture' ) probe.capture( renderer, scene );

	const material: Material = variant.material === 'basic'
		? new MeshBasicMaterial( { color: 0xffffff } )
		: new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness: variant.roughness ?? 0 } );
	if ( variant.correction ) applyLocalCubemap( material, probe );
	else ( material as MeshBasicMaterial ).envMap = probe.envMapFor( material );

	const sphere = new Mesh( new SphereGeometry( SPHERE_RADIUS, 128, 64 ), material );
	sphere.position.copy( sphereWorld );
	scene.add( sphere );

	const camera = new PerspectiveCamera( 50, WIDTH / HEIGHT, 0.05, 50 );
	camera.position.copy( CAMERA_LOCAL ).applyMatrix4( matrix );
	camera.up.set( 0, 1, 0 ).transformDirection( matrix );
	camera.lookAt( sphereWorld );
	camera.updateMatrixWorld();

	renderer.render( scene, camera );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );

	const inverse = matrix.clone().invert();
	const sphereLocal = SPHERE_LOCAL;
	let considered = 0, matched = 0, spherePixels = 0, contrast = 0, pairs = 0;
	let previousOnSphere = false;
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

		const ndc = new Vector3( ( x + 0.5 ) / WIDTH * 2 - 1, ( y + 0.5 ) / HEIGHT * 2 - 1, 0.5 );
		const through = ndc.unproject( camera );
		const origin = camera.position.clone().applyMatrix4( inverse );
		const direction = through.applyMatrix4( inverse ).sub( origin ).normalize();
		const t = intersectSphere( { origin, direction }, sphereLocal, SPHERE_RADIUS );
		const onSphere = t !== null;
		if ( onSphere && previousOnSphere && x > 0 ) {

			const k = ( y * WIDTH + x ) * 4;
			contrast += Math.abs( pixels[ k ] - pixels[ k - 4 ] ) + Math.abs( pixels[ k + 1 ] - pixels[ k - 3 ] ) + Math.abs( pixels[ k + 2 ] - pixels[ k - 2 ] );
			pairs ++;

		}

		previousOnSphere = onSphere;
		if ( t === null ) continue;
		spherePixels ++;

		const hit = origin.clone().addScaledVector( direction, t );
		const normal = hit.clone().sub( sphereLocal ).divideScalar( SPHERE_RADIUS );
		if ( Math.abs( direction.dot( normal ) ) < 0.3 ) continue; // silhouette: leave out

		const reflected = reflect( direction, normal );
		const exit = exitBox( { origin: hit, direction: reflected }, LOCAL_MIN, LOCAL_MAX );
		const cell = cellAt( room, hit.clone().addScaledVector( reflected, exit ) );
		if ( cell.edge < 0.12 ) continue; // cell edges: leave out

		const k = ( y * WIDTH + x ) * 4;
		considered ++;
		if ( classifyColour( pixels[ k ] / 255, pixels[ k + 1 ] / 255, pixels[ k + 2 ] / 255 ) === cellIndex( cell ) ) matched ++;

	}

	// Leave nothing behind for the next variant.
	for ( const wall of walls ) {

		wall.geometry.dispose();
		( wall.material as Material ).dispose();

	}

	sphere.geometry.dispose();
	material.dispose();
	probe.dispose();
	cubeTexture?.dispose();

	return { considered, matched, fraction: considered ? matched / considered : 0, spherePixels, sharpness: pairs ? contrast / pairs : 0 };

};

document.title = 'ready';
