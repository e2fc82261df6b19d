// WebXR on WebGPURenderer's WebGL2 backend with iwer's emulated Quest 3, multiview included.
//
// Multiview (OVR_multiview2, both eyes in one draw) in three r187 needs the WebXR Layers API: a
// projection layer with textureType 'texture-array'. A desktop browser has no XR runtime, so the
// emulation is iwer 2.5 with its layers polyfill, and three workarounds stand between the
// polyfill and three (the fourth, renderer.resetState() before each XR frame's render, is the
// caller's: the polyfill composites its layers with GL calls of its own behind three's cached state):
//  1. iwer's installRuntime( { polyfillLayers: true } ) injects the polyfill's XRWebGLBinding and
//     then overwrites it with its own (which has no createProjectionLayer): a setter on
//     window.XRWebGLBinding catches the polyfill's class while installRuntime runs, and it is put back.
//  2. The polyfill reports a texture-array layer's textureWidth as the base layer's full width (both
//     eyes side by side) while each layer is one eye wide; the Layers spec's textureWidth is the
//     layer's. Without the fix three sizes its XR target twice too wide and draws half of each view.
//  3. three r187's WebGL backend attaches multiview targets with framebufferTextureMultisampleMultiviewOVR
//     (the Quest browser's OCULUS_multiview method); desktop Chromium's OVR_multiview2 has only
//     framebufferTextureMultiviewOVR. The shim forwards sample count 0 to it, and refuses others.
// Used by examples/webgpu (?emulate) and the multiview test pages (tests/browser/pages/multiviewHeadset.ts).
import type { XRDevice } from 'iwer';

type AnyClass = { name?: string; prototype: Record<string, unknown> };

/** Installs iwer's runtime with the layers polyfill's XRWebGLBinding kept (1) and its textureWidth fixed (2). */
export function installRuntimeWithLayers( device: XRDevice ): void {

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

		device.installRuntime( { forceInstall: true, polyfillLayers: true } ); // Chromium has a native navigator.xr: replace it

	} finally {

		delete global.XRWebGLBinding;

	}

	if ( polyfill === null ) throw new Error( 'webgpuXR: iwer did not inject the layers polyfill\'s XRWebGLBinding' );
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
export function shimMultiviewAttach( gl: WebGL2RenderingContext ): void {

	type Multiview = Record<string, unknown> & { framebufferTextureMultiviewOVR: ( ...args: unknown[] ) => void };
	const ext = gl.getExtension( 'OVR_multiview2' ) as Multiview | null;
	if ( ! ext || ext.framebufferTextureMultisampleMultiviewOVR ) return;
	ext.framebufferTextureMultisampleMultiviewOVR = ( target: number, attachment: number, texture: WebGLTexture, level: number,
		samples: number, baseView: number, views: number ) => {

		if ( samples !== 0 ) throw new Error( `webgpuXR: desktop Chromium has no multisampled multiview (asked for ${samples} samples)` );
		ext.framebufferTextureMultiviewOVR( target, attachment, texture, level, baseView, views );

	};

}

export interface EyeImage { width: number; height: number; data: Uint8Array }

interface XRInternals {
	_glProjLayer: { colorTextures: WebGLTexture[] } | null;
	getCamera(): { cameras: Array<{ viewport: { x: number; y: number; z: number; w: number } }> };
}

/**
 * Each eye's view of the last XR frame, read straight from the projection layer three drew it
 * into (layer i of a texture-array layer under multiview, else eye i's viewport of a side-by-side
 * layer), rows from the top. Not the canvas: the polyfill's composite resamples it. Leaves three's
 * cached GL state reset (call it after the frame's render, inside the XR frame).
 */
export function readXREyes( renderer: { xr: unknown; resetState(): void }, gl: WebGL2RenderingContext, multiview: boolean ): EyeImage[] {

	const xr = renderer.xr as XRInternals;
	const layer = xr._glProjLayer;
	if ( ! layer ) throw new Error( 'webgpuXR: no projection layer to read (is the session on the Layers API?)' );
	const framebuffer = gl.createFramebuffer();
	const eyes: EyeImage[] = [];
	for ( const [ i, camera ] of xr.getCamera().cameras.entries() ) {

		const { x, y, z: w, w: h } = camera.viewport;
		gl.bindFramebuffer( gl.READ_FRAMEBUFFER, framebuffer );
		if ( multiview ) gl.framebufferTextureLayer( gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, layer.colorTextures[ 0 ], 0, i );
		else gl.framebufferTexture2D( gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, layer.colorTextures[ 0 ], 0 );
		const rows = new Uint8Array( w * h * 4 );
		gl.readPixels( x, y, w, h, gl.RGBA, gl.UNSIGNED_BYTE, rows );
		// GL rows run from the bottom.
		const data = new Uint8Array( w * h * 4 );
		for ( let r = 0; r < h; r ++ ) data.set( rows.subarray( ( h - 1 - r ) * w * 4, ( h - r ) * w * 4 ), r * w * 4 );
		eyes.push( { width: w, height: h, data } );

	}

	gl.bindFramebuffer( gl.READ_FRAMEBUFFER, null );
	gl.deleteFramebuffer( framebuffer );
	renderer.resetState(); // three's cached state no longer knows what is bound
	return eyes;

}
