// GPU memory and renderer state: dispose cycles return to the start, a capture leaves the
// renderer as it found it.
import {
	Color, Matrix4, Mesh, MeshBasicMaterial, MeshPhongMaterial, MeshStandardMaterial, SphereGeometry, Vector3,
	Vector4, WebGLRenderTarget,
} from 'three';
import { LocalCubemap, applyLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';
import { glErrors } from '../glErrors.js';
import { renderer, makeRoom, roomBox } from './room.js';

export const resourceScenarios = {

	/** Create/capture/apply/render/dispose cycles leave memory and programs where they started. */
	disposeCycles( cycles: number ) {

		const start = { ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 };
		for ( let n = 0; n < cycles; n ++ ) {

			const room = makeRoom();
			const probe = new LocalCubemap( { position: new Vector3( 0.3, 1.5, - 0.2 ), box: roomBox(), resolution: 32, boxMatrix: new Matrix4() } );
			const materials = [ new MeshBasicMaterial(), new MeshStandardMaterial( { roughness: 0.3 } ), new MeshPhongMaterial() ];
			const geometry = new SphereGeometry( 0.4, 16, 8 );
			materials.forEach( ( m, i ) => {

				applyLocalCubemap( m, probe );
				const mesh = new Mesh( geometry, m );
				mesh.position.set( i - 1, 1, 0 );
				room.scene.add( mesh );

			} );
			probe.capture( renderer, room.scene ); // with bound materials in the scene: the feedback guard
			renderer.render( room.scene, room.camera );
			probe.capture( renderer, room.scene );
			renderer.render( room.scene, room.camera );
			removeLocalCubemap( materials[ 2 ] );
			renderer.render( room.scene, room.camera );

			materials.forEach( ( m ) => m.dispose() );
			geometry.dispose();
			probe.dispose();
			room.dispose();

		}

		const end = { ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 };
		return { start, end, errors: glErrors( renderer ) };

	},

	/** A capture leaves the renderer's target, viewport, clear state and settings as it found them. */
	captureKeepsRendererState() {

		const room = makeRoom();
		const target = new WebGLRenderTarget( 64, 48 );
		renderer.setRenderTarget( target );
		renderer.setClearColor( 0x123456, 0.25 );
		renderer.autoClear = false;
		renderer.setViewport( 3, 4, 50, 40 );
		const viewport = new Vector4();
		const read = () => ( {
			target: renderer.getRenderTarget() === target,
			clearColor: renderer.getClearColor( new Color() ).getHex(),
			clearAlpha: renderer.getClearAlpha(),
			autoClear: renderer.autoClear,
			viewport: renderer.getViewport( viewport ).toArray(),
			activeCubeFace: renderer.getActiveCubeFace(),
			mipmapLevel: renderer.getActiveMipmapLevel(),
			xr: renderer.xr.enabled,
			background: ( room.scene.background as Color ).getHex(),
		} );
		const before = read();
		const probe = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: roomBox(), resolution: 32 } );
		probe.capture( renderer, room.scene );
		const after = read();
		renderer.setRenderTarget( null );
		renderer.autoClear = true;
		renderer.setClearColor( 0x000000, 0 );
		renderer.setViewport( 0, 0, 128, 96 );
		probe.dispose();
		target.dispose();
		room.dispose();
		return { before, after, errors: glErrors( renderer ) };

	},

};
