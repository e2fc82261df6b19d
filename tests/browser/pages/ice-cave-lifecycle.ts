// The demo's scene built, rendered and disposed in a loop, to count what it leaves behind.
import { PerspectiveCamera, WebGLRenderer } from 'three';
import { createIceCave, DYNAMIC_LAYER, POOL_LAYER } from '../../../examples/ice-cave/cave.js';

const renderer = new WebGLRenderer( { antialias: false } );
renderer.setPixelRatio( 1 );
renderer.setSize( 160, 120 );
document.body.appendChild( renderer.domElement );

function cycle( frames: number ): void {

	const cave = createIceCave( { renderer, probeResolution: 64 } );
	const camera = new PerspectiveCamera( 65, 4 / 3, 0.05, 100 );
	camera.position.copy( cave.start.position );
	camera.lookAt( cave.start.target );
	camera.layers.enable( DYNAMIC_LAYER );
	camera.layers.enable( POOL_LAYER );
	for ( let f = 0; f < frames; f ++ ) {

		cave.update( f / 30 );
		renderer.render( cave.scene, camera );

	}

	cave.setTechniques( { pool: 'mirror', cubemapShadows: false } ); // toggles rebuild parts of it
	renderer.render( cave.scene, camera );
	cave.dispose();

}

const api = {
	/** renderer.info.memory and the program count before and after `cycles` build/render/dispose rounds. */
	run( cycles: number ) {

		const start = { ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 };
		for ( let n = 0; n < cycles; n ++ ) cycle( 3 );
		const end = { ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 };
		return { start, end };

	},
};

declare global {
	interface Window { caveLifecycle: typeof api }
}

window.caveLifecycle = api;
