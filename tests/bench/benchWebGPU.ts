// The benchmark page of the WebGPURenderer variants: the spheres scene (spheresWebGPU.ts) on
// WebGPURenderer's WebGL2 backend (forceWebGL: what a headless browser and a WebXR session get),
// each frame timed from the start of its render to the end of the GPU work (gl.finish plus a
// one-pixel read), as bench.ts does for WebGLRenderer.
import { WebGPURenderer } from 'three/webgpu';
import type { FrameBudget } from '../../examples/ice-cave/budget.js';
import { cubeTextureBytes, eachFrame, installBench, thumbnailOf, type Prepared } from './benchLoop.js';
import { createSpheresWebGPUBench, type SpheresWebGPUTechnique } from './spheresWebGPU.js';
import { VARIANTS, type BenchVariant } from './variants.js';

const params = new URLSearchParams( location.search );
const width = Number( params.get( 'width' ) ?? 512 );
const height = Number( params.get( 'height' ) ?? 512 );
const probeResolution = Number( params.get( 'probeResolution' ) ?? 128 );

const canvas = document.createElement( 'canvas' );
canvas.width = width;
canvas.height = height;
document.body.appendChild( canvas );
const renderer = new WebGPURenderer( { canvas, antialias: false, forceWebGL: true } );
renderer.setPixelRatio( 1 );
renderer.setSize( width, height, false );
await renderer.init();
const gl = ( renderer.backend as unknown as { gl: WebGL2RenderingContext } ).gl;
const pixel = new Uint8Array( 4 );

function finishFrame(): void {

	gl.finish();
	gl.bindFramebuffer( gl.READ_FRAMEBUFFER, null );
	gl.readPixels( 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel );
	renderer.resetState(); // three's cached state no longer knows what is bound

}

function readThumbnail(): number[] {

	const pixels = new Uint8Array( width * height * 4 );
	gl.bindFramebuffer( gl.READ_FRAMEBUFFER, null );
	gl.readPixels( 0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	renderer.resetState();
	return thumbnailOf( pixels, width, height );

}

function variantFor( name: string ): BenchVariant {

	const variant = VARIANTS.find( ( v ) => v.name === name );
	if ( ! variant ) throw new Error( `unknown variant ${name}` );
	if ( variant.renderer !== 'webgpu' || variant.spheres === undefined
		|| variant.xr ) throw new Error( `variant ${name} is not a WebGPURenderer spheres variant: bench.html` );
	return variant;

}

/** WebGPURenderer's counts of one frame (its info has no program list: the render pipelines stand in). */
function measureFrame( render: () => void, textureMegabytes: number ): FrameBudget {

	const info = renderer.info as unknown as { autoReset: boolean; reset(): void; render: { drawCalls: number; triangles: number } };
	const autoReset = info.autoReset;
	info.autoReset = false;
	info.reset();
	render();
	const budget: FrameBudget = {
		eyes: 1,
		drawCallsPerEye: info.render.drawCalls,
		trianglesPerEye: info.render.triangles,
		programs: ( renderer as unknown as { _pipelines: { caches: Map<string, unknown> } } )._pipelines.caches.size,
		textureMegabytes,
		shadowMaps: 0,
		cubemapsRenderedPerFrame: 0,
	};
	info.autoReset = autoReset;
	return budget;

}

async function build( variant: BenchVariant ): Promise<Prepared> {

	const spheres = createSpheresWebGPUBench( renderer, variant.spheres as SpheresWebGPUTechnique, width, height, probeResolution );
	const { scene, camera, probe } = spheres;
	const render = () => renderer.render( scene, camera );

	// Warm-up: compile every pipeline, fill every target.
	await eachFrame( renderer, 3, () => {

		render();
		finishFrame();

	} );
	spheres.check();

	// Measured as bench.ts measures the WebGLRenderer probes.
	const megabytes = ( cubeTextureBytes( probe.texture ) + cubeTextureBytes( probe.environmentTexture ) ) / ( 1024 * 1024 );
	let budget: FrameBudget | null = null;
	let thumbnail: number[] | undefined;
	await eachFrame( renderer, 1, () => {

		budget = measureFrame( render, megabytes );
		finishFrame();
		thumbnail = readThumbnail(); // within the frame: the drawing buffer is not preserved past it

	} );

	return { render, budget: budget!, thumbnail, dispose: () => spheres.dispose() };

}

installBench( {
	setAnimationLoop: ( frame ) => void renderer.setAnimationLoop( frame ),
	finishFrame,
	variantFor,
	build,
	xr: false,
} );
