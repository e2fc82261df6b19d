// Runs one benchmark variant in this page: fixed frames of the Ice Cave (or, with ?scene=spheres,
// of the spheres scene), each timed from the start of its render to the end of the GPU work
// (gl.finish plus a one-pixel read, so a software rasterizer has really drawn it).
import { Mesh, MeshPhysicalMaterial, PerspectiveCamera, SphereGeometry, WebGLRenderer, type Camera, type Light, type MeshStandardMaterial, type Scene } from 'three';
import { applyLocalCubemap, getLocalCubemap } from 'three-local-cubemap';
import { XRDevice, metaQuest3 } from 'iwer';
import { createIceCave, DYNAMIC_LAYER, POOL_LAYER, type IceCave } from '../../examples/ice-cave/cave.js';
import { VARIANTS, type BenchVariant } from './variants.js';
import { caveTextureBytes, measureFrame, type FrameBudget } from '../../examples/ice-cave/budget.js';
import { createSpheresBench } from './spheres.js';
import { cubeTextureBytes, eachFrame as eachFrameOf, installBench, thumbnailOf, type Prepared } from './benchLoop.js';

export type { BenchRun } from './benchLoop.js';

/** One variant's scene, whichever it is. */
interface Setup {
	scene: Scene;
	camera: Camera;
	update( time: number ): void;
	lights: Light[];
	textureBytes: number;
	cubemapsRenderedPerFrame: number;
	/** Throws unless the compiled programs carry the variant's technique (after the warm-up). */
	check?(): void;
	dispose(): void;
}

const params = new URLSearchParams( location.search );
const width = Number( params.get( 'width' ) ?? 1280 );
const height = Number( params.get( 'height' ) ?? 720 );
const xr = params.has( 'xr' );
const spheresPage = params.get( 'scene' ) === 'spheres';
/** The spheres scene's probe faces (128 by default; the smoke test's tiny run takes 32: its captures are most of its time). */
const probeResolution = Number( params.get( 'probeResolution' ) ?? 128 );

if ( xr ) {

	const device = new XRDevice( metaQuest3, { stereoEnabled: true } );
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

	return eachFrameOf( renderer, count, frame );

}

async function enterXR(): Promise<void> {

	if ( renderer.xr.isPresenting ) return;
	const session = await navigator.xr!.requestSession( 'immersive-vr', { optionalFeatures: [ 'local-floor' ] } );
	renderer.xr.setReferenceSpaceType( 'local-floor' );
	await renderer.xr.setSession( session );

}

/** A glass sphere (r 0.6) on the dynamic layer, 45 % of the way from the cave's start to its target: in view, never captured. */
function addGlass( name: string, cave: IceCave, glass: NonNullable<BenchVariant[ 'glass' ]> ): () => void {

	const geometry = new SphereGeometry( 0.6, 48, 24 );
	const material = new MeshPhysicalMaterial( { color: 0xffffff, roughness: 0, metalness: 0, transmission: 1, thickness: 1.2, ior: 1.5 } );
	if ( glass === 'local-refraction' ) applyLocalCubemap( material, cave.probe, { refraction: { ior: 1.5, thickness: 1.2 } } );
	// A variant that silently lost its technique would make every ratio a lie.
	if ( ( glass === 'local-refraction' ) !== ( getLocalCubemap( material ) === cave.probe ) ) throw new Error( `variant ${name}: the glass is not bound as it should be` );
	if ( glass === 'transmission' && ! ( material.transmission > 0 ) ) throw new Error( `variant ${name}: the glass has no transmission` );
	const sphere = new Mesh( geometry, material );
	sphere.position.lerpVectors( cave.start.position, cave.start.target, 0.45 );
	sphere.layers.set( DYNAMIC_LAYER );
	cave.scene.add( sphere );
	return () => {

		sphere.removeFromParent();
		geometry.dispose();
		material.dispose();

	};

}

function setupCave( name: string, techniques: IceCave[ 'techniques' ], pointLightShadowMap: boolean, glass?: BenchVariant[ 'glass' ] ): Setup {

	const cave: IceCave = createIceCave( { renderer, techniques } );
	const removeGlass = glass ? addGlass( name, cave, glass ) : () => {};

	// A variant that silently lost its technique would make every ratio a lie.
	const walls = ( cave.scene.getObjectByName( 'chamber' ) as Mesh ).material as MeshStandardMaterial;
	if ( techniques.reflections !== 'none' && ! walls.envMap ) throw new Error( `variant ${name}: the cave walls have no envMap` );
	if ( techniques.pool !== 'none' && ! cave.pool ) throw new Error( `variant ${name}: no pool` );
	if ( pointLightShadowMap ) {

		// What a user would do without cubemap shadows: the whole cave casts into a shadow map.
		cave.scene.traverse( ( o ) => {

			o.castShadow = true;

		} );

	}

	const camera = new PerspectiveCamera( 65, width / height, 0.05, 100 );
	camera.position.copy( cave.start.position );
	camera.lookAt( cave.start.target );
	camera.layers.enable( DYNAMIC_LAYER );
	camera.layers.enable( POOL_LAYER );

	const lights: Light[] = [];
	cave.scene.traverse( ( o ) => {

		if ( ( o as Light ).isLight ) lights.push( o as Light );

	} );
	return {
		scene: cave.scene,
		camera,
		update: ( time ) => cave.update( time ),
		lights,
		textureBytes: caveTextureBytes( cave ),
		cubemapsRenderedPerFrame: techniques.reflections === 'cubeCamera' ? 1 : 0,
		dispose: () => {

			removeGlass();
			cave.dispose();

		},
	};

}

function setupSpheres( technique: NonNullable<BenchVariant[ 'spheres' ]>, without: BenchVariant[ 'without' ] ): Setup {

	const spheres = createSpheresBench( renderer, technique, width, height, probeResolution, without );
	const { probes } = spheres;
	return {
		scene: spheres.scene,
		camera: spheres.camera,
		update: () => {},
		check: () => spheres.check(),
		lights: spheres.lights,
		textureBytes: probes.reduce( ( sum, probe ) => sum + cubeTextureBytes( probe.texture ) + cubeTextureBytes( probe.environmentTexture ),
			0 ),
		cubemapsRenderedPerFrame: 0,
		dispose: () => spheres.dispose(),
	};

}

/** The canvas in 8×8 blocks of mean RGB. */
function readThumbnail(): number[] {

	const pixels = new Uint8Array( width * height * 4 );
	gl.readPixels( 0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	return thumbnailOf( pixels, width, height );

}

function variantFor( name: string ): BenchVariant {

	const variant = VARIANTS.find( ( v ) => v.name === name );
	if ( ! variant ) throw new Error( `unknown variant ${name}` );
	if ( variant.renderer === 'webgpu' ) throw new Error( `variant ${name} runs on WebGPURenderer: bench-webgpu.html` );
	if ( variant.xr !== xr ) throw new Error( `variant ${name} needs a page ${variant.xr ? 'with' : 'without'} ?xr` );
	if ( ( variant.spheres !== undefined ) !== spheresPage ) throw new Error( `variant ${name} needs a page ${variant.spheres ? 'with' : 'without'} ?scene=spheres` );
	return variant;

}

async function build( variant: BenchVariant ): Promise<Prepared> {

	const setup = variant.spheres ? setupSpheres( variant.spheres, variant.without )
		: setupCave( variant.name, variant.techniques!, variant.pointLightShadowMap === true, variant.glass );
	const { scene, camera } = setup;

	let time = 0;
	const render = () => {

		time += 1 / 60;
		setup.update( time );
		renderer.render( scene, camera );

	};

	// Warm-up: compile every program, fill every target.
	await eachFrame( 3, () => {

		render();
		finishFrame();

	} );

	setup.check?.();

	// The demo's budget of one more frame, every pass counted.
	let budget: FrameBudget | null = null;
	let thumbnail: number[] | undefined;
	await eachFrame( 1, () => {

		budget = measureFrame( renderer, render, {
			textureBytes: setup.textureBytes,
			lights: setup.lights,
			cubemapsRenderedPerFrame: setup.cubemapsRenderedPerFrame,
		} );
		finishFrame();
		// Within the frame: the drawing buffer is not preserved past it.
		if ( variant.spheres ) thumbnail = readThumbnail();

	} );

	return { render, budget: budget!, thumbnail, dispose: () => setup.dispose() };

}

installBench( {
	setAnimationLoop: ( frame ) => renderer.setAnimationLoop( frame ),
	finishFrame,
	variantFor,
	build,
	beforePrepare: xr ? enterXR : undefined,
	xr,
} );
