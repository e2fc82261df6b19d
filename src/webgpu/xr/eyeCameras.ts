// The per-eye hook on WebGPURenderer: the WebGL entry's onEyeCameras (src/core/xr/eyeCameras.ts) runs
// unchanged there — r187's WebGPURenderer calls scene.onBeforeRender after posing the XR cameras and
// before the pass — with two differences this wrapper takes care of: the renderer's type, and three's
// shadow maps, which WebGPURenderer renders as renders of the scene (with scene.overrideMaterial):
// those are no eye renders. (getEyeIndex does not apply: WebGPURenderer draws an ArrayCamera in one
// draw per object, the eye is picked in the shader.)
import type { Camera, Scene, WebGPURenderer } from 'three/webgpu';
import { onEyeCameras as onEyeCamerasIn } from '../../core/xr/eyeCameras.js';
import { describeValue, fail } from '../../core/utils/validation.js';

/** Called once per render of the scene, before anything is drawn, with the cameras it is drawn with (both XR eyes when presenting). */
export type WebGPUEyeCamerasCallback = ( renderer: WebGPURenderer, scene: Scene, eyes: readonly Camera[] ) => void;

/**
 * Runs `callback( renderer, scene, eyes )` in every render of `scene` on WebGPURenderer, after three
 * has posed the cameras for the frame and before the pass; not in shadow-map renders. Returns a
 * function that removes the callback.
 */
export function onEyeCameras( scene: Scene, callback: WebGPUEyeCamerasCallback ): () => void {

	if ( typeof callback !== 'function' ) fail( 'onEyeCameras', `callback must be a function, got ${describeValue( callback )}` );
	return onEyeCamerasIn<WebGPURenderer>( scene, ( renderer, sceneArg, eyes ) => {

		if ( sceneArg.overrideMaterial !== null ) return;
		callback( renderer, sceneArg, eyes as Camera[] );

	} );

}
