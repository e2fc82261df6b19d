// Runs one benchmark variant in this page: fixed frames of the Ice Cave, each timed from the
// start of its render to the end of the GPU work (gl.finish plus a one-pixel read, so a
// software rasterizer has really drawn it).
import { Mesh, MeshPhysicalMaterial, PerspectiveCamera, SphereGeometry, WebGLRenderer, type Light, type MeshStandardMaterial } from 'three';
import { applyLocalCubemap } from 'three-local-cubemap';
import { XRDevice, metaQuest3 } from 'iwer';
import { createIceCave, DYNAMIC_LAYER, POOL_LAYER, type IceCave } from '../../examples/ice-cave/cave.js';
import { VARIANTS } from './variants.js';
import { caveTextureBytes, measureFrame, type FrameBudget } from '../../examples/ice-cave/budget.js';

export interface BenchRun {
	variant: string;
	/** Milliseconds per frame, one entry per repetition (each the mean of `frames` frames). */
	repetitions: number[];
	budget: FrameBudget;
}

const params = new URLSearchParams( location.search );
const width = Number( params.get( 'width' ) ?? 1280 );
const height = Number( params.get( 'height' ) ?? 720 );
const xr = params.has( 'xr' );

let device: XRDevice | null = null;
if ( xr ) {

	device = new XRDevice( metaQuest3, { stereoEnabled: true } );
	device.installRuntime( { forceInstall: true } );
	device.position.set( - 3.8, 1.6, 3.4 );
	// Face the pool: yaw so that -z points from the start towards (1, 0, -0.6).
	const yaw = Math.atan2( - ( 1.0 + 3.8 ), - ( - 0.6 - 3.4 ) );
	device.quaternion.set( 0, Math.sin( yaw / 2 ), 0, Math.cos( yaw / 2 ) );

}

const canvas = document.createElement( 'canvas' );
canvas.width = width;
canvas.height = height;
document.body.appendChild( canvas );
const renderer = new WebGLRenderer( { canvas, antialias: false } );
renderer.setPixelRatio( 1 );
renderer.setSize( width, height, false );
renderer.xr.enabled = xr;
const gl = renderer.getContext();
const pixel = new Uint8Array( 4 );

function finishFrame(): void {

	gl.finish();
	gl.readPixels( 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel );

}

/** Calls `frame` once per animation frame (the XR session's, when presenting) `count` times. */
function eachFrame( count: number, frame: () => void ): Promise<void> {

	return new Promise( ( resolve ) => {

		let n = 0;
		renderer.setAnimationLoop( () => {

			frame();
			if ( ++ n >= count ) {

				renderer.setAnimationLoop( null );
				resolve();

			}

		} );

	} );

}

async function enterXR(): Promise<void> {

	if ( renderer.xr.isPresenting ) return;
	const session = await navigator.xr!.requestSession( 'immersive-vr', { optionalFeatures: [ 'local-floor' ] } );
	renderer.xr.setReferenceSpaceType( 'local-floor' );
	await renderer.xr.setSession( session );

}

async function run( name: string, frames: number, repetitions: number ): Promise<BenchRun> {

	const variant = VARIANTS.find( ( v ) => v.name === name );
	if ( ! variant ) throw new Error( `unknown variant ${name}` );
	if ( variant.xr !== xr ) throw new Error( `variant ${name} needs a page ${variant.xr ? 'with' : 'without'} ?xr` );
	if ( xr ) await enterXR();

	const cave: IceCave = createIceCave( { renderer, techniques: variant.techniques } );
	// A variant that silently lost its technique would make every ratio a lie.
	const walls = ( cave.scene.getObjectByName( 'chamber' ) as Mesh ).material as MeshStandardMaterial;
	if ( variant.techniques.reflections !== 'none' && ! walls.envMap ) throw new Error( `variant ${name}: the cave walls have no envMap` );
	if ( variant.techniques.pool !== 'none' && ! cave.pool ) throw new Error( `variant ${name}: no pool` );
	if ( variant.pointLightShadowMap ) {

		// What a user would do without cubemap shadows: the whole cave casts into a shadow map.
		cave.scene.traverse( ( o ) => {

			o.castShadow = true;

		} );

	}

	let glass: Mesh<SphereGeometry, MeshPhysicalMaterial> | null = null;
	if ( variant.glass ) {

		// In front of the viewer, out of the capture (dynamic layer): the same object both ways.
		glass = new Mesh( new SphereGeometry( 0.6, 64, 32 ), new MeshPhysicalMaterial( { roughness: 0, metalness: 0, transmission: 1, thickness: 1.2 } ) );
		glass.position.lerpVectors( cave.start.position, cave.start.target, 0.45 );
		glass.layers.set( DYNAMIC_LAYER );
		cave.scene.add( glass );
		if ( variant.glass === 'localRefraction' ) applyLocalCubemap( glass.material, cave.probe, { refraction: { ior: 1.5, thickness: 1.2 } } );

	}

	const camera = new PerspectiveCamera( 65, width / height, 0.05, 100 );
	camera.position.copy( cave.start.position );
	camera.lookAt( cave.start.target );
	camera.layers.enable( DYNAMIC_LAYER );
	camera.layers.enable( POOL_LAYER );

	let time = 0;
	const render = () => {

		time += 1 / 60;
		cave.update( time );
		renderer.render( cave.scene, camera );

	};

	// Warm-up: compile every program, fill every target.
	await eachFrame( 3, () => {

		render();
		finishFrame();

	} );

	const results: number[] = [];
	for ( let r = 0; r < repetitions; r ++ ) {

		let total = 0;
		await eachFrame( frames, () => {

			const start = performance.now();
			render();
			finishFrame();
			total += performance.now() - start;

		} );
		results.push( total / frames );

	}

	// The demo's budget of one more frame, every pass counted.
	const lights: Light[] = [];
	cave.scene.traverse( ( o ) => {

		if ( ( o as Light ).isLight ) lights.push( o as Light );

	} );
	let budget: FrameBudget | null = null;
	await eachFrame( 1, () => {

		budget = measureFrame( renderer, render, {
			textureBytes: caveTextureBytes( cave ),
			lights,
			cubemapsRenderedPerFrame: variant.techniques.reflections === 'cubeCamera' ? 1 : 0,
		} );

	} );
	cave.dispose();
	glass?.geometry.dispose();
	glass?.material.dispose();
	return { variant: name, repetitions: results, budget: budget! };

}

declare global {
	interface Window { bench: { run: typeof run; xr: boolean } }
}

window.bench = { run, xr };
