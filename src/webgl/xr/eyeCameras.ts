// The per-eye hook on WebGLRenderer: the core's onEyeCameras, typed with the renderer that draws.
import type { Scene, WebGLRenderer } from 'three';
import { onEyeCameras as onEyeCamerasIn, type EyeCamerasCallback as CoreEyeCamerasCallback } from '../../core/xr/eyeCameras.js';

export { getEyeIndex } from '../../core/xr/eyeCameras.js';

/** Called once per render of the scene, before anything is drawn, with the cameras it is drawn with (both XR eyes when presenting). */
export type EyeCamerasCallback = CoreEyeCamerasCallback<WebGLRenderer>;

/**
 * Runs `callback( renderer, scene, eyes )` in every render of `scene`, after three.js has posed the
 * cameras for the frame (both XR eyes when presenting) and before the shadow maps and the main
 * pass. Chains the scene's own onBeforeRender. Returns a function that removes the callback.
 */
export function onEyeCameras( scene: Scene, callback: EyeCamerasCallback ): () => void {

	return onEyeCamerasIn( scene, callback );

}
