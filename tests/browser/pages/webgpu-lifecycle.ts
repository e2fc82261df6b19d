// The lifecycle of three-local-cubemap/webgpu on WebGPURenderer (WebGL2 backend): moving or turning
// the probe changes uniforms only (no node build, no program), the image follows the move, and
// unbinding plus disposing returns renderer.info.memory to where it started.
import { Box3, Matrix4, Mesh, MixOperation, Scene, SphereGeometry, UnsignedByteType, Vector3, type Material } from 'three';
import {
	MeshBasicNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial, MeshPhysicalNodeMaterial, MeshStandardNodeMaterial,
	PerspectiveCamera, RenderTarget, WebGPURenderer,
} from 'three/webgpu';
import { cubeTexture, vec3 } from 'three/tsl';
import { LocalCubemap, applyLocalCubemap, getLocalCubemap, removeLocalCubemap, type LocalCubemapNodeMaterial } from 'three-local-cubemap/webgpu';
import { buildWalls } from './checkerRoomWalls.js';

export interface NodeLifecycleResult {
	/** renderer.info.memory before anything of the package, and after it was all unbound and disposed. */
	memoryBefore: Record<string, number>;
	memoryAfter: Record<string, number>;
	/** Programs and node builds (material setup() calls) once bound, and after the moves. */
	programsBound: number;
	programsMoved: number;
	buildsBound: number;
	/** After the move (uniforms only), and after the turn (an aligned box turned oriented: the PBR lookups' fast path goes). */
	buildsAfterMove: number;
	buildsMoved: number;
	/** The bound Standard and Physical materials, which the turn rebuilds once each. */
	pbrMaterials: number;
	/** Mean |Δ| of the image (0–255) between before and after each move: the move must show. */
	moveChange: number;
	turnChange: number;
	/** Mean |Δ| between the image before binding and after removeLocalCubemap: 0 when the restore is exact. */
	restoreChange: number;
	/** renderer.info.memory.uniformBuffers after each of three more bind/unbind cycles. */
	uniformBuffersPerCycle: number[];
	/**
	 * GL errors of a capture seeing the bound materials (none: they sample a stand-in), and of the control (a mesh sampling the texture
	 * itself).
	 */
	feedbackErrors: number[];
	controlErrors: number[];
	/** What disposing a probe with a material still bound did. */
	disposeWarnings: number;
	unboundOnDispose: boolean;
}

declare global {
	interface Window { runNodeLifecycle: () => Promise<NodeLifecycleResult> }
}

const SIZE = 96;
const renderer = new WebGPURenderer( { forceWebGL: true, antialias: false } );
renderer.setSize( SIZE, SIZE );
document.body.appendChild( renderer.domElement );

function memory(): Record<string, number> {

	return { ...( renderer.info.memory as unknown as Record<string, number> ) };

}

async function snapshot( scene: Scene, camera: PerspectiveCamera, target: RenderTarget ): Promise<Uint8Array> {

	renderer.setRenderTarget( target );
	renderer.render( scene, camera );
	renderer.setRenderTarget( null );
	return new Uint8Array( await renderer.readRenderTargetPixelsAsync( target, 0, 0, SIZE, SIZE ) as Uint8Array );

}

function meanChange( a: Uint8Array, b: Uint8Array ): number {

	let sum = 0;
	for ( let i = 0; i < a.length; i ++ ) sum += Math.abs( a[ i ] - b[ i ] );
	return sum / a.length;

}

window.runNodeLifecycle = async () => {

	const room = { min: new Vector3( - 2, - 1.2, - 2 ), max: new Vector3( 2.4, 1.5, 2.1 ), matrix: new Matrix4() };
	const scene = new Scene();
	const walls = buildWalls( room );
	scene.add( ...walls );
	const camera = new PerspectiveCamera( 60, 1, 0.05, 20 );
	camera.position.set( 1.2, 0.3, 1.6 );
	camera.lookAt( 0, 0, 0 );
	camera.updateMatrixWorld();
	const geometry = new SphereGeometry( 0.35, 32, 16 );
	const materials: LocalCubemapNodeMaterial[] = [
		new MeshBasicNodeMaterial(), new MeshLambertNodeMaterial( { combine: MixOperation, reflectivity: 1 } ),
		new MeshPhongNodeMaterial( { combine: MixOperation, reflectivity: 1, specular: 0 } ),
		new MeshStandardNodeMaterial( { metalness: 1, roughness: 0 } ), new MeshPhysicalNodeMaterial( { metalness: 1, roughness: 0.2 } ),
	];
	const spheres = materials.map( ( material, i ) => {

		const sphere = new Mesh( geometry, material );
		sphere.position.set( - 1.2 + i * 0.6, 0, 0 );
		scene.add( sphere );
		return sphere;

	} );

	// The scene without the package, rendered once: what memory looks like with nothing of ours.
	// three makes the DFG lookup table of image-based lighting on first use and keeps it for good:
	// a constant environment warms it first, so the baseline holds it.
	const target = new RenderTarget( SIZE, SIZE, { type: UnsignedByteType } );
	const pbr = materials[ 3 ] as MeshStandardNodeMaterial;
	pbr.envNode = vec3( 0 );
	await snapshot( scene, camera, target );
	pbr.envNode = null;
	pbr.needsUpdate = true;
	const plain = await snapshot( scene, camera, target );
	const memoryBefore = memory();

	const probe = new LocalCubemap( { position: new Vector3( 0.5, 0.1, 0.4 ), box: new Box3( room.min.clone(), room.max.clone() ),
		resolution: 64 } );
	for ( const m of materials ) m.visible = false;
	probe.capture( renderer, scene );
	for ( const m of materials ) m.visible = true;
	let builds = 0;
	for ( const material of materials ) {

		applyLocalCubemap( material, probe );
		const node = material as unknown as { setup: ( builder: unknown ) => unknown };
		const setup = node.setup;
		node.setup = function ( builder: unknown ) {

			builds ++;
			return setup.call( this, builder );

		};

	}

	const bound = await snapshot( scene, camera, target );

	// A capture that sees bound materials: they sample a stand-in meanwhile (no feedback loop),
	// while a mesh sampling the probe's texture through a node of its own is the control.
	const gl = ( renderer.backend as unknown as { gl: WebGL2RenderingContext } ).gl;
	const glErrors = () => {

		const errors: number[] = [];
		for ( let e = gl.getError(); e !== gl.NO_ERROR && errors.length < 8; e = gl.getError() ) errors.push( e );
		return errors;

	};

	glErrors();
	probe.capture( renderer, scene );
	const feedbackErrors = glErrors();
	const control = new Mesh( geometry, new MeshBasicNodeMaterial( { envNode: cubeTexture( probe.texture ) } ) );
	control.position.set( 0, 0.6, 0 );
	scene.add( control );
	probe.capture( renderer, scene );
	const controlErrors = glErrors();
	scene.remove( control );
	( control.material as Material ).dispose();
	probe.capture( renderer, scene ); // the cubemap as it should be again (without the control's garbage)
	glErrors();
	await snapshot( scene, camera, target );
	const programsBound = renderer.info.memory.programs;
	const buildsBound = builds;

	// A move: C and the box shift; then a turn: the box becomes oriented (boxMatrix).
	probe.position.set( - 0.6, - 0.2, - 0.5 );
	probe.box.min.x += 0.3;
	probe.update();
	const moved = await snapshot( scene, camera, target );
	const buildsAfterMove = builds;
	probe.boxMatrix.makeRotationY( 0.3 );
	probe.update();
	const turned = await snapshot( scene, camera, target );
	const programsMoved = renderer.info.memory.programs;
	const buildsMoved = builds;

	for ( const material of materials ) {

		removeLocalCubemap( material );
		delete ( material as unknown as { setup?: unknown } ).setup;

	}

	const restored = await snapshot( scene, camera, target );

	// Bind and unbind again: whatever three keeps per binding must not grow with each cycle.
	const uniformBuffersPerCycle: number[] = [];
	for ( let cycle = 0; cycle < 3; cycle ++ ) {

		for ( const material of materials ) applyLocalCubemap( material, probe );
		await snapshot( scene, camera, target );
		for ( const material of materials ) removeLocalCubemap( material );
		await snapshot( scene, camera, target );
		uniformBuffersPerCycle.push( renderer.info.memory.uniformBuffers );

	}

	// Disposing a probe with a material still bound: a warning, and the material is unbound.
	let disposeWarnings = 0;
	const warn = console.warn;
	console.warn = ( ...args: unknown[] ) => {

		disposeWarnings ++;
		warn.apply( console, args );

	};

	applyLocalCubemap( materials[ 0 ], probe );
	probe.dispose();
	console.warn = warn;
	const unboundOnDispose = getLocalCubemap( materials[ 0 ] ) === null;
	await snapshot( scene, camera, target );
	const memoryAfter = memory();

	for ( const wall of walls ) {

		wall.geometry.dispose();
		( wall.material as Material ).dispose();

	}

	for ( const sphere of spheres ) scene.remove( sphere );
	for ( const m of materials ) m.dispose();
	geometry.dispose();
	target.dispose();

	return {
		memoryBefore, memoryAfter, programsBound, programsMoved, buildsBound, buildsAfterMove, buildsMoved,
		pbrMaterials: materials.filter( ( m ) => ( m as { isMeshStandardMaterial?: boolean } ).isMeshStandardMaterial === true ).length,
		moveChange: meanChange( bound, moved ), turnChange: meanChange( moved, turned ), restoreChange: meanChange( plain, restored ),
		disposeWarnings, unboundOnDispose, uniformBuffersPerCycle, feedbackErrors, controlErrors,
	};

};

await renderer.init();
document.title = 'ready';
