// The two-room oracle: two checker rooms joined by a doorway, a probe baked in each, a mirror
// sphere deep inside one room. Every sphere pixel's expected wall cell comes from a CPU ray trace
// of both rooms (tests/oracle/twoRooms.ts); the test counts matches. Also: the blend zone (every
// pixel the documented mix of the single-probe renders) and the doorway crossing (no seam).
import {
	CubeTexture, DataTexture, LinearSRGBColorSpace, Mesh, RGBAFormat, MeshBasicMaterial, MeshStandardMaterial, NoToneMapping,
	PerspectiveCamera, Scene, SphereGeometry, Vector3,
	WebGLRenderer, WebGLRenderTarget, Box3, type Material,
} from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap, influenceWeight, type LocalCubemapMaterial } from 'three-local-cubemap';
import { intersectSphere } from '../../oracle/raytrace.js';
import { TWO_ROOMS } from '../../oracle/twoRooms.js';
import { buildTwoRoomWalls } from './twoRoomWalls.js';
import {
	BLEND_RADIUS, BLEND_SPHERE, blendZoneCamera as sharedBlendZoneCamera, forEachSpherePixel as sharedForEachSpherePixel, judgeMix,
	judgeTwoRooms,
	roomCamera, type BlendZoneResult, type MixResult, type TwoRoomResult,
} from './twoRoomsScene.js';

export type { BlendZoneResult, MixResult, TwoRoomResult } from './twoRoomsScene.js';

export interface TwoRoomVariant {
	/** The room the mirror sphere (and the camera) is in. */
	room: number;
	/** own: that room's probe alone; other: the other room's probe alone (the negative control); group: both, blended. */
	binding: 'own' | 'other' | 'group';
}

declare global {
	interface Window { runTwoRooms: ( variant: TwoRoomVariant ) => Promise<TwoRoomResult> }
}

const WIDTH = 320;
const HEIGHT = 240;
const SIZE = { width: WIDTH, height: HEIGHT };

const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
renderer.setPixelRatio( 1 );
renderer.setSize( WIDTH, HEIGHT );
renderer.outputColorSpace = LinearSRGBColorSpace;
renderer.toneMapping = NoToneMapping;
document.body.appendChild( renderer.domElement );

interface World {
	scene: Scene;
	/** One probe per room, with the oracle's influence and blend distance. */
	probes: LocalCubemap[];
	group: LocalCubemapGroup;
	/** The same cubemaps with hard edges at the rooms' walls (influence = box, blendDistance 0): the seam's negative control. */
	hardGroup: LocalCubemapGroup;
}

/** The rooms and their captured probes, made once per page: captures are slow on a CPU rasterizer. */
let cached: World | null = null;

function world(): World {

	if ( cached ) return cached;
	const scene = new Scene();
	scene.add( ...buildTwoRoomWalls( TWO_ROOMS ) );
	const probes = TWO_ROOMS.rooms.map( ( room ) => new LocalCubemap( {
		position: room.probe, box: new Box3( room.min.clone(), room.max.clone() ), resolution: 256,
		influence: new Box3( room.influenceMin.clone(), room.influenceMax.clone() ), blendDistance: room.blendDistance,
	} ) );
	const group = new LocalCubemapGroup( probes ).capture( renderer, scene );
	const hard = TWO_ROOMS.rooms.map( ( room, i ) => new LocalCubemap( {
		position: room.probe, box: new Box3( room.min.clone(), room.max.clone() ), texture: probes[ i ].texture,
	} ) );
	return cached = { scene, probes, group, hardGroup: new LocalCubemapGroup( hard ) };

}

function readPixels(): Uint8Array {

	const gl = renderer.getContext();
	const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	return pixels;

}

function mirrorMaterial( kind: 'basic' | 'standard' ): LocalCubemapMaterial {

	return kind === 'basic' ? new MeshBasicMaterial( { color: 0xffffff } )
		: new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness: 0 } );

}

window.runTwoRooms = async ( variant: TwoRoomVariant ): Promise<TwoRoomResult> => {

	const { scene, probes, group } = world();
	const room = TWO_ROOMS.rooms[ variant.room ];
	const material = new MeshBasicMaterial( { color: 0xffffff } );
	if ( variant.binding === 'group' ) applyLocalCubemap( material, group );
	else applyLocalCubemap( material, probes[ variant.binding === 'own' ? variant.room : 1 - variant.room ] );
	const sphere = new Mesh( new SphereGeometry( TWO_ROOMS.sphereRadius, 128, 64 ), material );
	sphere.position.copy( room.sphere );
	scene.add( sphere );

	const camera = roomCamera( variant.room, SIZE );
	renderer.render( scene, camera );
	const result = judgeTwoRooms( readPixels(), camera, variant.room, SIZE );

	scene.remove( sphere );
	sphere.geometry.dispose();
	material.dispose();
	return result;

};

/** What the sphere shows: its reflections (a mirror), or refraction only (glass, one interface, no reflections). */
export type GroupEffect = 'reflection' | 'refraction';

const REFRACTION = { ior: 1.5, thickness: 0 };

declare global {
	interface Window {
		runBlendZone: ( material: 'basic' | 'standard', effect?: GroupEffect ) => Promise<BlendZoneResult>;
		/** A sphere deep inside a room (where the group gives that room's probe everything), compared with the mix and with each probe alone. */
		runGroupDeep: ( material: 'basic' | 'standard', effect: GroupEffect, room: number ) => Promise<MixResult>;
		runSeam: () => Promise<SeamResult>;
		runFallback: ( material: 'basic' | 'standard' ) => Promise<FallbackResult>;
	}
}


/** The mirror sphere in the blend zone drawn with `material` (disposed after). */
function renderBlendSphere( scene: Scene, camera: PerspectiveCamera, material: Material, centre = BLEND_SPHERE,
	radius = BLEND_RADIUS ): Uint8Array {

	const sphere = new Mesh( new SphereGeometry( radius, 128, 64 ), material );
	sphere.position.copy( centre );
	scene.add( sphere );
	renderer.render( scene, camera );
	const pixels = readPixels();
	scene.remove( sphere );
	sphere.geometry.dispose();
	material.dispose();
	return pixels;

}

/** Each pixel on the blend sphere seen not too obliquely: the world point and the pixel's byte offset. */
function forEachSpherePixel( camera: PerspectiveCamera, visit: ( hit: Vector3, offset: number ) => void, centre = BLEND_SPHERE,
	radius = BLEND_RADIUS ): void {

	sharedForEachSpherePixel( camera, SIZE, visit, centre, radius );

}

function blendZoneCamera(): PerspectiveCamera {

	return sharedBlendZoneCamera( SIZE );

}

window.runBlendZone = async ( kind: 'basic' | 'standard',
	effect: GroupEffect = 'reflection' ): Promise<BlendZoneResult> => compareMix( kind, effect, blendZoneCamera(), BLEND_SPHERE,
	BLEND_RADIUS );

window.runGroupDeep = async ( kind: 'basic' | 'standard', effect: GroupEffect, room: number ): Promise<MixResult> => {

	return compareMix( kind, effect, roomCamera( room, SIZE ), TWO_ROOMS.rooms[ room ].sphere, TWO_ROOMS.sphereRadius );

};

/** Every sphere pixel of the group's render against the documented mix of the single-probe renders (and against each alone). */
function compareMix( kind: 'basic' | 'standard', effect: GroupEffect, camera: PerspectiveCamera, centre: Vector3,
	radius: number ): MixResult {

	const { scene, probes, group } = world();
	const options = effect === 'refraction' ? { reflections: false, refraction: REFRACTION } : {};
	const renderWith = ( source: LocalCubemap | LocalCubemapGroup ) => renderBlendSphere( scene, camera,
		applyLocalCubemap( mirrorMaterial( kind ), source, options ), centre, radius );

	const blended = renderWith( group );
	const alone = probes.map( ( probe ) => renderWith( probe ) );
	return judgeMix( group, probes, blended, alone, camera, SIZE, centre, radius );

}

/** What the seam run renders at every step: the group, its hard-edged twin, and each probe alone. */
const SEAM_VARIANTS = [ 'group', 'hard', 'west', 'east' ] as const;
export type SeamVariant = typeof SEAM_VARIANTS[ number ];

export interface SeamResult {
	/** The ball's centre x after each step. */
	x: number[];
	/** Part of the ball (before or after the step) lies in the fade zone, -blendDistance ≤ x ≤ 0. */
	inZone: boolean[];
	/** Per variant and step: the largest mean change (0–255, largest channel) over any BLOCK×BLOCK patch wholly on the ball. */
	patch: Record<SeamVariant, number[]>;
	/** Per step, group and hard: the same patch measure of the change that neither probe alone shows, max( 0, |Δ| − max_i |Δ_i| ). */
	excess: { group: number[]; hard: number[] };
	/** Ball pixels measured (the rim left out). */
	pixels: number;
	/** The step (world units along x) and the fade's width: a share moves by at most step / blendDistance per step. */
	step: number;
	blendDistance: number;
}

/** The path: from x = -1.5 (the ball wholly in the west room, short of the fade) to x = 0.5 (wholly in the east room). */
const SEAM_START = - 1.5;
const SEAM_STEP = 0.02;
const SEAM_STEPS = 100;
/** The seam run's image (a render target: smaller than the page's canvas, for speed). */
const SEAM_WIDTH = 160;
const SEAM_HEIGHT = 120;
/** The patch of the seam measure, in pixels. */
const BLOCK = 4;

/**
 * A mirror ball moves along x from the west room through the doorway into the east room in
 * small steps, through the fade zone (the east probe's share rises from 0 at x = -blendDistance
 * to 1 at the doorway plane x = 0). The camera moves with the ball, so every pixel of the ball is
 * the same point of its surface seen from the same side: its reflected ray is fixed, and only
 * the parallax correction (the ray's origin moves by the step) and the blend change it. At every
 * step the ball is drawn with the group, with its hard-edged twin (influence = box, blendDistance
 * 0: the negative control, a seam at x = 0), and with each probe alone: what the image does at
 * the same steps with no blend at all, the doorway's own parallax included (fragments next to a
 * box face whose reflection leaves through it sweep the captured doorway edge at the ball's
 * speed, probe alone or blended). Per step: how much each image changed.
 */
window.runSeam = async (): Promise<SeamResult> => {

	const { scene, probes, group, hardGroup } = world();
	const camera = new PerspectiveCamera( 60, SEAM_WIDTH / SEAM_HEIGHT, 0.05, 50 );
	// From the east side, looking back west through the doorway: the ball's middle reflects the
	// east room's far wall (rays along +x), which the east probe corrects inside and outside its box.
	const offset = new Vector3( 1.0, 0.25, 0.35 );
	const radius = 0.3;
	const sources = { group, hard: hardGroup, west: probes[ 0 ], east: probes[ 1 ] };
	const materials = SEAM_VARIANTS.map( ( v ) => applyLocalCubemap( new MeshBasicMaterial( { color: 0xffffff } ), sources[ v ] ) );
	const sphere = new Mesh( new SphereGeometry( radius, 96, 48 ), materials[ 0 ] );
	scene.add( sphere );
	const target = new WebGLRenderTarget( SEAM_WIDTH, SEAM_HEIGHT );
	const count = SEAM_WIDTH * SEAM_HEIGHT;

	const place = ( x: number ) => {

		sphere.position.set( x, 1.0, 0 );
		sphere.updateMatrixWorld();
		camera.position.copy( sphere.position ).add( offset );
		camera.lookAt( sphere.position );
		camera.updateMatrixWorld();

	};

	// The ball's pixels, the same at every step (the camera moves with it); the rim left out.
	place( 0 );
	const mask = new Uint8Array( count );
	let pixels = 0;
	for ( let y = 0; y < SEAM_HEIGHT; y ++ ) for ( let x = 0; x < SEAM_WIDTH; x ++ ) {

		const origin = camera.position.clone();
		const direction = new Vector3( ( x + 0.5 ) / SEAM_WIDTH * 2 - 1, ( y + 0.5 ) / SEAM_HEIGHT * 2 - 1, 0.5 ).unproject( camera )
			.sub( origin ).normalize();
		const t = intersectSphere( { origin, direction }, sphere.position, radius );
		if ( t === null ) continue;
		const normal = origin.addScaledVector( direction, t ).sub( sphere.position ).divideScalar( radius );
		if ( Math.abs( direction.dot( normal ) ) < 0.3 ) continue;
		mask[ y * SEAM_WIDTH + x ] = 1;
		pixels ++;

	}

	// The largest mean of `values` over a BLOCK×BLOCK patch wholly on the ball.
	const largestPatch = ( values: Float32Array ) => {

		let largest = 0;
		for ( let y = 0; y + BLOCK <= SEAM_HEIGHT; y ++ ) for ( let x0 = 0; x0 + BLOCK <= SEAM_WIDTH; x0 ++ ) {

			let total = 0, whole = true;
			for ( let dy = 0; dy < BLOCK && whole; dy ++ ) for ( let dx = 0; dx < BLOCK; dx ++ ) {

				const p = ( y + dy ) * SEAM_WIDTH + x0 + dx;
				if ( ! mask[ p ] ) {

					whole = false;
					break;

				}

				total += values[ p ];

			}

			if ( whole ) largest = Math.max( largest, total / ( BLOCK * BLOCK ) );

		}

		return largest;

	};

	const blendDistance = TWO_ROOMS.rooms[ 1 ].blendDistance;
	const touchesZone = ( x: number ) => x + radius >= - blendDistance && x - radius <= 0;
	const result: SeamResult = { x: [], inZone: [], patch: { group: [], hard: [], west: [], east: [] }, excess: { group: [], hard: [] },
		pixels, step: SEAM_STEP, blendDistance };
	const changes = SEAM_VARIANTS.map( () => new Float32Array( count ) );
	const excess = new Float32Array( count );
	let previous: Uint8Array[] | null = null;
	for ( let i = 0; i <= SEAM_STEPS; i ++ ) {

		const x = SEAM_START + i * SEAM_STEP;
		place( x );
		const current = materials.map( ( material ) => {

			sphere.material = material;
			renderer.setRenderTarget( target );
			renderer.render( scene, camera );
			const image = new Uint8Array( count * 4 );
			renderer.readRenderTargetPixels( target, 0, 0, SEAM_WIDTH, SEAM_HEIGHT, image );
			return image;

		} );
		renderer.setRenderTarget( null );

		if ( previous ) {

			const before = previous;
			SEAM_VARIANTS.forEach( ( variant, v ) => {

				for ( let p = 0; p < count; p ++ ) {

					const k = p * 4;
					changes[ v ][ p ] = Math.max( Math.abs( current[ v ][ k ] - before[ v ][ k ] ),
						Math.abs( current[ v ][ k + 1 ] - before[ v ][ k + 1 ] ), Math.abs( current[ v ][ k + 2 ] - before[ v ][ k + 2 ] ) );

				}

				result.patch[ variant ].push( largestPatch( changes[ v ] ) );

			} );

			for ( const [ v, key ] of [[ 0, 'group' ], [ 1, 'hard' ]] as const ) {

				for ( let p = 0; p < count; p ++ ) excess[ p ] = Math.max( 0, changes[ v ][ p ] - Math.max( changes[ 2 ][ p ], changes[ 3 ][ p ] ) );
				result.excess[ key ].push( largestPatch( excess ) );

			}

			result.x.push( x );
			result.inZone.push( touchesZone( x ) || touchesZone( x - SEAM_STEP ) );

		}

		previous = current;

	}

	scene.remove( sphere );
	sphere.geometry.dispose();
	for ( const material of materials ) material.dispose();
	target.dispose();
	return result;

};

export interface FallbackResult {
	considered: number;
	/** Pixels where both the probe and the fallback have a share above 0.05. */
	mixed: number;
	/** Largest difference (0–255) from share × probe alone + rest × fallback alone. */
	maxError: number;
	/** The same comparison for the group without a fallback (the negative control): pixels within 2/255. */
	withoutWithin: number;
}

/**
 * The fallback takes what the probes leave: a group of the one probe that fades at the blend
 * sphere, with a constant-colour environment as its fallback. Every pixel must be the probe's
 * share of that probe alone plus the rest of three's own material with the environment as envMap.
 */
window.runFallback = async ( kind: 'basic' | 'standard' ): Promise<FallbackResult> => {

	const { scene, probes } = world();
	const camera = blendZoneCamera();
	const faces = Array.from( { length: 6 }, () => {

		const face = new DataTexture( new Uint8Array( [ 230, 40, 170, 255 ] ), 1, 1, RGBAFormat );
		face.needsUpdate = true;
		return face;

	} );
	const environment = new CubeTexture( faces as unknown as HTMLImageElement[] );
	environment.generateMipmaps = false;
	environment.needsUpdate = true;

	// The probe whose weight fades at the sphere (the other one covers it fully).
	const { group } = world();
	const fading = probes.find( ( probe ) => {

		const weight = influenceWeight( group.influenceOf( probe ), BLEND_SPHERE );
		return weight > 0.05 && weight < 0.95;

	} ) ?? probes[ 0 ];
	const withFallback = new LocalCubemapGroup( [ fading ], { fallback: environment } );
	const without = new LocalCubemapGroup( [ fading ] );

	const blended = renderBlendSphere( scene, camera, applyLocalCubemap( mirrorMaterial( kind ), withFallback ) );
	const unfilled = renderBlendSphere( scene, camera, applyLocalCubemap( mirrorMaterial( kind ), without ) );
	const alone = renderBlendSphere( scene, camera, applyLocalCubemap( mirrorMaterial( kind ), fading ) );
	const plain = mirrorMaterial( kind ) as MeshBasicMaterial;
	plain.envMap = environment;
	const fallbackAlone = renderBlendSphere( scene, camera, plain );

	let considered = 0, mixed = 0, maxError = 0, withoutOk = 0;
	forEachSpherePixel( camera, ( hit, k ) => {

		const { shares, fallback } = withFallback.sharesAt( hit );
		if ( shares[ 0 ] > 0.05 && fallback > 0.05 ) mixed ++;
		considered ++;
		let withoutError = 0;
		for ( let c = 0; c < 3; c ++ ) {

			const expected = shares[ 0 ] * alone[ k + c ] + fallback * fallbackAlone[ k + c ];
			maxError = Math.max( maxError, Math.abs( blended[ k + c ] - expected ) );
			withoutError = Math.max( withoutError, Math.abs( unfilled[ k + c ] - expected ) );

		}

		if ( withoutError <= 2 ) withoutOk ++;

	} );

	// Not disposed: a group frees its probes, and the page's world keeps them for the other runs.
	environment.dispose();
	return { considered, mixed, maxError, withoutWithin: considered ? withoutOk / considered : 0 };

};

document.title = 'ready';
