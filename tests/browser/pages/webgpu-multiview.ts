// Test page for the WebGPU StereoReflector in an emulated headset (iwer, Quest 3, IPD 0.3 m,
// fixed pose), WebGPURenderer on its WebGL2 backend: ?multiview=1 (default) draws both eyes in one
// multiview pass, ?multiview=0 eye by eye. The spec drives it through window.__mvTest.
import { ArrayCamera, BoxGeometry, Color, Layers, Matrix4, Mesh, MeshBasicNodeMaterial, PerspectiveCamera, PlaneGeometry, RenderTarget,
	Scene, SphereGeometry, Vector3, Vector4 } from 'three/webgpu';
import { uint } from 'three/tsl';
import { StereoReflector } from '../../../src/webgpu/xr/index.js';
import { createMultiviewHeadset } from './multiviewHeadset.js';

const WIDTH = 512;
const HEIGHT = 256;
/** The marker's layer: only the reflection sees it. */
const MARKER_LAYER = 3;

/** v ↦ 1 − v, projective: undoes the fix's flip (the row check's negative control). */
const FLIP_V = new Matrix4().set( 1, 0, 0, 0, 0, - 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1 );
/** Whether the mirror samples with the texture matrices of before the fix (v up on the WebGL2 backend). */
let textureMatrixBeforeFix = false;

const multiview = new URLSearchParams( location.search ).get( 'multiview' ) !== '0';
const headset = await createMultiviewHeadset( WIDTH, HEIGHT, { multiview } );
const { device, renderer, xr, gl } = headset;
( window as unknown as { __headset: unknown } ).__headset = headset;

const camera = new PerspectiveCamera( 90, WIDTH / HEIGHT, 0.05, 100 );
let scene = new Scene();
let reflector: StereoReflector | null = null;
let disposeScene: () => void = () => {};

export type MirrorPlacement = 'front' | 'behind' | 'backfacing' | 'none';

device.position.set( 0, 1.6, 2 );
device.quaternion.set( 0, 0, 0, 1 );
camera.position.set( 0, 1.6, 2 );
camera.updateMatrixWorld();

/**
 * A vertical mirror at z = 0 and a red marker in front of it that only the reflection sees.
 * `clutter` small boxes between the viewer and the mirror (the benchmark's draw calls), seen directly and reflected.
 */
function build( placement: MirrorPlacement, clutter = 0 ): void {

	disposeScene();
	scene = new Scene();
	scene.background = new Color( 0x000000 );

	const marker = new Mesh( new SphereGeometry( 0.08, 24, 12 ), new MeshBasicNodeMaterial( { color: 0xff0000 } ) );
	marker.position.set( 0.27, 1.53, 1.2 );
	marker.layers.set( MARKER_LAYER );
	marker.name = 'marker';
	scene.add( marker );

	const wall = new Mesh( new PlaneGeometry( 8, 6 ), new MeshBasicNodeMaterial( { color: 0x202040 } ) );
	wall.position.set( 0, 1.6, 5 );
	wall.rotation.y = Math.PI;
	scene.add( wall );

	const boxGeometry = new BoxGeometry( 0.04, 0.04, 0.04 );
	const boxMaterial = new MeshBasicNodeMaterial( { color: 0x30a040 } );
	for ( let i = 0; i < clutter; i ++ ) {

		const box = new Mesh( boxGeometry, boxMaterial );
		// A 20-wide grid, low in the view, clear of the marker's reflection.
		box.position.set( - 1.2 + ( i % 20 ) * 0.12, 0.9 + Math.floor( i / 20 ) * 0.06, 0.6 );
		scene.add( box );

	}

	const layers = new Layers();
	layers.enable( MARKER_LAYER );
	const geometry = new PlaneGeometry( 6, 4 );
	const mirror = reflector = new StereoReflector( geometry, { resolutionScale: 1, layers, tint: 0xffffff } );
	mirror.position.set( 0, 1.6, placement === 'behind' ? 8 : 0 );
	if ( placement !== 'front' ) mirror.rotation.y = Math.PI; // behind: faces the viewer's back; backfacing: the viewer is behind its plane
	mirror.name = 'mirror';
	if ( placement !== 'none' ) scene.add( mirror );

	// The row check's negative control: after the mirror writes eye i's texture matrix, flip its v
	// back (FLIP_V is its own inverse), which is the matrix of before the fix on this backend.
	const internals = mirror as unknown as { poseEye( eye: unknown, index: number,
		...rest: unknown[] ): void; uniforms: { matrices: Matrix4[] } };
	const poseEye = internals.poseEye.bind( mirror );
	internals.poseEye = ( eye, index, ...rest ) => {

		poseEye( eye, index, ...rest );
		if ( textureMatrixBeforeFix ) internals.uniforms.matrices[ index ].premultiply( FLIP_V );

	};

	disposeScene = () => {

		marker.geometry.dispose();
		marker.material.dispose();
		wall.geometry.dispose();
		wall.material.dispose();
		boxGeometry.dispose();
		boxMaterial.dispose();
		geometry.dispose();
		mirror.dispose();
		scene.remove( mirror );

	};

}

/** Draw calls into the reflection's own target, counted while frames() records. */
let reflectionDraws = 0;
let counting = false;
{

	for ( const name of [ 'drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced' ] as const ) {

		const original = ( gl[ name ] as ( ...args: unknown[] ) => void ).bind( gl );
		( gl as unknown as Record<string, unknown> )[ name ] = ( ...args: unknown[] ) => {

			if ( counting && reflector !== null && gl.getParameter( gl.DRAW_FRAMEBUFFER_BINDING ) !== null ) {

				const target = ( renderer.backend as unknown as { get( o: object ): { textureGPU?: WebGLTexture } } )
					.get( reflector.getRenderTarget().texture ).textureGPU;
				if ( target !== undefined && gl.getFramebufferAttachmentParameter( gl.DRAW_FRAMEBUFFER, gl.COLOR_ATTACHMENT0,
					gl.FRAMEBUFFER_ATTACHMENT_OBJECT_NAME ) === target ) reflectionDraws ++;

			}

			original( ...args );

		};

	}

}

/**
 * The second harness, no session: an ArrayCamera flagged multiview (two eyes 0.3 m apart, as the
 * headset's) rendered into a two-layer multiview target set as the renderer's output target, which
 * is what makes three build multiview shaders. Only the attach shim of multiviewHeadset.ts is in play.
 */
const offlineImages: Array<{ width: number; height: number; data: Uint8Array }> = [];
let offlineEyes: Array<{ projection: number[]; view: number[]; viewport: number[] }> = [];

function renderOffline(): void {

	// What the polyfill's composite left pending since the last frame is not this render's.
	for ( let e = gl.getError(), i = 0; e !== 0 && i < 8; e = gl.getError(), i ++ ) {

		headset.outsideErrors.push( `WebGL error 0x${e.toString( 16 )} before the offline multiview render` );

	}

	const size = 256;
	const target = new RenderTarget( size, size, { depth: 2, multiview: true } as ConstructorParameters<typeof RenderTarget>[ 2 ] );
	const cameras = [ - 0.15, 0.15 ].map( ( x ) => {

		const eye = new PerspectiveCamera( 90, 1, 0.05, 100 );
		eye.position.set( x, 1.6, 2 );
		eye.viewport = new Vector4( 0, 0, size, size );
		eye.updateMatrixWorld();
		return eye;

	} );
	const array = new ArrayCamera( cameras );
	( array as unknown as { isMultiViewCamera: boolean } ).isMultiViewCamera = true;
	array.position.copy( cameras[ 0 ].position );
	array.projectionMatrix.copy( cameras[ 0 ].projectionMatrix );
	array.updateMatrixWorld();

	const output = renderer as unknown as {
		setOutputRenderTarget( t: RenderTarget | null ): void; getOutputRenderTarget(): RenderTarget | null;
	};
	const previous = output.getOutputRenderTarget();
	output.setOutputRenderTarget( target );
	renderer.setRenderTarget( target );
	renderer.render( scene, array );
	renderer.setRenderTarget( null );
	output.setOutputRenderTarget( previous );

	const texture = ( renderer.backend as unknown as { get( o: object ): { textureGPU: WebGLTexture } } ).get( target.texture ).textureGPU;
	const framebuffer = gl.createFramebuffer();
	gl.bindFramebuffer( gl.READ_FRAMEBUFFER, framebuffer );
	offlineImages.length = 0;
	for ( let i = 0; i < 2; i ++ ) {

		gl.framebufferTextureLayer( gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, texture, 0, i );
		const rows = new Uint8Array( size * size * 4 );
		gl.readPixels( 0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, rows );
		const data = new Uint8Array( size * size * 4 );
		for ( let r = 0; r < size; r ++ ) data.set( rows.subarray( ( size - 1 - r ) * size * 4, ( size - r ) * size * 4 ), r * size * 4 );
		offlineImages.push( { width: size, height: size, data } );

	}

	gl.bindFramebuffer( gl.READ_FRAMEBUFFER, null );
	gl.deleteFramebuffer( framebuffer );
	( renderer as unknown as { resetState(): void } ).resetState();
	for ( let e = gl.getError(), i = 0; e !== 0 && i < 8; e = gl.getError(), i ++ ) {

		headset.errors.push( `WebGL error 0x${e.toString( 16 )} in the offline multiview render` );

	}

	offlineEyes = cameras.map( ( c ) => ( { projection: c.projectionMatrix.toArray(), view: c.matrixWorldInverse.toArray(),
		viewport: [ 0, 0, size, size ] } ) );
	target.dispose();

}

function toBase64( data: Uint8Array ): string {

	let s = '';
	for ( let i = 0; i < data.length; i += 0x8000 ) s += String.fromCharCode( ...data.subarray( i, i + 0x8000 ) );
	return btoa( s );

}

function memory(): Record<string, number> {

	return { ...( renderer.info.memory as unknown as Record<string, number> ) };

}

const api = {

	multiview,
	build,
	enter: () => headset.enter(),
	exit: () => headset.exit(),
	inSession: () => xr.isPresenting,

	/** Renders `count` frames; counts reflection draws in the last one. */
	async frames( count: number ): Promise<{ reflectionDraws: number }> {

		reflectionDraws = 0;
		await headset.frames( count, scene, camera, ( frame ) => {

			counting = frame === count;

		} );
		counting = false;
		return { reflectionDraws };

	},

	/** The benchmark: wall-clock ms per frame over `count` frames (after one warm-up frame), and the draw calls of the last. */
	async measure( count: number ): Promise<{ wallMs: number; drawCalls: number }> {

		await headset.frames( 1, scene, camera );
		const t0 = performance.now();
		await headset.frames( count, scene, camera );
		const wallMs = ( performance.now() - t0 ) / count;
		return { wallMs, drawCalls: renderer.info.render.drawCalls };

	},

	/** The second harness (no session): renders the scene once with a multiview ArrayCamera into a multiview target. */
	offline(): { eyes: typeof offlineEyes; info: StereoReflector[ 'info' ] | null } {

		renderOffline();
		return { eyes: offlineEyes, info: reflector ? { ...reflector.info } : null };

	},

	offlineView( index: number ): { width: number; height: number; data: string } {

		const image = offlineImages[ index ];
		return { width: image.width, height: image.height, data: toBase64( image.data ) };

	},

	/** Eye `index`'s image of the last frame: RGBA rows from the top, base64. */
	view( index: number ): { width: number; height: number; data: string } {

		const image = headset.view( index );
		return { width: image.width, height: image.height, data: toBase64( image.data ) };

	},

	/** What three set up for the session, the facts the multiview path rests on. */
	xrState(): { useMultiview: boolean; targetDepth: number; targetMultiview: boolean; multiViewCamera: boolean; hasFeature: boolean } {

		const xrTarget = ( xr as unknown as { _xrRenderTarget: { depth: number; multiview: boolean } } )._xrRenderTarget;
		return {
			useMultiview: xr.useMultiview(),
			targetDepth: xrTarget.depth,
			targetMultiview: xrTarget.multiview,
			multiViewCamera: xr.getCamera().isMultiViewCamera,
			hasFeature: ( renderer as unknown as { hasFeature( name: string ): boolean } ).hasFeature( 'OVR_multiview2' ),
		};

	},

	/** Each eye's camera; viewport relative to the eye's own image. */
	eyes(): Array<{ projection: number[]; view: number[]; viewport: number[] }> {

		return xr.getCamera().cameras.map( ( c ) => {

			const v = ( c as unknown as { viewport: { z: number; w: number } } ).viewport;
			return { projection: c.projectionMatrix.toArray(), view: c.matrixWorldInverse.toArray(), viewport: [ 0, 0, v.z, v.w ] };

		} );

	},

	mirrorPlane(): number[] {

		const mirror = scene.getObjectByName( 'mirror' ) as Mesh;
		mirror.updateMatrixWorld();
		const n = new Vector3( 0, 0, 1 ).transformDirection( mirror.matrixWorld );
		const p = new Vector3().setFromMatrixPosition( mirror.matrixWorld );
		return [ n.x, n.y, n.z, - n.dot( p ) ];

	},

	markerPosition(): number[] {

		return ( scene.getObjectByName( 'marker' ) as Mesh ).position.toArray();

	},

	/** The negative control: every eye samples layer 0 with eye 0's texture matrix. */
	shareLeftLayer( on: boolean ): void {

		( reflector as StereoReflector ).viewIndexNode = on ? uint( 0 ) : null;

	},

	/** The row check's negative control: the texture matrices of before the fix (rows mirrored about the centre row). */
	textureMatrixBeforeFix( on: boolean ): void {

		textureMatrixBeforeFix = on;

	},

	info() {

		return reflector ? { ...reflector.info } : null;

	},

	memory,

	/** Disposes the scene (mirror included) and returns the renderer's memory info after one more frame. */
	async disposeAll(): Promise<Record<string, number>> {

		disposeScene();
		disposeScene = () => {};

		reflector = null;
		scene = new Scene();
		await headset.frames( 1, scene, camera );
		return memory();

	},

	errors: () => headset.errors,
	outsideErrors: () => headset.outsideErrors,

};

declare global {
	interface Window { __mvTest: typeof api; __mvTestReady: boolean }
}

window.__mvTest = api;
window.__mvTestReady = true;
