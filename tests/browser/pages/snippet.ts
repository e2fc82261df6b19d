// Runs one snippet of the README or docs/ (tests/snippets/<name>.ts, ?name=<name>) exactly as written, and gives
// the test what it needs to look at its pixels: the frame kept in the drawing buffer, the scene
// and camera of its last render to the canvas, world points projected to colours.
import { Scene, Vector3, type Camera, type Material, type Mesh, type Object3D, type WebGLRenderer } from 'three';
import { getLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';

declare global {
	interface Window {
		__snippet?: SnippetProbe;
	}
}

export interface SnippetProbe {
	frames: number;
	scene: Scene | null;
	camera: Camera | null;
	error: string | null;
	/** Resolves after `count` more renders to the canvas. */
	waitFrames( count: number ): Promise<void>;
	/** The first object whose name, type or geometry type is `kind`. */
	find( kind: string ): Object3D | undefined;
	/** sRGB colour (0–255) of the canvas pixel where the world point projects. */
	colourAt( point: [ number, number, number ] ): [ number, number, number ];
	/** removeLocalCubemap on every material bound to a probe (a negative control). */
	removeProbes(): number;
}

// Keep the drawing buffer, so the last frame can be read after it was shown.
const getContext = HTMLCanvasElement.prototype.getContext as ( this: HTMLCanvasElement, type: string,
	attributes?: object ) => RenderingContext | null;
( HTMLCanvasElement.prototype as unknown as { getContext: typeof getContext } ).getContext = function ( type, attributes ) {

	return getContext.call( this, type, { ...attributes, preserveDrawingBuffer: true } );

};

const waiting: Array<{ frame: number; done: () => void }> = [];
let canvas: HTMLCanvasElement | null = null;
const probe: SnippetProbe = {
	frames: 0,
	scene: null,
	camera: null,
	error: null,
	waitFrames( count ) {

		return new Promise( ( done ) => waiting.push( { frame: probe.frames + count, done } ) );

	},
	find( kind ) {

		let found: Object3D | undefined;
		probe.scene?.traverse( ( object ) => {

			const geometryType = ( object as Mesh ).geometry?.type;
			if ( ! found && ( object.name === kind || object.type === kind || geometryType === kind ) ) found = object;

		} );
		return found;

	},
	colourAt( point ) {

		const p = new Vector3( ...point ).project( probe.camera as Camera );
		const width = canvas!.width, height = canvas!.height;
		const x = Math.round( ( p.x + 1 ) / 2 * width ), y = Math.round( ( 1 - p.y ) / 2 * height );
		const copy = document.createElement( 'canvas' );
		copy.width = width;
		copy.height = height;
		const context = copy.getContext( '2d' ) as CanvasRenderingContext2D;
		context.drawImage( canvas!, 0, 0 );
		const [ r, g, b ] = context.getImageData( Math.min( Math.max( x, 0 ), width - 1 ), Math.min( Math.max( y, 0 ), height - 1 ), 1, 1 ).data;
		return [ r, g, b ];

	},
	removeProbes() {

		const materials = new Set<Material>();
		probe.scene?.traverse( ( object ) => {

			const material = ( object as Mesh ).material;
			for ( const m of Array.isArray( material ) ? material : material ? [ material ] : [] ) if ( getLocalCubemap( m ) ) materials.add( m );

		} );
		for ( const m of materials ) removeLocalCubemap( m );
		return materials.size;

	},
};
window.__snippet = probe;

// Count the renders to the canvas (not the captures and passes into render targets). three
// defines WebGLRenderer's methods per instance, so the hook is the scene's onAfterRender, which
// every Scene inherits unless it sets its own.
Scene.prototype.onAfterRender = function ( renderer: WebGLRenderer, scene: Object3D, camera: Camera ) {

	if ( renderer.getRenderTarget() !== null ) return;
	canvas = renderer.domElement;
	probe.scene = scene as Scene;
	probe.camera = camera;
	probe.frames ++;
	for ( const wait of waiting.splice( 0 ) ) {

		if ( probe.frames >= wait.frame ) wait.done();
		else waiting.push( wait );

	}

};

const name = new URLSearchParams( location.search ).get( 'name' ) ?? '';
import( `../../snippets/${name}.ts` ).catch( ( error: Error ) => {

	probe.error = String( error?.stack ?? error );
	console.error( probe.error );

} );
