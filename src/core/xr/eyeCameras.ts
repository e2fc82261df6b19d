// The per-eye hook: a point in every render of a scene where the eye cameras are posed for this
// frame and nothing has been drawn yet. three.js's WebGLRenderer.render() calls
// scene.onBeforeRender after xr.updateCamera() and before the shadow maps and the draws, with the
// XR ArrayCamera when presenting; that is where the hook runs.
import type { Camera, Object3D, Scene } from 'three';

/** A renderer that draws the scene: WebGLRenderer or WebGPURenderer. */
export interface EyeRenderer {
	readonly info: object;
}

/** WebGLRenderer's frame count (getEyeIndex tells renders apart by it); −1 where the renderer has none. */
function frameOf( renderer: EyeRenderer ): number {

	return ( renderer.info as { render?: { frame?: number } } ).render?.frame ?? - 1;

}

import { describeValue, fail } from '../utils/validation.js';

/**
 * Called once per render of the scene, before anything is drawn. `eyes` are the cameras the frame
 * is drawn with: the XR eye cameras (left, right) when presenting, else the one camera given to
 * render(). Render passes of your own from here (e.g. into render targets): the main pass
 * runs after, untouched. Restore whatever renderer state you change.
 */
export type EyeCamerasCallback<R extends EyeRenderer = EyeRenderer> = ( renderer: R, scene: Scene, eyes: readonly Camera[] ) => void;

type SceneBeforeRender = ( this: Scene, renderer: EyeRenderer, scene: Scene, camera: Camera, renderTarget: unknown ) => void;

interface Hook {
	callbacks: EyeCamerasCallback[];
	/** The scene's own onBeforeRender, called first. */
	previous: Scene[ 'onBeforeRender' ];
	installed: Scene[ 'onBeforeRender' ];
	/** Set while callbacks run: renders they make of the same scene do not call them again. */
	running: boolean;
	/** The eyes of the render being drawn, and its renderer.info.render.frame. */
	eyes: readonly Camera[];
	renderer: EyeRenderer | null;
	frame: number;
	/** Counts the scene's renders that ran the callbacks: what a "frame" of the scene is. */
	generation: number;
	single: Camera[];
}

const hooks = new WeakMap<Scene, Hook>();
const NO_EYES: readonly Camera[] = [];

function isArrayCamera( camera: Camera ): camera is Camera & { cameras: Camera[] } {

	return ( camera as { isArrayCamera?: boolean } ).isArrayCamera === true;

}

function install( scene: Scene ): Hook {

	const hook: Hook = {
		callbacks: [],
		previous: scene.onBeforeRender,
		installed: scene.onBeforeRender,
		running: false,
		eyes: NO_EYES,
		renderer: null,
		frame: - 1,
		generation: 0,
		single: [],
	};

	// WebGLRenderer calls it as (renderer, scene, camera, renderTarget); @types/three types it as Object3D's.
	const previous = hook.previous as unknown as SceneBeforeRender;
	const installed: SceneBeforeRender = function ( this: Scene, renderer, sceneArg, camera, renderTarget ) {

		previous.call( this, renderer, sceneArg, camera, renderTarget );
		if ( hook.running ) return;

		let eyes: readonly Camera[];
		if ( isArrayCamera( camera ) ) eyes = camera.cameras;
		else {

			hook.single[ 0 ] = camera;
			eyes = hook.single;

		}

		hook.running = true;
		hook.generation ++;
		try {

			// Adding and removing replace the array, so this loop sees the list as it was.
			const callbacks = hook.callbacks;
			for ( let i = 0; i < callbacks.length; i ++ ) callbacks[ i ]( renderer, sceneArg, eyes );

		} finally {

			hook.running = false;

		}

		// render() counts this frame right after onBeforeRender returns, passes above included.
		hook.eyes = eyes;
		hook.renderer = renderer;
		hook.frame = frameOf( renderer ) + 1;

	};

	hook.installed = installed as unknown as Scene[ 'onBeforeRender' ];
	scene.onBeforeRender = hook.installed;
	hooks.set( scene, hook );
	return hook;

}

/**
 * Runs `callback(renderer, scene, eyes)` in every render of `scene`, after three.js has posed the
 * cameras for the frame (both XR eyes when presenting) and before the shadow maps and the main
 * pass. Chains the scene's own onBeforeRender. Returns a function that removes the callback.
 */
export function onEyeCameras<R extends EyeRenderer>( scene: Scene, callback: EyeCamerasCallback<R> ): () => void {

	if ( ! scene || ( scene as Scene ).isScene !== true ) {

		fail( 'onEyeCameras', `needs a THREE.Scene (only a Scene's render calls onBeforeRender), got ${describeValue( scene )}` );

	}

	if ( typeof callback !== 'function' ) fail( 'onEyeCameras', `callback must be a function, got ${describeValue( callback )}` );

	const hook = hooks.get( scene ) ?? install( scene );
	// The renderer that draws the scene is the one the caller's type names.
	const stored = callback as EyeCamerasCallback;
	hook.callbacks = [ ...hook.callbacks, stored ];

	let removed = false;
	return () => {

		if ( removed ) return;
		removed = true;
		const index = hook.callbacks.indexOf( stored );
		if ( index >= 0 ) hook.callbacks = hook.callbacks.filter( ( _, i ) => i !== index );
		if ( hook.callbacks.length === 0 && scene.onBeforeRender === hook.installed ) {

			// Nobody chained onto ours: put the scene back as it was.
			scene.onBeforeRender = hook.previous;
			hooks.delete( scene );

		}

	};

}

/**
 * Which eye `camera` is in the render of `scene` now being drawn: 0 (left), 1 (right), or 0 for the
 * single camera outside XR; −1 when the hook did not run for this render (a camera the callbacks
 * have not seen, e.g. one inside a pass they render). Call it from onBeforeRender of an object.
 */
export function getEyeIndex( scene: Object3D, renderer: EyeRenderer, camera: Camera ): number {

	const hook = hooks.get( scene as Scene );
	if ( ! hook || hook.renderer !== renderer || hook.frame !== frameOf( renderer ) ) return - 1;
	return hook.eyes.indexOf( camera );

}

/** @internal Which render of `scene` the hook is in (or last ran for); −1 when the scene has no hook. */
export function getEyeCamerasGeneration( scene: Object3D ): number {

	return hooks.get( scene as Scene )?.generation ?? - 1;

}
