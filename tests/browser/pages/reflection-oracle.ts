// The reflection oracle: a checker room, an off-centre mirror sphere, a probe baked off-centre.
// Every sphere pixel's expected wall cell comes from a CPU ray trace; the test counts matches.
// A 4×4 supersampled trace of every sphere pixel measures the filtering too (blur and aliasing).
import {
	CubeTexture, DataTexture, HalfFloatType, LinearFilter, LinearSRGBColorSpace, Matrix4, Mesh, MeshBasicMaterial,
	MeshLambertMaterial, MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, MixOperation, PerspectiveCamera, RGBAFormat, Scene, SphereGeometry, Vector3, WebGLCubeRenderTarget, Box3, type Material,
} from 'three';
import { LocalCubemap, applyLocalCubemap, registerLocalCubemapChunks } from 'three-local-cubemap';
import { ShaderChunk } from 'three';
import { cellAt, cellIndex, classifyColour, type CheckerRoomDescription } from '../../oracle/checkerRoom.js';
import { exitBox, intersectSphere, reflect } from '../../oracle/raytrace.js';
import { buildWalls, createOracleRenderer, traceRoom } from './checkerRoomWalls.js';

export type OracleMaterial = 'basic' | 'lambert' | 'phong' | 'standard' | 'physical';

export interface ReflectionVariant {
	material: OracleMaterial;
	/** capture: probe.capture() into a cube render target; cubeTexture: a CubeTexture made from images. */
	source: 'capture' | 'cubeTexture';
	/** false: three.js's plain envMap, the negative control. */
	correction: boolean;
	/** Rotate the room and give the probe a boxMatrix. */
	oriented: boolean;
	/** Standard material only; default 0. */
	roughness?: number;
	/** false: capture into a cube target without mipmaps (the reference the default must match). Default true. */
	mipmaps?: boolean;
	/** Test-injected body of `localCubemapSampleMirror` (a negative control: the implicit-derivative lookup). */
	mirrorLookup?: string;
}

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

/** A mirror of each kind: Lambert and Phong mix the envMap in fully (MixOperation), PBR is a smooth metal. */
function createMirror( kind: OracleMaterial, roughness = 0 ): Material {

	switch ( kind ) {

		case 'basic': return new MeshBasicMaterial( { color: 0xffffff } );
		case 'lambert': return new MeshLambertMaterial( { color: 0xffffff, combine: MixOperation, reflectivity: 1 } );
		case 'phong': return new MeshPhongMaterial( { color: 0xffffff, combine: MixOperation, reflectivity: 1, specular: 0x000000 } );
		case 'standard': return new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness } );
		case 'physical': return new MeshPhysicalMaterial( { color: 0xffffff, metalness: 1, roughness } );

	}

}

/** Replaces the mirror lookup's body for this material's program only (its own cache key). */
function injectMirrorLookup( material: Material, body: string ): void {

	registerLocalCubemapChunks();
	const table = ShaderChunk as unknown as Record<string, string>;
	const name = 'localcubemap_mirror_pars_fragment';
	const original = table[ name ];
	const injected = original.replace( /(vec4 localCubemapSampleMirror\([^)]*\)\s*\{)[\s\S]*?\n\t\}/, `$1\n${body}\n\t}` );
	if ( injected === original ) throw new Error( 'mirror lookup not found in the chunk' );
	material.onBeforeCompile = () => {

		table[ name ] = injected;
		queueMicrotask( () => {

			table[ name ] = original;

		} );

	};
	material.customProgramCacheKey = () => `mirror-injected:${body}`;

}

const renderer = createOracleRenderer( WIDTH, HEIGHT );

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
	const flatTarget = variant.mipmaps === false ? new WebGLCubeRenderTarget( 256, { type: HalfFloatType, generateMipmaps: false, minFilter: LinearFilter } ) : undefined;
	const probe = new LocalCubemap( { position: probeWorld, box, boxMatrix, resolution: 256, texture: cubeTexture ?? flatTarget } );
	if ( variant.source === 'capture' ) probe.capture( renderer, scene );

	const material = createMirror( variant.material, variant.roughness ?? 0 );
	if ( variant.mirrorLookup !== undefined ) injectMirrorLookup( material, variant.mirrorLookup );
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
	let error = 0, silhouetteError = 0, silhouettePixels = 0;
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

		// The supersampled truth of every sphere pixel: 4×4 rays, averaged.
		const expected = [ 0, 0, 0 ];
		for ( let sy = 0; sy < 4; sy ++ ) for ( let sx = 0; sx < 4; sx ++ ) {

			const c = truth( x + ( sx + 0.5 ) / 4, y + ( sy + 0.5 ) / 4 );
			for ( let ch = 0; ch < 3; ch ++ ) expected[ ch ] += c[ ch ] / 16;

		}

		const p = ( y * WIDTH + x ) * 4;
		const pixelError = ( Math.abs( pixels[ p ] - 255 * expected[ 0 ] ) + Math.abs( pixels[ p + 1 ] - 255 * expected[ 1 ] ) + Math.abs( pixels[ p + 2 ] - 255 * expected[ 2 ] ) ) / 3;
		error += pixelError;
		if ( Math.abs( direction.dot( normal ) ) < 0.3 ) {

			silhouetteError += pixelError;
			silhouettePixels ++;
			continue; // silhouette: left out of the cell count

		}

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
	flatTarget?.dispose();

	return {
		considered, matched, fraction: considered ? matched / considered : 0, spherePixels, sharpness: pairs ? contrast / pairs : 0,
		supersampledError: spherePixels ? error / spherePixels : 0, silhouetteError: silhouettePixels ? silhouetteError / silhouettePixels : 0,
	};

};

document.title = 'ready';
