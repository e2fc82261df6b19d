import type { Camera, Object3D } from 'three';

/** What compileForTarget() uses of a renderer (WebGLRenderer and WebGPURenderer both have it). */
export interface CompilingRenderer<Target> {
	getRenderTarget(): Target | null;
	setRenderTarget( target: Target | null ): void;
	compileAsync( scene: Object3D, camera: Camera ): Promise<unknown>;
}

/**
 * Compiles the scene's programs as a capture draws them (into the cube target: its colour space
 * and tone mapping are in the program key), without waiting on them where the browser compiles in
 * parallel (KHR_parallel_shader_compile). The renderer's target is back at once, and again when the
 * compile is done.
 */
export async function compileForTarget<Target>( renderer: CompilingRenderer<Target>, scene: Object3D, camera: Camera,
	target: Target ): Promise<void> {

	const previous = renderer.getRenderTarget();
	renderer.setRenderTarget( target );
	let compiled: Promise<unknown>;
	try {

		compiled = renderer.compileAsync( scene, camera );

	} finally {

		renderer.setRenderTarget( previous );

	}

	await compiled;
	// WebGPURenderer (r187) ends compileAsync() by putting back the target it was called with, long
	// after the call returned: the cube's, where the next frame would then draw (a feedback loop).
	if ( renderer.getRenderTarget() === target ) renderer.setRenderTarget( previous );

}
