// glTF round trips in node, as a DCC exporter would write them: three's GLTFExporter (userData →
// extras) to a .glb, read back by GLTFLoader with the package's plugin.
import type { Object3D } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader, type GLTF, type GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { installFileReader } from '../../scripts/gltf-house/nodeFileReader.js';

installFileReader();


/** The scene as a .glb, userData as extras (and `userData.gltfExtensions` as extensions). */
export async function exportGLB( scene: Object3D ): Promise<ArrayBuffer> {

	return await new GLTFExporter().parseAsync( scene, { binary: true, includeCustomExtensions: true } ) as ArrayBuffer;

}

/** Loads a .glb (or a glTF JSON object) with a plugin registered. */
export async function loadGLTF( data: ArrayBuffer | object, plugin: ( parser: GLTFParser ) => unknown ): Promise<GLTF> {

	const loader = new GLTFLoader();
	loader.register( plugin as never );
	return await loader.parseAsync( data instanceof ArrayBuffer ? data : JSON.stringify( data ), '' );

}
