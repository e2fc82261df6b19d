// The frozen lake on WebGPURenderer: a StereoReflector of three-local-cubemap/webgpu in a room whose
// moving objects are node materials bound to a local cubemap. In WebXR the lake reflects per eye:
// both eyes in one multiview pass when the session grants multiview, else one pass per eye.
import {
	AmbientLight, BoxGeometry, CircleGeometry, Color, Group, Mesh, PerspectiveCamera, PointLight, Scene, SphereGeometry,
	TorusKnotGeometry, Vector3,
} from 'three';
import { MeshStandardNodeMaterial, type WebGPURenderer } from 'three/webgpu';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { LocalCubemap, StereoReflector, applyLocalCubemap, removeLocalCubemap, type ProgressiveCaptureOptions } from 'three-local-cubemap/webgpu';
import { isTest } from '../shared/harness.js';
import { createRoom } from '../shared/room.js';
import type { ExampleScene } from './scene.js';

/** Layers 1 and 2 are three's left/right-eye layers in XR: the moving objects take 3. */
const DYNAMIC_LAYER = 3;

export interface LakeScene extends ExampleScene {
	/** Carries the camera: where the viewer stands in XR (three places the XR cameras under the camera's parent). */
	dolly: Group;
	lake: StereoReflector;
}

export async function createFrozenLake( renderer: WebGPURenderer, capture: ProgressiveCaptureOptions = {} ): Promise<LakeScene> {

	const scene = new Scene();
	scene.background = new Color( '#202020' );

	const dolly = new Group();
	scene.add( dolly );
	const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.05, 100 );
	camera.position.set( 0, 2.4, 5.2 );
	camera.layers.enable( DYNAMIC_LAYER );
	dolly.add( camera );
	const controls = new OrbitControls( camera, renderer.domElement );
	controls.target.set( 0, 0.4, 0 );
	controls.update();

	const room = createRoom( new Vector3( 10, 4, 8 ), new Vector3( 0, 2, 0 ) );
	scene.add( room.group );

	// Static: in the cubemap.
	const pillars = [
		{ size: [ 0.8, 4, 0.8 ], at: [ - 3.6, 2, - 2.8 ], colour: '#c27ba0' },
		{ size: [ 2.4, 1.1, 1.0 ], at: [ 3.2, 0.55, - 3.0 ], colour: '#f1c232' },
		{ size: [ 0.6, 4, 0.6 ], at: [ 3.8, 2, 2.6 ], colour: '#45818e' },
	];
	for ( const p of pillars ) {

		const mesh = new Mesh( new BoxGeometry( ...( p.size as [ number, number, number ] ) ),
			new MeshStandardNodeMaterial( { color: p.colour, roughness: 0.7 } ) );
		mesh.position.set( ...( p.at as [ number, number, number ] ) );
		scene.add( mesh );

	}

	const lamp = new PointLight( 0xfff0dd, 30, 0, 2 );
	lamp.position.set( 0, 3.6, 0.5 );
	scene.add( new AmbientLight( 0xffffff, 1.1 ), lamp );

	// Moving: not in the cubemap, but in the lake (it reflects everything its eye sees) and
	// themselves reflecting the room through the probe.
	const balls = [ '#ff5544', '#44cc66', '#4488ff' ].map( ( colour ) => {

		const ball = new Mesh( new SphereGeometry( 0.28, 32, 16 ),
			new MeshStandardNodeMaterial( { color: colour, roughness: 0.3, metalness: 0.35 } ) );
		ball.layers.set( DYNAMIC_LAYER );
		scene.add( ball );
		return ball;

	} );
	const knot = new Mesh( new TorusKnotGeometry( 0.32, 0.1, 96, 12 ),
		new MeshStandardNodeMaterial( { color: '#eeeeee', roughness: 0.08, metalness: 1 } ) );
	knot.layers.set( DYNAMIC_LAYER );
	knot.position.set( 0, 1.1, 0 );
	scene.add( knot );
	const bound = [ knot, ...balls ].map( ( mesh ) => mesh.material );

	// Baked once, from the middle of the room, before the lake is in it.
	const probe = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: room.box, resolution: isTest ? 128 : 256 } );
	await probe.captureAsync( renderer, scene, capture );
	for ( const material of bound ) applyLocalCubemap( material, probe );

	const settings = { tint: '#cfe6ff', probe: true };
	const lake = new StereoReflector( new CircleGeometry( 2.6, 96 ), {
		tint: settings.tint,
		resolutionScale: isTest ? 0.5 : 1,
		clipBias: 0.002,
	} );
	lake.rotation.x = - Math.PI / 2;
	lake.position.set( 0, room.floor.position.y + 0.015, 0 );
	scene.add( lake );

	// In VR the viewer stands at the lake's edge.
	renderer.xr.addEventListener( 'sessionstart', () => dolly.position.set( 0, 0, 4.2 ) );
	renderer.xr.addEventListener( 'sessionend', () => dolly.position.set( 0, 0, 0 ) );

	const orbit = new Vector3();
	return {
		scene,
		camera,
		dolly,
		lake,
		info: 'The frozen lake: a <code>StereoReflector</code> of the WebGPU entry, one reflection per eye in WebXR (both in one multiview ' +
			'pass when the session grants it); the moving objects are node materials reflecting the room through a local cubemap.',
		panel( gui ) {

			gui.addColor( settings, 'tint' ).name( 'ice tint' ).onChange( ( c: string ) => lake.color.set( c ) );
			gui.add( settings, 'probe' ).name( 'objects reflect the probe' ).onChange( ( on: boolean ) => {

				for ( const material of bound ) {

					if ( on ) applyLocalCubemap( material, probe );
					else removeLocalCubemap( material );

				}

			} );

		},
		update( time ) {

			if ( ! isTest && ! renderer.xr.isPresenting ) controls.update();
			balls.forEach( ( ball, i ) => {

				const a = time * 0.6 + i * 2.094;
				orbit.set( Math.cos( a ) * 1.6, 0.45 + 0.25 * Math.sin( time * 1.7 + i ), Math.sin( a ) * 1.6 );
				ball.position.copy( orbit );

			} );
			knot.rotation.set( time * 0.7, time * 0.4, 0 );

		},
		handles: { probe, lake, settings },
	};

}
