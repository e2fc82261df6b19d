// The lifecycle pages' renderer and room: a small lit room with a few coloured boxes, a hash of
// the canvas to tell renders apart, and the program three compiled for a material.
import {
	AmbientLight, Box3, BoxGeometry, Color, Mesh, MeshLambertMaterial, PerspectiveCamera, Scene, Vector3,
	WebGLRenderer, type Material,
} from 'three';

export const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
renderer.setPixelRatio( 1 );
renderer.setSize( 128, 96 );
document.body.appendChild( renderer.domElement );

export interface Room { scene: Scene; camera: PerspectiveCamera; dispose(): void }

/** A small lit room with a few coloured boxes, and whatever meshes a test adds. */
export function makeRoom(): Room {

	const scene = new Scene();
	scene.background = new Color( 0x102030 );
	const disposables: Array<{ dispose(): void }> = [];
	const add = ( geometry: BoxGeometry, colour: number, at: Vector3, backSide = false ) => {

		const material = new MeshLambertMaterial( { color: colour, side: backSide ? 1 : 0 } );
		const mesh = new Mesh( geometry, material );
		mesh.position.copy( at );
		scene.add( mesh );
		disposables.push( geometry, material );

	};

	add( new BoxGeometry( 8, 4, 8 ), 0x887766, new Vector3( 0, 2, 0 ), true );
	add( new BoxGeometry( 1, 1, 1 ), 0xff3300, new Vector3( 2, 0.5, - 2 ) );
	add( new BoxGeometry( 1, 2, 1 ), 0x0066ff, new Vector3( - 2.5, 1, 1.5 ) );
	scene.add( new AmbientLight( 0xffffff, 2 ) );
	const camera = new PerspectiveCamera( 60, 128 / 96, 0.05, 50 );
	camera.position.set( 2.5, 1.6, 3 );
	camera.lookAt( 0, 0.8, 0 );
	return { scene, camera, dispose: () => disposables.forEach( ( d ) => d.dispose() ) };

}

export const roomBox = () => new Box3( new Vector3( - 4, 0, - 4 ), new Vector3( 4, 4, 4 ) );

export function pixelsHash(): number {

	const gl = renderer.getContext();
	const pixels = new Uint8Array( 128 * 96 * 4 );
	gl.readPixels( 0, 0, 128, 96, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	let hash = 0;
	for ( let i = 0; i < pixels.length; i ++ ) hash = ( hash * 31 + pixels[ i ] ) >>> 0;
	return hash;

}

export function programOf( material: Material ): unknown {

	return ( renderer.properties.get( material ) as { currentProgram?: unknown } ).currentProgram;

}
