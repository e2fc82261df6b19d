// A headless WebXR headset for WebGPURenderer's WebGL2 backend, with or without multiview.
//
// Multiview (OVR_multiview2, both eyes in one draw) in three r187 needs the WebXR Layers API; the
// workarounds that get it from iwer 2.5's layers polyfill headless (and why) are in
// examples/shared/webgpuXR.ts, shared with the WebGPU example's ?emulate. This file adds the
// fourth: renderer.resetState() before each frame's render (the polyfill composites its layers with
// GL calls of its own, behind three's cached GL state), as three asks of code sharing its context.
// Read back: each eye's view straight from the layer three drew it into (layer i of the projection
// layer's colour texture), not the canvas: the polyfill's composite resamples it.
// Without multiview (the per-eye path) the session uses the polyfill too, with a side-by-side
// 'texture' projection layer, read back per eye viewport: three r187's other XR path (an
// XRWebGLLayer) throws on iwer's layer, whose framebuffer is the default one (null): WebGLState.
// drawBuffers keys a WeakMap by the framebuffer ("Invalid value used as weak map key").
import { XRDevice, metaQuest3 } from 'iwer';
import { WebGPURenderer, type ArrayCamera, type Camera, type Scene } from 'three/webgpu';
import { installRuntimeWithLayers, readXREyes, shimMultiviewAttach, type EyeImage } from '../../../examples/shared/webgpuXR.js';

export type { EyeImage };

/** WebGPURenderer's XRManager (three r187) as these pages use it: three 0.170's typings have none. */
export interface WebGPUXR {
	enabled: boolean;
	isPresenting: boolean;
	setReferenceSpaceType( type: string ): void;
	getCamera(): ArrayCamera & { isMultiViewCamera: boolean };
	setSession( session: unknown ): Promise<void>;
	getSession(): { end(): Promise<void> } | null;
	addEventListener( type: string, listener: () => void ): void;
	useMultiview(): boolean;
}

export interface MultiviewHeadset {
	device: XRDevice;
	renderer: WebGPURenderer;
	xr: WebGPUXR;
	gl: WebGL2RenderingContext;
	multiview: boolean;
	enter(): Promise<void>;
	exit(): Promise<void>;
	/** Renders `count` XR frames of scene/camera; the eyes' images of the last one are kept. */
	frames( count: number, scene: Scene, camera: Camera, record?: ( frame: number ) => void ): Promise<void>;
	/** Eye `index`'s image of the last frame, rows from the top. */
	view( index: number ): EyeImage;
	/** WebGL errors raised by three's render of a frame (reflection passes included). */
	errors: string[];
	/** WebGL errors raised between frames, outside three's render: by the polyfill's composite or iwer. */
	outsideErrors: string[];
}

export async function createMultiviewHeadset( width: number, height: number,
	options: { multiview: boolean; ipd?: number } ): Promise<MultiviewHeadset> {

	const { multiview, ipd = 0.3 } = options;
	const device = new XRDevice( metaQuest3, { stereoEnabled: true, ipd } );
	installRuntimeWithLayers( device );
	device.stereoEnabled = true;
	device.ipd = ipd;

	const canvas = document.createElement( 'canvas' );
	const gl = canvas.getContext( 'webgl2',
		{ antialias: false, preserveDrawingBuffer: true, xrCompatible: true } as WebGLContextAttributes ) as WebGL2RenderingContext;
	shimMultiviewAttach( gl );

	const renderer = new WebGPURenderer( { forceWebGL: true, multiview, antialias: false, canvas,
		context: gl } as unknown as ConstructorParameters<typeof WebGPURenderer>[ 0 ] );
	renderer.setPixelRatio( 1 );
	renderer.setSize( width, height );
	document.body.appendChild( canvas );
	await renderer.init();
	const xr = renderer.xr as unknown as WebGPUXR;
	const resetState = () => ( renderer as unknown as { resetState(): void } ).resetState();
	xr.enabled = true;
	xr.setReferenceSpaceType( 'local-floor' );

	const errors: string[] = [];
	const outsideErrors: string[] = [];
	const views: EyeImage[] = [];
	let pending: { count: number; done: () => void; scene: Scene; camera: Camera; record?: ( frame: number ) => void } | null = null;
	let frame = 0;

	function readLayers(): void {

		views.length = 0;
		views.push( ...readXREyes( renderer as unknown as { xr: unknown; resetState(): void }, gl, multiview ) );

	}

	// WebGPURenderer: the loop must be set before the session starts (XRManager takes it over then).
	await renderer.setAnimationLoop( () => {

		if ( pending === null || ! xr.isPresenting ) return;
		frame ++;
		// Errors raised since the last frame's render are the polyfill's (its composite) or iwer's, not three's.
		for ( let e = gl.getError(), i = 0; e !== 0 && i < 8; e = gl.getError(), i ++ ) {

			outsideErrors.push( `WebGL error 0x${e.toString( 16 )} before frame ${frame}` );

		}

		resetState(); // (4)
		pending.record?.( frame );
		renderer.render( pending.scene, pending.camera );
		for ( let e = gl.getError(), i = 0; e !== 0 && i < 8; e = gl.getError(), i ++ ) {

			errors.push( `WebGL error 0x${e.toString( 16 )} in frame ${frame}` );

		}

		if ( -- pending.count > 0 ) return;
		readLayers();
		const { done } = pending;
		pending = null;
		done();

	} );

	return {
		device, renderer, xr, gl, multiview, errors, outsideErrors,

		async enter() {

			const requiredFeatures = [ 'local-floor', 'layers' ];
			const session = await ( navigator as Navigator & { xr: XRSystem } ).xr.requestSession( 'immersive-vr', { requiredFeatures } );
			await xr.setSession( session );

		},

		async exit() {

			const session = xr.getSession();
			if ( ! session ) return;
			const ended = new Promise<void>( ( resolve ) => xr.addEventListener( 'sessionend', () => resolve() ) );
			await session.end();
			await ended;

		},

		frames( count, scene, camera, record ) {

			frame = 0;
			return new Promise<void>( ( done ) => {

				pending = { count, done, scene, camera, record };

			} );

		},

		view( index ) {

			return views[ index ];

		},
	};

}
