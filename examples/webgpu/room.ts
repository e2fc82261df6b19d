// The reflections room: a PBR floor and spheres bound to one local cubemap with
// three-local-cubemap/webgpu; the panel toggles the correction and resizes the proxy box.
import { AmbientLight, Box3Helper, BoxGeometry, Color, Mesh, MeshStandardMaterial, PerspectiveCamera, PointLight, Scene, SphereGeometry,
	Vector3 } from 'three';
import { MeshBasicNodeMaterial, MeshStandardNodeMaterial, type WebGPURenderer } from 'three/webgpu';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { LocalCubemap, applyLocalCubemap, removeLocalCubemap, type ProgressiveCaptureOptions } from 'three-local-cubemap/webgpu';
import { isTest } from '../shared/harness.js';
import { createRoom } from '../shared/room.js';
import type { ExampleScene } from './scene.js';

const DYNAMIC_LAYER = 3;

export async function createReflectionsRoom( renderer: WebGPURenderer, capture: ProgressiveCaptureOptions = {} ): Promise<ExampleScene> {

	const scene = new Scene();
	scene.background = new Color( '#202020' );
	const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.05, 100 );
	camera.position.set( 3.9, 2.4, 3.6 );
	camera.layers.enable( DYNAMIC_LAYER );
	const controls = new OrbitControls( camera, renderer.domElement );
	controls.target.set( - 0.6, 0.8, - 0.6 );
	controls.update();

	// The shared room (its plain materials: WebGPURenderer converts them), with a node-material floor.
	const room = createRoom( new Vector3( 10, 4, 8 ), new Vector3( 0, 2, 0 ) );
	scene.add( room.group );
	const floorMaterial = new MeshStandardNodeMaterial( { map: ( room.floor.material as MeshStandardMaterial ).map, roughness: 0.04,
		metalness: 0.85 } );
	room.floor.material = floorMaterial;

	const furniture = [
		{ size: [ 1.2, 2.4, 1.2 ], at: [ - 3.6, 1.2, - 2.6 ], colour: '#c27ba0' },
		{ size: [ 2.2, 0.9, 0.9 ], at: [ 3.4, 0.45, - 3.0 ], colour: '#f1c232' },
		{ size: [ 0.6, 3.99, 0.6 ], at: [ 1.6, 2.0, - 2.2 ], colour: '#45818e' },
	];
	for ( const f of furniture ) {

		const mesh = new Mesh( new BoxGeometry( ...( f.size as [ number, number, number ] ) ),
			new MeshStandardNodeMaterial( { color: f.colour, roughness: 0.8 } ) );
		mesh.position.set( ...( f.at as [ number, number, number ] ) );
		scene.add( mesh );

	}

	scene.add( new AmbientLight( 0xffffff, 1.2 ) );
	const lamp = new PointLight( 0xfff0dd, 25, 0, 2 );
	lamp.position.set( 0, 3.6, 0 );
	scene.add( lamp );

	// Spheres on their own layer (not in the cubemap): PBR metals of several roughnesses and a Basic mirror.
	const materials = [ 0, 0.2, 0.45 ].map( ( roughness ) => new MeshStandardNodeMaterial( { color: 0xffffff, metalness: 1,
		roughness } ) as MeshStandardNodeMaterial | MeshBasicNodeMaterial );
	materials.push( new MeshBasicNodeMaterial( { color: 0xffffff } ) );
	const spheres = materials.map( ( material, i ) => {

		const sphere = new Mesh( new SphereGeometry( 0.55, 48, 24 ), material );
		sphere.position.set( - 2.4 + i * 1.6, 0.8, 0.6 );
		sphere.layers.set( DYNAMIC_LAYER );
		scene.add( sphere );
		return sphere;

	} );

	const probe = new LocalCubemap( { position: new Vector3( 0.5, 1.4, 0.3 ), box: room.box, resolution: 256 } );
	await probe.captureAsync( renderer, scene, capture );

	const reflective = [ floorMaterial, ...materials ];
	const settings = { correction: true, boxScale: 1, showBox: true };

	function applyCorrection(): void {

		for ( const material of reflective ) {

			if ( settings.correction ) applyLocalCubemap( material, probe );
			else {

				removeLocalCubemap( material );
				// three's plain lookup
				material.envMap = ( material as MeshStandardNodeMaterial ).isMeshStandardNodeMaterial ? probe.environmentTexture : probe.texture;
				material.needsUpdate = true;

			}

		}

	}

	applyCorrection();

	const boxHelper = new Box3Helper( probe.box, 0xffff00 );
	boxHelper.layers.set( DYNAMIC_LAYER );
	scene.add( boxHelper );

	function resizeBox(): void {

		const size = room.box.getSize( new Vector3() ).multiplyScalar( settings.boxScale );
		const previous = probe.box.clone();
		probe.box.setFromCenterAndSize( room.box.getCenter( new Vector3() ), size );
		try {

			probe.update(); // uniforms only: no node material is rebuilt

		} catch ( error ) {

			probe.box.copy( previous );
			probe.update();
			console.warn( ( error as Error ).message );

		}

	}

	return {
		scene,
		camera,
		info: 'The reflections room: the floor and the spheres are node materials whose <code>envNode</code> is the corrected lookup. Turn ' +
			'the correction off to see three\'s plain envMap.',
		panel( gui ) {

			gui.add( settings, 'correction' ).name( 'parallax correction' ).onChange( applyCorrection );
			gui.add( settings, 'boxScale', 0.6, 1.6, 0.01 ).name( 'proxy box scale' ).onChange( resizeBox );
			gui.add( settings, 'showBox' ).name( 'show box' ).onChange( ( v: boolean ) => {

				boxHelper.visible = v;

			} );

		},
		update( time ) {

			if ( ! isTest ) controls.update();
			spheres.forEach( ( s, i ) => {

				s.position.y = 0.8 + 0.15 * Math.sin( time * 1.3 + i );

			} );

		},
		handles: { probe, settings, applyCorrection },
	};

}
