// Combined mode of the WebGPU StereoReflector (WebGL2 backend): a flat mirror in the checker room of
// the reflection oracle, a probe baked of the room (layer 0), a ball on the dynamic layer (1) in
// front of the mirror. Every mirror pixel's answer comes from a CPU trace of the mirrored ray: the
// ball's colour where the ray meets the ball (the planar pass), else the room's cell (the probe's
// corrected lookup). Negative control: the probe off (the room is then missing from the mirror).
import { Color, Layers, LinearSRGBColorSpace, Mesh, NoToneMapping, PerspectiveCamera, PlaneGeometry, Scene, SphereGeometry,
	UnsignedByteType, Vector3 } from 'three';
import { MeshBasicNodeMaterial, RenderTarget, WebGPURenderer } from 'three/webgpu';
import { LocalCubemap, LocalCubemapGroup, StereoReflector } from 'three-local-cubemap/webgpu';
import { CELL_COUNT, cellAt, cellColour, cellIndex } from '../../oracle/checkerRoom.js';
import { exitBox, intersectSphere, reflect } from '../../oracle/raytrace.js';
import { buildWalls } from './checkerRoomWalls.js';
import { oracleProbeBox, oracleRoom } from './reflectionOracleScene.js';

export interface CombinedResult {
	/** Mirror pixels whose mirrored ray meets the ball, and how many show the ball's colour. */
	planarConsidered: number;
	planarMatched: number;
	/** Mirror pixels whose mirrored ray meets the room, and how many show that room cell. */
	staticConsidered: number;
	staticMatched: number;
}

export interface DeviceLossResult {
	/** What three's onDeviceLost received (the package sets no handler: the app's). */
	lostApi: string;
	/**
	 * Largest channel difference (0–255) from the image before the loss: on a new renderer, after the probe's re-bake, and before it (the
	 * control).
	 */
	afterRebake: number;
	withoutRebake: number;
}

declare global {
	interface Window {
		runCombined: ( mode: 'probe' | 'group' | 'off' ) => Promise<CombinedResult>;
		runDeviceLoss: () => Promise<DeviceLossResult>;
	}
}

const WIDTH = 192;
const HEIGHT = 144;
/** The ball's colour: 0.3 from every cell of the palette. */
const BALL_COLOUR: [ number, number, number ] = [ 0.7, 0.3, 0.5 ];
const BALL_RADIUS = 0.35;
const DYNAMIC_LAYER = 1;

function createRenderer(): WebGPURenderer {

	const made = new WebGPURenderer( { forceWebGL: true, antialias: false } );
	made.setPixelRatio( 1 );
	made.setSize( WIDTH, HEIGHT );
	made.outputColorSpace = LinearSRGBColorSpace;
	made.toneMapping = NoToneMapping;
	document.body.appendChild( made.domElement );
	return made;

}

let renderer = createRenderer();
const target = new RenderTarget( WIDTH, HEIGHT, { type: UnsignedByteType } );

const { matrix, room, probeWorld } = oracleRoom( false );
const scene = new Scene();
scene.add( ...buildWalls( room ) );
const { box } = oracleProbeBox( false, matrix );
const probe = new LocalCubemap( { position: probeWorld, box, resolution: 64 } );
const group = new LocalCubemapGroup( [ probe ] );

// The mirror: 2.4 × 1.6 in the room's z = -1.5 plane, facing +z.
const mirrorCentre = new Vector3( 0.1, 0, - 1.5 ).applyMatrix4( matrix );
const mirrorSize = { x: 2.4, y: 1.6 };
const mirror = new StereoReflector( new PlaneGeometry( mirrorSize.x, mirrorSize.y ), { tint: 0xffffff, resolutionScale: 1 } );
mirror.position.copy( mirrorCentre );
scene.add( mirror );
const ballCentre = new Vector3( 0.35, - 0.25, - 0.7 ).applyMatrix4( matrix );
const ball = new Mesh( new SphereGeometry( BALL_RADIUS, 48, 24 ), new MeshBasicNodeMaterial( { color: new Color( ...BALL_COLOUR ) } ) );
ball.position.copy( ballCentre );
ball.layers.set( DYNAMIC_LAYER );
scene.add( ball );

const camera = new PerspectiveCamera( 55, WIDTH / HEIGHT, 0.05, 50 );
camera.position.copy( new Vector3( - 0.4, 0.35, 1.5 ).applyMatrix4( matrix ) );
camera.lookAt( mirrorCentre );
camera.layers.enable( DYNAMIC_LAYER );
camera.updateMatrixWorld();

await renderer.init();
mirror.visible = false;
probe.capture( renderer, scene ); // layer 0: the room, not the ball
mirror.visible = true;
const dynamicLayers = new Layers();
dynamicLayers.set( DYNAMIC_LAYER );
mirror.reflectionLayers = dynamicLayers;

const inverse = matrix.clone().invert();

/** The nearest of the palette and the ball's colour: a cell index, or CELL_COUNT for the ball. */
function classify( r: number, g: number, b: number ): number {

	let best = - 1, bestDistance = Infinity;
	for ( let index = 0; index <= CELL_COUNT; index ++ ) {

		const [ cr, cg, cb ] = index === CELL_COUNT ? BALL_COLOUR : cellColour( index );
		const d = ( r - cr ) ** 2 + ( g - cg ) ** 2 + ( b - cb ) ** 2;
		if ( d < bestDistance ) {

			bestDistance = d;
			best = index;

		}

	}

	return best;

}

async function snapshot(): Promise<Uint8Array> {

	renderer.setRenderTarget( target );
	renderer.render( scene, camera );
	renderer.setRenderTarget( null );
	return new Uint8Array( await renderer.readRenderTargetPixelsAsync( target, 0, 0, WIDTH, HEIGHT ) as Uint8Array );

}

window.runCombined = async ( mode ) => {

	mirror.probe = mode === 'probe' ? probe : mode === 'group' ? group : null;
	const pixels = await snapshot();

	let planarConsidered = 0, planarMatched = 0, staticConsidered = 0, staticMatched = 0;
	const normal = new Vector3( 0, 0, 1 );
	for ( let y = 0; y < HEIGHT; y ++ ) for ( let x = 0; x < WIDTH; x ++ ) {

		const origin = camera.position.clone();
		const direction = new Vector3( ( x + 0.5 ) / WIDTH * 2 - 1, ( y + 0.5 ) / HEIGHT * 2 - 1, 0.5 ).unproject( camera ).sub( origin )
			.normalize();
		const t = ( mirrorCentre.z - origin.z ) / direction.z;
		if ( ! ( t > 0 ) ) continue;
		const hit = origin.clone().addScaledVector( direction, t );
		// On the mirror, away from its rim; the ball not in front of it.
		if ( Math.abs( hit.x - mirrorCentre.x ) > mirrorSize.x / 2 - 0.05
			|| Math.abs( hit.y - mirrorCentre.y ) > mirrorSize.y / 2 - 0.05 ) continue;
		const direct = intersectSphere( { origin, direction }, ballCentre, BALL_RADIUS + 0.05 );
		if ( direct !== null && direct < t ) continue;

		const mirrored = reflect( direction, normal );
		// The ray's closest approach to the ball: its rim (±0.03) is left out.
		const toBall = ballCentre.clone().sub( hit );
		const along = toBall.dot( mirrored );
		const miss = along > 0 ? toBall.addScaledVector( mirrored, - along ).length() : Infinity;
		const k = ( y * WIDTH + x ) * 4;
		const seen = classify( pixels[ k ] / 255, pixels[ k + 1 ] / 255, pixels[ k + 2 ] / 255 );
		if ( Math.abs( miss - BALL_RADIUS ) < 0.03 ) continue;
		if ( miss < BALL_RADIUS ) {

			planarConsidered ++;
			if ( seen === CELL_COUNT ) planarMatched ++;

			continue;

		}

		const local = hit.clone().applyMatrix4( inverse );
		const localDirection = mirrored.clone().transformDirection( inverse );
		const exit = exitBox( { origin: local, direction: localDirection }, room.min, room.max );
		const cell = cellAt( room, local.addScaledVector( localDirection, exit ) );
		if ( cell.edge < 0.12 ) continue;
		staticConsidered ++;
		if ( seen === cellIndex( cell ) ) staticMatched ++;

	}

	return { planarConsidered, planarMatched, staticConsidered, staticMatched };

};

function maxDifference( a: Uint8Array, b: Uint8Array ): number {

	let max = 0;
	for ( let k = 0; k < a.length; k ++ ) if ( k % 4 !== 3 ) max = Math.max( max, Math.abs( a[ k ] - b[ k ] ) );
	return max;

}

/**
 * A lost device on the WebGL2 backend: three r187 calls renderer.onDeviceLost (whose default marks
 * the renderer lost: it never draws again; it does not handle webglcontextrestored; the handler
 * here replaces it, to keep the console clean), so the way back is a new renderer and a re-bake
 * of the probe on it (probe.capture( newRenderer, scene )). Before the re-bake (the control) the
 * new renderer has no texels of the cubemap: the room is missing from the mirror.
 */
window.runDeviceLoss = async () => {

	mirror.probe = probe;
	const before = await snapshot();
	let lostApi = '';
	renderer.onDeviceLost = ( info: { api: string } ) => {

		lostApi = info.api;

	};

	const lost = new Promise( ( resolve ) => renderer.domElement.addEventListener( 'webglcontextlost', resolve, { once: true } ) );
	const gl = ( renderer.backend as unknown as { gl: WebGL2RenderingContext } ).gl;
	gl.getExtension( 'WEBGL_lose_context' )!.loseContext();
	await lost;

	renderer.domElement.remove();
	renderer = createRenderer();
	await renderer.init();
	const withoutRebake = maxDifference( await snapshot(), before );
	mirror.visible = false;
	probe.capture( renderer, scene );
	mirror.visible = true;
	const afterRebake = maxDifference( await snapshot(), before );
	return { lostApi, afterRebake, withoutRebake };

};

document.title = 'ready';
