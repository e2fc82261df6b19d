// A headless WebXR headset for WebGPURenderer's WebGL2 backend, with or without multiview.
//
// Multiview (OVR_multiview2, both eyes in one draw) in three r187 needs the WebXR Layers API: a
// projection layer with textureType 'texture-array'. Chromium headless has no XR runtime, so this
// uses iwer 2.5 (Quest 3) with its layers polyfill, and works around four things that stand
// between the polyfill and three — all in this file, none in the package:
//  1. iwer's installRuntime( { polyfillLayers: true } ) injects the polyfill's XRWebGLBinding and
//     then overwrites it with its own (which has no createProjectionLayer): a setter on
//     window.XRWebGLBinding catches the polyfill's class while installRuntime runs, and it is put back.
//  2. The polyfill reports a texture-array layer's textureWidth as the base layer's full width (both
//     eyes side by side) while each layer is one eye wide; the Layers spec's textureWidth is the
//     layer's. Without the fix three sizes its XR target twice too wide and draws half of each view.
//  3. three r187's WebGL backend attaches multiview targets with framebufferTextureMultisampleMultiviewOVR
//     (the Quest browser's OCULUS_multiview method); desktop Chromium's OVR_multiview2 has only
//     framebufferTextureMultiviewOVR. The shim forwards sample count 0 to it, and refuses others.
//  4. The polyfill composites its layers with GL calls of its own after each frame, behind three's
//     cached GL state: renderer.resetState() before each frame's render, as three asks of code that
//     shares its context.
// Read back: each eye's view straight from the layer three drew it into (layer i of the projection
// layer's colour texture), not the canvas: the polyfill's composite resamples it.
// Without multiview (the per-eye path) the session uses the polyfill too, with a side-by-side
// 'texture' projection layer, read back per eye viewport: three r187's other XR path (an
// XRWebGLLayer) throws on iwer's layer, whose framebuffer is the default one (null): WebGLState.
// drawBuffers keys a WeakMap by the framebuffer ("Invalid value used as weak map key").
import { XRDevice, metaQuest3 } from 'iwer';
import { WebGPURenderer, type ArrayCamera, type Camera, type Scene } from 'three/webgpu';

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

export interface EyeImage { width: number; height: number; data: Uint8Array }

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

type AnyClass = { name?: string; prototype: Record<string, unknown> };

/** Installs iwer; with `layers`, keeps the layers polyfill's XRWebGLBinding (1) and fixes its textureWidth (2). */
function installRuntime( device: XRDevice, layers: boolean ): void {

	if ( ! layers ) {

		device.installRuntime( { forceInstall: true } );
		return;

	}

	const global = window as unknown as Record<string, unknown>;
	let current = global.XRWebGLBinding;
	let polyfill: AnyClass | null = null;
	Object.defineProperty( window, 'XRWebGLBinding', {
		configurable: true,
		get: () => current,
		set: ( value: AnyClass ) => {

			if ( value?.name === 'XRWebGLBindingPolyfill' ) polyfill = value;
			current = value;

		},
	} );

	try {

		device.installRuntime( { forceInstall: true, polyfillLayers: true } );

	} finally {

		delete global.XRWebGLBinding;

	}

	if ( polyfill === null ) throw new Error( 'multiviewHeadset: iwer did not inject the layers polyfill\'s XRWebGLBinding' );
	const binding = polyfill as AnyClass;
	global.XRWebGLBinding = binding;

	const create = binding.prototype.createProjectionLayer as ( init?: { textureType?: string } ) => { textureWidth: number };
	binding.prototype.createProjectionLayer = function ( this: unknown, init?: { textureType?: string } ) {

		const layer = create.call( this, init );
		if ( init?.textureType === 'texture-array' ) layer.textureWidth /= 2;
		return layer;

	};

}

/** (3): three r187 attaches multiview targets with OCULUS_multiview's method. */
function shimMultiviewAttach( gl: WebGL2RenderingContext ): void {

	const ext = gl.getExtension( 'OVR_multiview2' ) as ( Record<string, unknown> & { framebufferTextureMultiviewOVR: ( ...args: unknown[] ) => void } ) | null;
	if ( ! ext || ext.framebufferTextureMultisampleMultiviewOVR ) return;
	ext.framebufferTextureMultisampleMultiviewOVR = ( target: number, attachment: number, texture: WebGLTexture, level: number, samples: number, baseView: number, views: number ) => {

		if ( samples !== 0 ) throw new Error( `multiviewHeadset: desktop Chromium has no multisampled multiview (asked for ${samples} samples)` );
		ext.framebufferTextureMultiviewOVR( target, attachment, texture, level, baseView, views );

	};

}

export async function createMultiviewHeadset( width: number, height: number, options: { multiview: boolean; ipd?: number } ): Promise<MultiviewHeadset> {

	const { multiview, ipd = 0.3 } = options;
	const device = new XRDevice( metaQuest3, { stereoEnabled: true, ipd } );
	installRuntime( device, true );
	device.stereoEnabled = true;
	device.ipd = ipd;

	const canvas = document.createElement( 'canvas' );
	const gl = canvas.getContext( 'webgl2', { antialias: false, preserveDrawingBuffer: true, xrCompatible: true } as WebGLContextAttributes ) as WebGL2RenderingContext;
	shimMultiviewAttach( gl );

	const renderer = new WebGPURenderer( { forceWebGL: true, multiview, antialias: false, canvas, context: gl } as unknown as ConstructorParameters<typeof WebGPURenderer>[ 0 ] );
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
	const readFramebuffer = gl.createFramebuffer();

	function readLayers(): void {

		const layer = ( xr as unknown as { _glProjLayer: { colorTextures: WebGLTexture[] } } )._glProjLayer;
		const cameras = xr.getCamera().cameras as Array<Camera & { viewport: { x: number; y: number; z: number; w: number } }>;
		views.length = 0;
		for ( let i = 0; i < cameras.length; i ++ ) {

			const { x, y, z: w, w: h } = cameras[ i ].viewport;
			const texture = layer.colorTextures[ 0 ];
			gl.bindFramebuffer( gl.READ_FRAMEBUFFER, readFramebuffer );
			if ( multiview ) gl.framebufferTextureLayer( gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, texture, 0, i );
			else gl.framebufferTexture2D( gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0 );

			const rows = new Uint8Array( w * h * 4 );
			gl.readPixels( x, y, w, h, gl.RGBA, gl.UNSIGNED_BYTE, rows );
			// GL rows run from the bottom.
			const data = new Uint8Array( w * h * 4 );
			for ( let r = 0; r < h; r ++ ) data.set( rows.subarray( ( h - 1 - r ) * w * 4, ( h - r ) * w * 4 ), r * w * 4 );
			views.push( { width: w, height: h, data } );

		}

		gl.bindFramebuffer( gl.READ_FRAMEBUFFER, null );
		// three's cached state no longer knows what is bound.
		resetState();

	}

	// WebGPURenderer: the loop must be set before the session starts (XRManager takes it over then).
	await renderer.setAnimationLoop( () => {

		if ( pending === null || ! xr.isPresenting ) return;
		frame ++;
		// Errors raised since the last frame's render are the polyfill's (its composite) or iwer's, not three's.
		for ( let e = gl.getError(), i = 0; e !== 0 && i < 8; e = gl.getError(), i ++ ) outsideErrors.push( `WebGL error 0x${e.toString( 16 )} before frame ${frame}` );
		resetState(); // (4)
		pending.record?.( frame );
		renderer.render( pending.scene, pending.camera );
		for ( let e = gl.getError(), i = 0; e !== 0 && i < 8; e = gl.getError(), i ++ ) errors.push( `WebGL error 0x${e.toString( 16 )} in frame ${frame}` );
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
