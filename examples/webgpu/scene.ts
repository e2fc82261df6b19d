// What each scene of the WebGPU example gives the page: main.ts owns the renderer, the loop and XR.
import type { PerspectiveCamera, Scene } from 'three';
import type GUI from 'lil-gui';

export interface ExampleScene {
	scene: Scene;
	camera: PerspectiveCamera;
	/** The info box's text (HTML). */
	info: string;
	/** Adds the scene's controls to the panel. */
	panel( gui: GUI ): void;
	/** Called every frame with the elapsed time in seconds (a fixed step under ?test). */
	update( time: number ): void;
	/** What a test may reach through window.__example. */
	handles: Record<string, unknown>;
}
