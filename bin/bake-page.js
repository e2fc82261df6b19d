// The page `three-local-cubemap bake` opens in a headless Chromium: loads the scene with
// LocalCubemapGLTFPlugin, captures every probe as a page would (captureAsync, progress reported),
// and hands back the files toFiles() writes (and each probe's glTF node, for --embed). Served by bin/three-local-cubemap.mjs.
import { Color, Scene, WebGLRenderer } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { LocalCubemapGLTFPlugin } from 'three-local-cubemap';

async function base64Of( blob ) {

	const bytes = new Uint8Array( await blob.arrayBuffer() );
	let text = '';
	for ( let i = 0; i < bytes.length; i += 0x8000 ) text += String.fromCharCode( ...bytes.subarray( i, i + 0x8000 ) );
	return btoa( text );

}

window.bakeScene = async ( { url, resolution, format, background } ) => {

	const renderer = new WebGLRenderer();
	renderer.setSize( 1, 1 );
	const loader = new GLTFLoader();
	loader.register( ( parser ) => new LocalCubemapGLTFPlugin( parser, { renderer, resolution } ) );
	const gltf = await loader.loadAsync( url );
	const found = gltf.userData.localCubemaps;
	if ( found.probes.length === 0 ) throw new Error( 'the file has no probes (no node with extras.localCubemap, no MX_reflection_probes)' );
	if ( found.uncaptured.length === 0 ) {

		throw new Error( 'every probe of the file brings its own texture (MX_reflection_probes): nothing to bake' );

	}

	const scene = new Scene();
	scene.add( gltf.scene );
	if ( background ) scene.background = new Color( background );
	const onProgress = ( fraction, step ) => window.reportBakeProgress( fraction, step );
	const source = found.group ?? found.probes[ 0 ];
	await source.captureAsync( renderer, scene, { onProgress } );
	const files = await source.toFiles( renderer, { format } );
	const names = [];
	const objectOf = new Map();
	gltf.scene.traverse( ( object ) => {

		const probe = found.probeOf( object );
		if ( ! probe ) return;
		names.push( object.userData.name ?? object.name );
		objectOf.set( probe, object );

	} );
	// The glTF node of each probe, in the files' order (--embed puts each bake on its node).
	const nodes = ( found.group ? found.group.probes : [ source ] )
		.map( ( probe ) => gltf.parser.associations.get( objectOf.get( probe ) ).nodes );
	const out = [];
	for ( const file of files ) out.push( { name: file.name, base64: await base64Of( file.data ) } );
	found.dispose();
	renderer.dispose();
	return { files: out, probes: names, nodes, group: found.group !== null };

};

document.title = 'ready';
