// Programs: shared per material type and configuration, none compiled for probe moves, the
// uniforms of a rebinding.
import {
	Box3, BoxGeometry, Color, Mesh, MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial,
	MeshPhysicalMaterial, MeshStandardMaterial, SphereGeometry, Vector3, type Material,
} from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';
import { glErrors } from '../glErrors.js';
import { renderer, makeRoom, roomBox, pixelsHash, programOf } from './room.js';

export const programScenarios = {

	/** Materials of one type and configuration share one program, whatever their probe. */
	programSharing() {

		const room = makeRoom();
		const probeA = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: roomBox(), resolution: 32 } ).capture( renderer, room.scene );
		const probeB = new LocalCubemap( { position: new Vector3( 1, 1, - 1 ), box: roomBox(), resolution: 32 } ).capture( renderer, room.scene );
		const geometry = new SphereGeometry( 0.4, 16, 8 );
		const types = [ MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshStandardMaterial, MeshPhysicalMaterial ];
		const groups: Material[][] = types.map( ( Type, t ) => [ 0, 1, 2 ].map( ( k ) => {

			const material = applyLocalCubemap( new Type( { color: new Color().setHSL( k / 3, 0.5, 0.5 ) } ), k === 1 ? probeB : probeA );
			const mesh = new Mesh( geometry, material );
			mesh.position.set( - 2 + t, 0.5 + k * 0.8, 0 );
			room.scene.add( mesh );
			return material;

		} ) );
		const before = renderer.info.programs?.length ?? 0;
		renderer.render( room.scene, room.camera );
		const after = renderer.info.programs?.length ?? 0;
		const distinctPerType = groups.map( ( g ) => new Set( g.map( programOf ) ).size );
		const distinctOverall = new Set( groups.flat().map( programOf ) ).size;
		return { newPrograms: after - before, distinctPerType, distinctOverall, errors: glErrors( renderer ) };

	},

	/**
	 * Moving the probe, its box or an oriented box's matrix changes the image and compiles nothing;
	 * turning a world-aligned box oriented switches to the oriented shader path once (the AABB
	 * fast path is a define): one program per material type, then none again.
	 */
	moveWithoutRecompile() {

		const room = makeRoom();
		const probe = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: roomBox(), resolution: 64 } ).capture( renderer, room.scene );
		const floor = new Mesh( new BoxGeometry( 7.9, 0.02, 7.9 ),
			applyLocalCubemap( new MeshStandardMaterial( { roughness: 0.05, metalness: 1 } ), probe ) );
		floor.position.y = 0.01;
		const ball = new Mesh( new SphereGeometry( 0.5, 32, 16 ), applyLocalCubemap( new MeshBasicMaterial(), probe ) );
		ball.position.set( 0, 1, 0 );
		room.scene.add( floor, ball );

		const programs = () => renderer.info.programs?.length ?? 0;
		renderer.render( room.scene, room.camera );
		const programsBefore = programs();
		const hashes = [ pixelsHash() ];

		probe.position.set( 1.2, 1.1, - 0.8 );
		probe.update();
		renderer.render( room.scene, room.camera );
		hashes.push( pixelsHash() );

		probe.box.max.set( 5, 5, 5 );
		probe.update();
		renderer.render( room.scene, room.camera );
		hashes.push( pixelsHash() );
		const programsAfterMoves = programs();

		probe.boxMatrix.makeRotationY( 0.3 );
		probe.update();
		renderer.render( room.scene, room.camera );
		hashes.push( pixelsHash() );
		const programsAfterOriented = programs();

		probe.boxMatrix.makeRotationY( 0.5 );
		probe.update();
		renderer.render( room.scene, room.camera );
		hashes.push( pixelsHash() );

		return { programsBefore, programsAfterMoves, programsAfterOriented, programsAfter: programs(), distinctImages: new Set( hashes ).size,
			errors: glErrors( renderer ) };

	},

	/**
	 * Rebinding a rendered material to another probe with the same options (same program) must
	 * render exactly what a material bound to that probe from the start renders.
	 */
	rebindToAnotherProbe() {

		const room = makeRoom();
		const probeA = new LocalCubemap( { position: new Vector3( - 2, 0.5, - 2 ),
			box: new Box3( new Vector3( - 3, 0, - 3 ), new Vector3( 3, 3, 3 ) ), resolution: 32 } ).capture( renderer, room.scene );
		const probeB = new LocalCubemap( { position: new Vector3( 1, 2, 1 ), box: roomBox(), resolution: 32 } ).capture( renderer, room.scene );
		const geometry = new SphereGeometry( 0.9, 32, 16 );
		const rebound = applyLocalCubemap( new MeshStandardMaterial( { metalness: 1, roughness: 0 } ), probeA );
		const mesh = new Mesh( geometry, rebound );
		mesh.position.set( 0, 1, 0 );
		room.scene.add( mesh );
		renderer.render( room.scene, room.camera );
		const withA = pixelsHash();
		applyLocalCubemap( rebound, probeB );
		renderer.render( room.scene, room.camera );
		const rebind = pixelsHash();
		mesh.material = applyLocalCubemap( new MeshStandardMaterial( { metalness: 1, roughness: 0 } ), probeB );
		renderer.render( room.scene, room.camera );
		const fresh = pixelsHash();
		return { withA, rebind, fresh, errors: glErrors( renderer ) };

	},

};
