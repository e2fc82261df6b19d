// What every example shares: the renderer, a deterministic test mode (?test) and the frame loop.
import { WebGLRenderer } from 'three';
import { finishLoading } from './loading.js';

declare global {
	interface Window {
		/** Set by the harness once a test-mode example has rendered its frames. */
		__exampleReady?: boolean;
		/** The canvas as a PNG data URL, taken right after the last test frame. */
		__exampleImage?: string;
		/** Anything the example wants a test to reach. */
		__example?: Record<string, unknown>;
	}
}

export const params = new URLSearchParams( location.search );
/** ?test: fixed time steps, a fixed number of frames, then stop and report. */
export const isTest = params.has( 'test' );

export interface RendererOptions {
	antialias?: boolean;
	container?: HTMLElement;
}

export function createRenderer( options: RendererOptions = {} ): WebGLRenderer {

	const renderer = new WebGLRenderer( { antialias: options.antialias ?? ! isTest, preserveDrawingBuffer: isTest } );
	renderer.setPixelRatio( isTest ? 1 : Math.min( window.devicePixelRatio, 2 ) );
	renderer.setSize( window.innerWidth, window.innerHeight );
	( options.container ?? document.body ).appendChild( renderer.domElement );
	return renderer;

}

export interface LoopOptions {
	renderer: WebGLRenderer;
	/** Called every frame with the elapsed time and step, in seconds. */
	frame: ( time: number, delta: number ) => void;
	/** Frames a test renders before it reports. */
	testFrames?: number;
	onResize?: ( width: number, height: number ) => void;
	/** Test frames are counted only once this holds (e.g. an XR session has started). */
	readyWhen?: () => boolean;
	/**
	 * The test image as a PNG data URL, taken right after the last test frame. Default: the
	 * canvas's toDataURL(); an emulated XR session needs the framebuffer read inside its frame.
	 */
	capture?: () => string;
}

const GL_ERRORS: Record<number, string> = {
	0x0500: 'INVALID_ENUM', 0x0501: 'INVALID_VALUE', 0x0502: 'INVALID_OPERATION',
	0x0505: 'OUT_OF_MEMORY', 0x0506: 'INVALID_FRAMEBUFFER_OPERATION', 0x9242: 'CONTEXT_LOST_WEBGL',
};

/** Reports every pending WebGL error on the console, where the tests catch it. */
export function reportGLErrors( renderer: WebGLRenderer, when: string ): number {

	const gl = renderer.getContext();
	let count = 0;
	for ( let error = gl.getError(); error !== gl.NO_ERROR && count < 16; error = gl.getError() ) {

		console.error( `WebGL error ${GL_ERRORS[ error ] ?? error} ${when}` );
		count ++;

	}

	return count;

}

export function startLoop( { renderer, frame, testFrames = 3, onResize, readyWhen, capture }: LoopOptions ): void {

	window.addEventListener( 'resize', () => {

		renderer.setSize( window.innerWidth, window.innerHeight );
		onResize?.( window.innerWidth, window.innerHeight );

	} );

	let time = 0;
	let last = performance.now();
	let frames = 0;
	let first = true;

	renderer.setAnimationLoop( () => {

		let delta: number;
		if ( isTest ) {

			delta = 1 / 60;

		} else {

			const now = performance.now();
			delta = Math.min( ( now - last ) / 1000, 0.1 );
			last = now;

		}

		// A test's clock starts when it is ready, so the frames it compares are always the same.
		const counting = ! readyWhen || readyWhen();
		if ( counting || ! isTest ) time += delta;
		frame( time, delta );
		if ( counting ) frames ++;
		if ( first ) {

			// The scene is drawn: the loading screen goes (the browser paints both together).
			first = false;
			finishLoading();

		}

		if ( isTest ) {

			reportGLErrors( renderer, `in frame ${frames}` );
			if ( frames >= testFrames ) {

				renderer.setAnimationLoop( null );
				window.__exampleImage = capture ? capture() : renderer.domElement.toDataURL( 'image/png' );
				window.__exampleReady = true;

			}

		}

	} );

}

/** A small text overlay in a corner. */
export function addInfo( html: string ): HTMLElement {

	const info = document.createElement( 'div' );
	info.className = 'info';
	info.innerHTML = html;
	document.body.appendChild( info );
	return info;

}

/** The drawing buffer read with readPixels, as a PNG data URL: works inside an (emulated) XR frame. */
export function readDrawingBuffer( renderer: WebGLRenderer ): string {

	const gl = renderer.getContext() as WebGL2RenderingContext;
	const width = gl.drawingBufferWidth, height = gl.drawingBufferHeight;
	const pixels = new Uint8Array( width * height * 4 );
	const bound = gl.getParameter( gl.READ_FRAMEBUFFER_BINDING ) as WebGLFramebuffer | null;
	gl.bindFramebuffer( gl.READ_FRAMEBUFFER, null );
	gl.readPixels( 0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	gl.bindFramebuffer( gl.READ_FRAMEBUFFER, bound );
	const canvas = document.createElement( 'canvas' );
	canvas.width = width;
	canvas.height = height;
	const context = canvas.getContext( '2d' ) as CanvasRenderingContext2D;
	const image = context.createImageData( width, height );
	// GL rows run bottom to top.
	for ( let y = 0; y < height; y ++ ) image.data.set( pixels.subarray( ( height - 1 - y ) * width * 4, ( height - y ) * width * 4 ),
		y * width * 4 );
	context.putImageData( image, 0, 0 );
	return canvas.toDataURL( 'image/png' );

}
