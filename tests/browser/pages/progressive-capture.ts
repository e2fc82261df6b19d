// captureAsync() on WebGLRenderer: the reflection oracle's checker room and mirror sphere, the
// probe baked at once (capture()) or a task per step (captureAsync()); what the page sees between
// the steps, what abort and dispose leave behind.
import { Mesh, MeshBasicMaterial, Scene, SphereGeometry, type Material } from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';
import { buildWalls, createOracleRenderer } from './checkerRoomWalls.js';
import { HEIGHT, SPHERE_RADIUS, WIDTH, oracleCamera, oracleProbeBox, oracleRoom } from './reflectionOracleScene.js';

export interface ProgressiveRun {
	/** The mirror sphere's view after the capture, RGBA bottom row first. */
	pixels: number[];
	/** Page tasks (timeouts) that ran while the capture was under way. */
	pageTurns: number;
	/** The progress callback's calls, in order. */
	progress: Array<[ number, string ]>;
	/** The rejection's name and message, or null when the capture finished. */
	error: { name: string; message: string } | null;
	/** renderer.info.memory textures before the probe was made and after it was disposed. */
	texturesBefore: number;
	texturesAfter: number;
	/** Whether a material that samples probe.texture directly has it back after the run. */
	feedbackRestored: boolean;
}

export interface ProgressiveVariant {
	mode: 'capture' | 'captureAsync';
	/** Moves C by this much along x (the negative control of the comparison). */
	offset?: number;
	/** Abort after the n-th step, or dispose the probe after it. */
	abortAfter?: number;
	disposeAfter?: number;
}

declare global {
	interface Window { runProgressive: ( variant: ProgressiveVariant ) => Promise<ProgressiveRun> }
}

const renderer = createOracleRenderer( WIDTH, HEIGHT );
const { matrix, room, probeWorld, sphereWorld } = oracleRoom( false );
const scene = new Scene();
scene.add( ...buildWalls( room ) );
const camera = oracleCamera( matrix, sphereWorld );

function view( probe: LocalCubemap ): number[] {

	const material = new MeshBasicMaterial( { color: 0xffffff } );
	applyLocalCubemap( material, probe );
	const sphere = new Mesh( new SphereGeometry( SPHERE_RADIUS, 64, 32 ), material );
	sphere.position.copy( sphereWorld );
	scene.add( sphere );
	renderer.render( scene, camera );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	scene.remove( sphere );
	sphere.geometry.dispose();
	material.dispose();
	return Array.from( pixels );

}

window.runProgressive = async ( variant ) => {

	const texturesBefore = renderer.info.memory.textures;
	const { box } = oracleProbeBox( false, matrix );
	const probe = new LocalCubemap( { position: probeWorld.clone().setX( probeWorld.x + ( variant.offset ?? 0 ) ), box, resolution: 128 } );
	// A wall that samples the probe's own cubemap: the capture swaps it for a stand-in meanwhile.
	const feedback = new Mesh( new SphereGeometry( 0.05 ), new MeshBasicMaterial( { envMap: probe.texture } ) );
	feedback.position.set( room.min.x + 0.2, room.min.y + 0.2, room.min.z + 0.2 );
	scene.add( feedback );

	let pageTurns = 0;
	let ticking = true;
	const tick = () => {

		if ( ! ticking ) return;
		pageTurns ++;
		setTimeout( tick, 0 );

	};

	setTimeout( tick, 0 );
	const progress: Array<[ number, string ]> = [];
	const controller = new AbortController();
	let error: ProgressiveRun[ 'error' ] = null;
	try {

		if ( variant.mode === 'capture' ) probe.capture( renderer, scene );
		else await probe.captureAsync( renderer, scene, { signal: controller.signal, onProgress: ( fraction, step ) => {

			progress.push( [ fraction, step ] );
			if ( progress.length === variant.abortAfter ) controller.abort();
			if ( progress.length === variant.disposeAfter ) probe.dispose();

		} } );

	} catch ( caught ) {

		error = { name: ( caught as Error ).name, message: ( caught as Error ).message };

	}

	ticking = false;
	const turns = pageTurns;
	const feedbackRestored = ( feedback.material as MeshBasicMaterial ).envMap === probe.texture;
	const pixels = error ? [] : view( probe );
	scene.remove( feedback );
	feedback.geometry.dispose();
	( feedback.material as Material ).dispose();
	probe.dispose();
	return { pixels, pageTurns: turns, progress, error, texturesBefore, texturesAfter: renderer.info.memory.textures, feedbackRestored };

};

document.title = 'ready';
