// The bake command's files against a live capture of the same glTF file: mirror balls in every room
// of house.glb (MeshBasicMaterial, so the cube itself is what they show), bound to the group the
// plugin captures here and to the group LocalCubemapGroup.load() makes of the command's output,
// rendered from one view per room; a copy of the output with one probe's C moved is the control.
// The --embed output (the cubes inside the .glb) loads through the plugin with no render at all and
// renders as the live capture; the same .glb with a capture node moved is refused as a stale bake.
import {
	Color, LinearSRGBColorSpace, Mesh, MeshBasicMaterial, NoToneMapping, PerspectiveCamera, Scene, SphereGeometry, Vector3, WebGLRenderer,
} from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { LocalCubemapGroup, LocalCubemapGLTFPlugin, applyLocalCubemap, type GLTFLocalCubemaps } from 'three-local-cubemap';

const SIZE = [ 160, 120 ];

declare global {
	interface Window { compareBake: ( options: { scene: string; baked: string; embedded: string; resolution: number; background: string } ) =>
		Promise<{ probes: number; over: number[]; controlOver: number[]; total: number; max: number[];
			embedded: { probes: number; uncaptured: number; renders: number; over: number[]; max: number[]; movedC: string };
			lifecycle: { before: object; after: object } }> }
}

const renderer = new WebGLRenderer( { preserveDrawingBuffer: true } );
renderer.setSize( SIZE[ 0 ], SIZE[ 1 ] );
renderer.outputColorSpace = LinearSRGBColorSpace;
renderer.toneMapping = NoToneMapping;
document.body.appendChild( renderer.domElement );

/** One mirror ball per room, beside its C, seen from 1.6 m away. */
function views( group: LocalCubemapGroup ): Array<{ ball: Vector3; eye: Vector3 }> {

	return group.probes.map( ( probe ) => {

		const ball = probe.position.clone().add( new Vector3( 0.4, - 0.5, 0.3 ) );
		return { ball, eye: ball.clone().add( new Vector3( - 1.2, 0.4, 1.0 ) ) };

	} );

}

function render( group: LocalCubemapGroup, at: Array<{ ball: Vector3; eye: Vector3 }> ): Uint8Array[] {

	const material = applyLocalCubemap( new MeshBasicMaterial(), group );
	const ball = new Mesh( new SphereGeometry( 0.3, 64, 32 ), material );
	const scene = new Scene();
	scene.add( ball );
	const camera = new PerspectiveCamera( 40, SIZE[ 0 ] / SIZE[ 1 ], 0.05, 50 );
	const images = at.map( ( { ball: position, eye } ) => {

		ball.position.copy( position );
		camera.position.copy( eye );
		camera.lookAt( position );
		renderer.render( scene, camera );
		const pixels = new Uint8Array( SIZE[ 0 ] * SIZE[ 1 ] * 4 );
		const gl = renderer.getContext();
		gl.readPixels( 0, 0, SIZE[ 0 ], SIZE[ 1 ], gl.RGBA, gl.UNSIGNED_BYTE, pixels );
		return pixels;

	} );
	material.dispose();
	ball.geometry.dispose();
	return images;

}

/** Per image: pixels whose largest channel difference exceeds 1/255, and the largest. */
function compare( a: Uint8Array[], b: Uint8Array[] ): { over: number[]; max: number[] } {

	const over: number[] = [], max: number[] = [];
	a.forEach( ( image, i ) => {

		let n = 0, m = 0;
		for ( let k = 0; k < image.length; k += 4 ) {

			const d = Math.max( ...[ 0, 1, 2 ].map( ( c ) => Math.abs( image[ k + c ] - b[ i ][ k + c ] ) ) );
			if ( d > 1 ) n ++;
			m = Math.max( m, d );

		}

		over.push( n );
		max.push( m );

	} );
	return { over, max };

}

/** The output's group.json with probe 0's C moved 0.25 m in x, its cube URLs made absolute. */
async function movedC( url: string ): Promise<string> {

	const json = await ( await fetch( url ) ).json() as { probes: Array<{ position: number[]; cube?: string; faces?: string[] }> };
	const absolute = ( file: string ) => new URL( file, new URL( url, location.href ) ).href;
	for ( const probe of json.probes ) {

		if ( probe.cube ) probe.cube = absolute( probe.cube );
		if ( probe.faces ) probe.faces = probe.faces.map( absolute );

	}

	json.probes[ 0 ].position[ 0 ] += 0.25;
	return URL.createObjectURL( new Blob( [ JSON.stringify( json ) ], { type: 'application/json' } ) );

}

/** A .glb's bytes with its JSON chunk edited (the binary chunk kept). */
function editGLB( glb: ArrayBuffer, edit: ( json: { nodes: Array<{ name?: string; translation?: number[] }> } ) => void ): ArrayBuffer {

	const view = new DataView( glb );
	const jsonLength = view.getUint32( 12, true );
	const json = JSON.parse( new TextDecoder().decode( new Uint8Array( glb, 20, jsonLength ) ) );
	edit( json );
	const text = new TextEncoder().encode( JSON.stringify( json ) );
	const padded = Math.ceil( text.length / 4 ) * 4;
	const rest = new Uint8Array( glb, 20 + jsonLength );
	const out = new Uint8Array( 20 + padded + rest.length );
	const header = new DataView( out.buffer );
	header.setUint32( 0, 0x46546c67, true );
	header.setUint32( 4, 2, true );
	header.setUint32( 8, out.length, true );
	header.setUint32( 12, padded, true );
	header.setUint32( 16, 0x4e4f534a, true );
	out.fill( 0x20, 20, 20 + padded );
	out.set( text, 20 );
	out.set( rest, 20 + padded );
	return out.buffer;

}

/** The --embed output through the plugin: renders made during the load, and the group it made. */
async function loadEmbedded( glb: ArrayBuffer ): Promise<{ found: GLTFLocalCubemaps; renders: number }> {

	const loader = new GLTFLoader();
	loader.register( ( parser ) => new LocalCubemapGLTFPlugin( parser, { renderer } ) );
	const render = renderer.render;
	let renders = 0;
	renderer.render = ( ...args ) => {

		renders ++;
		render.apply( renderer, args );

	};

	try {

		const gltf = await loader.parseAsync( glb, '' );
		return { found: gltf.userData.localCubemaps as GLTFLocalCubemaps, renders };

	} finally {

		renderer.render = render;

	}

}

window.compareBake = async ( { scene: sceneUrl, baked, embedded: embeddedUrl, resolution, background } ) => {

	const loader = new GLTFLoader();
	loader.register( ( parser ) => new LocalCubemapGLTFPlugin( parser, { renderer, resolution } ) );
	const gltf = await loader.loadAsync( sceneUrl );
	const live = gltf.userData.localCubemaps as GLTFLocalCubemaps;
	const scene = new Scene();
	scene.background = new Color( background );
	scene.add( gltf.scene );
	live.capture( renderer, scene );
	const group = live.group!;
	const at = views( group );
	const liveImages = render( group, at );
	const probes = group.probes.length;

	const loaded = await LocalCubemapGroup.load( baked, { renderer } );
	const moved = await LocalCubemapGroup.load( await movedC( baked ), { renderer } );
	const same = compare( render( loaded, at ), liveImages );
	const control = compare( render( moved, at ), liveImages );

	const glb = await ( await fetch( embeddedUrl ) ).arrayBuffer();
	const { found, renders } = await loadEmbedded( glb );
	const fromGLB = compare( render( found.group!, at ), liveImages );
	const movedGLB = editGLB( glb, ( json ) => {

		json.nodes.find( ( node ) => node.name === 'corridor C' )!.translation![ 0 ] += 0.25;

	} );
	const stale = await loadEmbedded( movedGLB ).then( ( { found: f } ) => ( f.dispose(), 'loaded' ), ( error: Error ) => error.message );
	const embedded = { probes: found.probes.length, uncaptured: found.uncaptured.length, renders, over: fromGLB.over, max: fromGLB.max,
		movedC: stale };
	live.dispose();
	loaded.dispose();
	moved.dispose();
	found.dispose();
	// Lifecycle: 20 loads of the .glb, each drawn and disposed, leave the renderer's memory as it was.
	const memory = () => ( { ...renderer.info.memory } );
	const before = memory();
	for ( let i = 0; i < 20; i ++ ) {

		const again = ( await loadEmbedded( glb ) ).found;
		render( again.group!, at );
		again.dispose();

	}

	const lifecycle = { before, after: memory() };
	return { probes, over: same.over, max: same.max, controlOver: control.over, total: SIZE[ 0 ] * SIZE[ 1 ], embedded, lifecycle };

};

document.title = 'ready';
