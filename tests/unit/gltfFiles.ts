// glTF round trips in node, as a DCC exporter would write them: three's GLTFExporter (userData →
// extras) to a .glb, read back by GLTFLoader with the package's plugin.
import type { Object3D } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader, type GLTF, type GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';

/** GLTFExporter reads its blobs with FileReader, which node lacks: the part of it the exporter calls. */
class NodeFileReader {

	result: ArrayBuffer | string | null = null;
	onloadend: ( () => void ) | null = null;

	readAsArrayBuffer( blob: Blob ): void {

		blob.arrayBuffer().then( ( buffer ) => {

			this.result = buffer;
			this.onloadend?.();

		} );

	}

	readAsDataURL( blob: Blob ): void {

		blob.arrayBuffer().then( ( buffer ) => {

			this.result = `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from( buffer ).toString( 'base64' )}`;
			this.onloadend?.();

		} );

	}

}

if ( typeof globalThis.FileReader === 'undefined' ) ( globalThis as unknown as { FileReader: unknown } ).FileReader = NodeFileReader;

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
