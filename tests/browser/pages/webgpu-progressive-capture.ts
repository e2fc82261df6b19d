// captureAsync() on WebGPURenderer (WebGL2 backend): the reflection oracle's room and mirror
// sphere, the probe baked at once or a task per step, and a probe 0.4 m away as the control.
import { Mesh, Scene, SphereGeometry, UnsignedByteType } from 'three';
import { MeshBasicNodeMaterial, RenderTarget } from 'three/webgpu';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap/webgpu';
import { buildWalls } from './checkerRoomWalls.js';
import { HEIGHT, SPHERE_RADIUS, WIDTH, oracleCamera, oracleProbeBox, oracleRoom } from './reflectionOracleScene.js';
import { createNodeOracleRenderer } from './webgpu-oracleRenderer.js';

export interface NodeProgressiveRun {
	pixels: number[];
	steps: string[];
	pageTurns: number;
	/** Where the renderer draws after the capture. */
	targetAfter: 'canvas' | 'a render target';
}

declare global {
	interface Window { runNodeProgressive: ( mode: 'capture' | 'captureAsync', offset: number ) => Promise<NodeProgressiveRun> }
}

const renderer = createNodeOracleRenderer( WIDTH, HEIGHT );

const { matrix, room, probeWorld, sphereWorld } = oracleRoom( false );
const scene = new Scene();
scene.add( ...buildWalls( room ) );
const camera = oracleCamera( matrix, sphereWorld );

window.runNodeProgressive = async ( mode, offset ) => {

	const { box } = oracleProbeBox( false, matrix );
	const probe = new LocalCubemap( { position: probeWorld.clone().setX( probeWorld.x + offset ), box, resolution: 128 } );
	let pageTurns = 0;
	let ticking = true;
	const tick = () => {

		if ( ! ticking ) return;
		pageTurns ++;
		setTimeout( tick, 0 );

	};

	setTimeout( tick, 0 );
	const steps: string[] = [];
	if ( mode === 'capture' ) probe.capture( renderer, scene );
	else await probe.captureAsync( renderer, scene, { onProgress: ( _fraction, step ) => steps.push( step ) } );
	ticking = false;
	const turns = pageTurns;
	// What the page's next frame would draw into: the canvas (null), as before the capture.
	const targetAfter = renderer.getRenderTarget() === null ? 'canvas' : 'a render target';

	const material = new MeshBasicNodeMaterial( { color: 0xffffff } );
	applyLocalCubemap( material, probe );
	const sphere = new Mesh( new SphereGeometry( SPHERE_RADIUS, 64, 32 ), material );
	sphere.position.copy( sphereWorld );
	scene.add( sphere );
	const target = new RenderTarget( WIDTH, HEIGHT, { type: UnsignedByteType } );
	renderer.setRenderTarget( target );
	renderer.render( scene, camera );
	renderer.setRenderTarget( null );
	const pixels = Array.from( new Uint8Array( await renderer.readRenderTargetPixelsAsync( target, 0, 0, WIDTH, HEIGHT ) as Uint8Array ) );
	scene.remove( sphere );
	sphere.geometry.dispose();
	material.dispose();
	target.dispose();
	probe.dispose();
	return { pixels, steps, pageTurns: turns, targetAfter };

};

await renderer.init();
document.title = 'ready';
