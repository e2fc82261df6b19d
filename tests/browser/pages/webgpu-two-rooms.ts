// The two-room oracle and the blend zone on WebGPURenderer (WebGL2 backend): the scene, cameras and
// judges of the WebGL page (twoRoomsScene.ts), node materials bound with three-local-cubemap/webgpu
// to one probe or to a LocalCubemapGroup of both rooms' probes. Negative controls: the other room's
// probe alone; the mix of the reversed blend order.
import { Box3, LinearSRGBColorSpace, Mesh, NoToneMapping, Scene, SphereGeometry, UnsignedByteType, Vector3, type Material,
	type PerspectiveCamera } from 'three';
import { MeshBasicNodeMaterial, MeshStandardNodeMaterial, RenderTarget, WebGPURenderer } from 'three/webgpu';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap, influenceWeight, type LocalCubemapNodeMaterial } from 'three-local-cubemap/webgpu';
import { TWO_ROOMS } from '../../oracle/twoRooms.js';
import { buildTwoRoomWalls } from './twoRoomWalls.js';
import {
	BLEND_RADIUS, BLEND_SPHERE, blendZoneCamera, judgeMix, judgeTwoRooms, roomCamera, type MixResult, type TwoRoomResult,
} from './twoRoomsScene.js';

export interface NodeTwoRoomVariant {
	room: number;
	/** own: that room's probe alone; other: the other room's (the negative control); group: both, blended. */
	binding: 'own' | 'other' | 'group';
}

export interface NodeBlendZoneResult extends MixResult {
	/** Largest channel difference (0–255) between a group of one probe and that probe alone, on the blend sphere. */
	groupOfOne: number;
}

export interface NodeGroupUniformsResult {
	/** Node builds (material setup() calls) and programs after the first render, and after adding a probe and moving one. */
	buildsBefore: number;
	buildsAfter: number;
	programsBefore: number;
	programsAfter: number;
	/** Mean |Δ| (0–255) of the image by the add, and by the moves (an influence box, a projection box and C): they must show. */
	addChange: number;
	moveChange: number;
}

declare global {
	interface Window {
		runNodeTwoRooms: ( variant: NodeTwoRoomVariant ) => Promise<TwoRoomResult>;
		runNodeBlendZone: ( kind: 'basic' | 'standard' ) => Promise<NodeBlendZoneResult>;
		runNodeGroupUniforms: () => Promise<NodeGroupUniformsResult>;
	}
}

const SIZE = { width: 256, height: 192 };
const renderer = new WebGPURenderer( { forceWebGL: true, antialias: false } );
renderer.setPixelRatio( 1 );
renderer.setSize( SIZE.width, SIZE.height );
renderer.outputColorSpace = LinearSRGBColorSpace;
renderer.toneMapping = NoToneMapping;
document.body.appendChild( renderer.domElement );
const target = new RenderTarget( SIZE.width, SIZE.height, { type: UnsignedByteType } );

const scene = new Scene();
scene.add( ...buildTwoRoomWalls( TWO_ROOMS ) );
const probes = TWO_ROOMS.rooms.map( ( room ) => new LocalCubemap( {
	position: room.probe, box: new Box3( room.min.clone(), room.max.clone() ), resolution: 64,
	influence: new Box3( room.influenceMin.clone(), room.influenceMax.clone() ), blendDistance: room.blendDistance,
} ) );

await renderer.init();
const group = new LocalCubemapGroup( probes ).capture( renderer, scene );

function mirror( kind: 'basic' | 'standard' ): LocalCubemapNodeMaterial {

	return kind === 'basic' ? new MeshBasicNodeMaterial( { color: 0xffffff } )
		: new MeshStandardNodeMaterial( { color: 0xffffff, metalness: 1, roughness: 0 } );

}

/** The scene with a mirror sphere drawn with `material` (disposed after), read back bottom row first. */
async function renderSphere( material: Material, camera: PerspectiveCamera, centre: Vector3, radius: number ): Promise<Uint8Array> {

	const sphere = new Mesh( new SphereGeometry( radius, 128, 64 ), material );
	sphere.position.copy( centre );
	scene.add( sphere );
	renderer.setRenderTarget( target );
	renderer.render( scene, camera );
	renderer.setRenderTarget( null );
	const pixels = new Uint8Array( await renderer.readRenderTargetPixelsAsync( target, 0, 0, SIZE.width, SIZE.height ) as Uint8Array );
	scene.remove( sphere );
	sphere.geometry.dispose();
	material.dispose();
	return pixels;

}

window.runNodeTwoRooms = async ( variant ) => {

	const source = variant.binding === 'group' ? group : probes[ variant.binding === 'own' ? variant.room : 1 - variant.room ];
	const camera = roomCamera( variant.room, SIZE );
	const pixels = await renderSphere( applyLocalCubemap( mirror( 'basic' ), source ), camera, TWO_ROOMS.rooms[ variant.room ].sphere,
		TWO_ROOMS.sphereRadius );
	return judgeTwoRooms( pixels, camera, variant.room, SIZE );

};

window.runNodeBlendZone = async ( kind ) => {

	const camera = blendZoneCamera( SIZE );
	const render = ( source: LocalCubemap | LocalCubemapGroup ) => renderSphere( applyLocalCubemap( mirror( kind ), source ), camera,
		BLEND_SPHERE, BLEND_RADIUS );
	const blended = await render( group );
	const alone = [ await render( probes[ 0 ] ), await render( probes[ 1 ] ) ];
	const result = judgeMix( group, probes, blended, alone, camera, SIZE, BLEND_SPHERE, BLEND_RADIUS );

	// A group of one: the probe that fades at the sphere would leave a share to the (absent)
	// fallback; the one that covers it fully gives everything: compare that one.
	const full = probes.find( ( probe ) => influenceWeight( group.influenceOf( probe ), BLEND_SPHERE ) === 1 ) ?? probes[ 0 ];
	const one = new LocalCubemapGroup( [ full ] );
	const ofOne = await render( one );
	const fullAlone = alone[ probes.indexOf( full ) ];
	let groupOfOne = 0;
	for ( let k = 0; k < ofOne.length; k ++ ) if ( k % 4 !== 3 ) groupOfOne = Math.max( groupOfOne, Math.abs( ofOne[ k ] - fullAlone[ k ] ) );
	return { ...result, groupOfOne };

};

window.runNodeGroupUniforms = async () => {

	// A group of the west probe alone; a material bound to it; then the east probe joins (within
	// the maximum of 4) and moves: values, not builds or programs.
	const west = probes[ 0 ];
	const east = new LocalCubemap( {
		position: probes[ 1 ].position.clone(), box: probes[ 1 ].box.clone(), texture: probes[ 1 ].texture as never,
		influence: new Box3( TWO_ROOMS.rooms[ 1 ].influenceMin.clone(), TWO_ROOMS.rooms[ 1 ].influenceMax.clone() ),
		blendDistance: TWO_ROOMS.rooms[ 1 ].blendDistance,
	} );
	const small = new LocalCubemapGroup( [ west ] );
	const material = applyLocalCubemap( mirror( 'basic' ), small );
	let builds = 0;
	const node = material as unknown as { setup: ( builder: unknown ) => unknown };
	const setup = node.setup;
	node.setup = function ( b: unknown ) {

		builds ++;
		return setup.call( this, b );

	};

	const camera = blendZoneCamera( SIZE );
	const sphere = new Mesh( new SphereGeometry( BLEND_RADIUS, 96, 48 ), material );
	sphere.position.copy( BLEND_SPHERE );
	scene.add( sphere );
	const snapshot = async () => {

		renderer.setRenderTarget( target );
		renderer.render( scene, camera );
		renderer.setRenderTarget( null );
		return new Uint8Array( await renderer.readRenderTargetPixelsAsync( target, 0, 0, SIZE.width, SIZE.height ) as Uint8Array );

	};

	const meanChange = ( a: Uint8Array, b: Uint8Array ) => {

		let sum = 0;
		for ( let k = 0; k < a.length; k ++ ) sum += Math.abs( a[ k ] - b[ k ] );
		return sum / a.length;

	};

	const before = await snapshot();
	const buildsBefore = builds;
	const programsBefore = renderer.info.memory.programs as number;
	small.add( east );
	const added = await snapshot();
	// The east influence reaches further west (its share at the sphere grows); the west box and C
	// move (the sphere's corrected lookups of the west probe change).
	const shift = new Vector3( 0, 0, 0.4 );
	east.influence!.translate( new Vector3( - 0.3, 0, 0 ) );
	east.update();
	west.box.translate( shift );
	west.position.add( shift );
	west.update();
	const moved = await snapshot();
	west.box.translate( shift.negate() );
	west.position.add( shift );
	west.update();
	const result = {
		buildsBefore, buildsAfter: builds, programsBefore, programsAfter: renderer.info.memory.programs as number,
		addChange: meanChange( before, added ), moveChange: meanChange( added, moved ),
	};

	scene.remove( sphere );
	sphere.geometry.dispose();
	material.dispose();
	small.remove( west );
	small.remove( east );
	return result;

};

document.title = 'ready';
