// A port of three.js's webxr_vr_sandbox example (its scene, lights and mirror, with the assets
// generated here and without its HTMLMesh GUI panel), in the emulated headset, where the mirror is
// three's `Reflector` or `StereoReflector` built from the SAME options object: the one-line swap.
// The spec compares the mirror's pixels per eye; a flat stand-in of the mirror marks where they are.
import {
	BoxGeometry, CubeTexture, DirectionalLight, Euler, Mesh, MeshBasicMaterial, MeshPhongMaterial,
	MeshStandardMaterial, PerspectiveCamera, PlaneGeometry, Quaternion, Scene, SRGBColorSpace, TorusKnotGeometry,
	type Object3D,
} from 'three';
import { Reflector, type ReflectorOptions } from 'three/examples/jsm/objects/Reflector.js';
import { StereoReflector } from 'three-local-cubemap';
import { createEmulatedHeadset } from './emulatedHeadset.js';
import { logGLErrors } from './glErrors.js';

const WIDTH = 512;
const HEIGHT = 256;

const { device, renderer } = createEmulatedHeadset( WIDTH, HEIGHT );
renderer.shadowMap.enabled = true;

/** A night sky as a cube of canvases (the example loads a milky-way cube): a gradient and seeded stars. */
function skyCube(): CubeTexture {

	let seed = 7;
	const random = () => ( seed = ( seed * 16807 ) % 2147483647 ) / 2147483647;
	const faces = Array.from( { length: 6 }, ( _, face ) => {

		const canvas = document.createElement( 'canvas' );
		canvas.width = canvas.height = 128;
		const context = canvas.getContext( '2d' ) as CanvasRenderingContext2D;
		const gradient = context.createLinearGradient( 0, 0, 0, 128 );
		gradient.addColorStop( 0, face === 2 ? '#101040' : '#202060' );
		gradient.addColorStop( 1, face === 3 ? '#301020' : '#603050' );
		context.fillStyle = gradient;
		context.fillRect( 0, 0, 128, 128 );
		for ( let i = 0; i < 60; i ++ ) {

			const v = 150 + Math.floor( random() * 105 );
			context.fillStyle = `rgb(${v},${v},${Math.min( 255, v + 30 )})`;
			context.fillRect( Math.floor( random() * 128 ), Math.floor( random() * 128 ), 2, 2 );

		}

		return canvas;

	} );
	const texture = new CubeTexture( faces as unknown as HTMLImageElement[] );
	texture.colorSpace = SRGBColorSpace;
	texture.needsUpdate = true;
	return texture;

}

const background = skyCube();
const scene = new Scene();
scene.background = background;

const camera = new PerspectiveCamera( 50, WIDTH / HEIGHT, 0.1, 10 );
camera.position.set( 0, 1.6, 2 );

// The example's torus knot (its rotation frozen at one time), base box and two coloured shadow-casting lights.
const knot = new Mesh( new TorusKnotGeometry( 0.4, 0.15, 150, 20 ),
	new MeshStandardMaterial( { roughness: 0.01, metalness: 0.2, envMap: background } ) );
knot.position.set( 0, 0.75, - 2 );
knot.rotation.set( 0.8, 2.0, 0 );
knot.castShadow = knot.receiveShadow = true;
scene.add( knot );

const base = new Mesh( new BoxGeometry( 1.5, 0.1, 1.5 ), new MeshPhongMaterial() );
base.position.set( 0, - 0.2, - 2 );
base.castShadow = base.receiveShadow = true;
scene.add( base );

for ( const [ color, x, z ] of [[ 0x8800ff, - 1, - 1.5 ], [ 0xff0000, 1, - 2.5 ]] ) {

	const light = new DirectionalLight( color, 3 );
	light.position.set( x, 1.5, z );
	light.castShadow = true;
	light.shadow.camera.zoom = 4;
	light.target.position.set( 0, 0, - 2 );
	scene.add( light, light.target );

}

const mirrorGeometry = new PlaneGeometry( 1.4, 1.4 );
// The example's frame behind the mirror, its child.
const frameGeometry = new BoxGeometry( 1.5, 1.5, 0.1 );
const frameMaterial = new MeshPhongMaterial();
const standInMaterial = new MeshBasicMaterial( { color: 0xff00ff } );

/** `stereo-shader`: StereoReflector running three's own Reflector.ReflectorShader (its shader contract). */
export type MirrorKind = 'three' | 'stereo' | 'stereo-shader' | 'stand-in';

let mirror: Mesh | null = null;

function place( object: Object3D ): void {

	object.position.set( 1, 0.5, - 3 );
	object.rotation.y = - Math.PI / 4;
	const frame = new Mesh( frameGeometry, frameMaterial );
	frame.position.z = - 0.07;
	frame.castShadow = frame.receiveShadow = true;
	object.add( frame );
	scene.add( object );

}

function disposeMirror(): void {

	if ( ! mirror ) return;
	scene.remove( mirror );
	( mirror as unknown as { dispose?: () => void } ).dispose?.();
	mirror = null;

}

// The viewer looks down to the right, at the mirror (the example starts with it in view).
{

	const q = new Quaternion().setFromEuler( new Euler( - 0.35, - 0.3, 0, 'YXZ' ) );
	device.position.set( 0, 1.6, 0 );
	device.quaternion.set( q.x, q.y, q.z, q.w );

}

function frames( count: number ): Promise<Uint8Array> {

	return new Promise( ( resolve ) => {

		let n = 0;
		renderer.setAnimationLoop( () => {

			renderer.render( scene, camera );
			const gl = renderer.getContext() as WebGL2RenderingContext;
			logGLErrors( renderer, `in frame ${n}` );
			if ( ++ n < count ) return;
			renderer.setAnimationLoop( null );
			const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
			gl.bindFramebuffer( gl.READ_FRAMEBUFFER, null );
			gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
			resolve( pixels );

		} );

	} );

}

/** The control: both eyes sample eye 0's reflection with eye 0's matrix (one texture for both eyes). */
function shareLeft( r: StereoReflector ): void {

	const pick = r.onBeforeRender.bind( r );
	r.onBeforeRender = ( ...args: Parameters<StereoReflector[ 'onBeforeRender' ]> ) => {

		pick( ...args );
		const texture = r.getEyeTexture( 0 ), matrix = r.getEyeTextureMatrix( 0 );
		if ( texture && matrix ) {

			r.material.uniforms.tDiffuse.value = texture;
			r.material.uniforms.textureMatrix.value.multiplyMatrices( matrix, r.matrixWorld );

		}

	};

}

const api = {

	async enter(): Promise<void> {

		const session = await ( navigator as Navigator & { xr: XRSystem } )
			.xr.requestSession( 'immersive-vr', { requiredFeatures: [ 'local-floor' ] } );
		await renderer.xr.setSession( session as unknown as XRSession );

	},

	/**
	 * Puts in the mirror of `kind` built from `options` (the example's own by default), renders
	 * three frames and returns the canvas of the last one (GL rows, bottom first) as base64 RGBA bytes.
	 */
	async render( kind: MirrorKind, options: ReflectorOptions & { tint?: number } | null = null, shareLeftEye = false ): Promise<string> {

		disposeMirror();
		// The example's options: a texture the size of the canvas, fractional on some phones.
		const example = options ?? { textureWidth: WIDTH * window.devicePixelRatio, textureHeight: HEIGHT * window.devicePixelRatio };
		if ( kind === 'three' ) mirror = new Reflector( mirrorGeometry, example );
		else if ( kind === 'stereo' ) mirror = new StereoReflector( mirrorGeometry, example );
		else if ( kind === 'stereo-shader' ) mirror = new StereoReflector( mirrorGeometry,
			{ ...example, shader: ( Reflector as unknown as { ReflectorShader: object } ).ReflectorShader } );
		else mirror = new Mesh( mirrorGeometry, standInMaterial );
		place( mirror );
		if ( shareLeftEye ) shareLeft( mirror as StereoReflector );
		// Base64: half a million numbers as JSON would cost more than the frames.
		const pixels = await frames( 3 );
		let binary = '';
		for ( let i = 0; i < pixels.length; i += 0x8000 ) binary += String.fromCharCode( ...pixels.subarray( i, i + 0x8000 ) );
		return btoa( binary );

	},

	/** What the StereoReflector did in the last frame, and its render target's size. */
	stereoState(): { passes: number; skipped: number; nested: number; target: number[] } | null {

		const r = mirror as StereoReflector | null;
		if ( ! r || ( r as { isStereoReflector?: boolean } ).isStereoReflector !== true ) return null;
		const target = r.getRenderTarget();
		return { ...r.info, target: [ target.width, target.height, target.samples ] };

	},

	presenting(): boolean {

		return renderer.xr.isPresenting;

	},

};

declare global {
	interface Window { __dropIn: typeof api; __dropInReady?: boolean }
}

window.__dropIn = api;
window.__dropInReady = true;
