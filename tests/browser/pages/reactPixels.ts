// What the React pages share: drawing buffers kept (to read a frame after it was shown), renders
// to each canvas counted, the probes the components capture recorded, and frames compared.
import { Scene, type Camera, type Object3D, type WebGLRenderer } from 'three';
import { LocalCubemap } from 'three-local-cubemap';

type GetContext = ( this: HTMLCanvasElement, type: string, attributes?: object ) => RenderingContext | null;
const getContext = HTMLCanvasElement.prototype.getContext as GetContext;
( HTMLCanvasElement.prototype as unknown as { getContext: typeof getContext } ).getContext = function ( type, attributes ) {

	return getContext.call( this, type, { ...attributes, preserveDrawingBuffer: true } );

};

/** Renders to each canvas so far (not the captures and passes into render targets). */
const frames = new Map<HTMLCanvasElement, number>();
const renderers = new Map<HTMLCanvasElement, WebGLRenderer>();
Scene.prototype.onAfterRender = function ( renderer: WebGLRenderer, _scene: Object3D, _camera: Camera ) {

	if ( renderer.getRenderTarget() !== null ) return;
	frames.set( renderer.domElement, ( frames.get( renderer.domElement ) ?? 0 ) + 1 );
	renderers.set( renderer.domElement, renderer );

};

/** Every capture() of a probe: which, with which renderer. */
export const captures: Array<{ probe: LocalCubemap; renderer: WebGLRenderer }> = [];
const capture = LocalCubemap.prototype.capture;
LocalCubemap.prototype.capture = function ( this: LocalCubemap, renderer: WebGLRenderer, ...rest: [ Object3D ] ) {

	captures.push( { probe: this, renderer } );
	return capture.call( this, renderer, ...rest );

};

export const rendererOf = ( canvas: HTMLCanvasElement ): WebGLRenderer | undefined => renderers.get( canvas );

/**
 * Waits until the canvas `pick` finds has had `count` more renders; gives up after `patience`
 * animation frames (the test pages freeze the clock).
 */
export async function waitFrames( pick: () => HTMLCanvasElement | null | undefined, count: number,
	patience = 3000 ): Promise<HTMLCanvasElement> {

	let canvas = pick();
	const from = canvas ? frames.get( canvas ) ?? 0 : 0;
	for ( let waited = 0; ; waited ++ ) {

		canvas = pick();
		if ( canvas && ( frames.get( canvas ) ?? 0 ) >= from + count ) return canvas;
		if ( waited > patience ) throw new Error( `waited ${patience} animation frames for ${count} renders` );
		await new Promise( ( done ) => requestAnimationFrame( done ) );

	}

}

/** The canvas's pixels as shown (RGBA, top row first). */
export function pixelsOf( canvas: HTMLCanvasElement ): Uint8ClampedArray {

	const copy = document.createElement( 'canvas' );
	copy.width = canvas.width;
	copy.height = canvas.height;
	const context = copy.getContext( '2d' ) as CanvasRenderingContext2D;
	context.drawImage( canvas, 0, 0 );
	return context.getImageData( 0, 0, canvas.width, canvas.height ).data;

}

export interface FrameDifference {
	/** The largest difference of a colour channel, 0–255. */
	max: number;
	/** Pixels where a channel differs by more than 1/255. */
	over: number;
	pixels: number;
}

/** How far two frames of the same size are apart (alpha left out: the R3F canvas has one, three's default none). */
export function compareFrames( a: Uint8ClampedArray, b: Uint8ClampedArray ): FrameDifference {

	if ( a.length !== b.length ) throw new Error( `frames of different sizes: ${a.length / 4} and ${b.length / 4} pixels` );
	let max = 0, over = 0;
	for ( let i = 0; i < a.length; i += 4 ) {

		const d = Math.max( Math.abs( a[ i ] - b[ i ] ), Math.abs( a[ i + 1 ] - b[ i + 1 ] ), Math.abs( a[ i + 2 ] - b[ i + 2 ] ) );
		if ( d > max ) max = d;
		if ( d > 1 ) over ++;

	}

	return { max, over, pixels: a.length / 4 };

}

/** A hash of a frame (to tell frames apart without carrying their pixels). */
export function frameHash( pixels: Uint8ClampedArray ): string {

	let h = 2166136261;
	for ( let i = 0; i < pixels.length; i ++ ) h = Math.imul( h ^ pixels[ i ], 16777619 );
	return ( h >>> 0 ).toString( 16 );

}
