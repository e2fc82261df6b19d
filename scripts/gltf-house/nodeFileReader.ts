// GLTFExporter reads its blobs with FileReader, which node lacks: the part of it the exporter calls,
// for the unit tests and scripts/make-gltf-house.mjs, which export .glb files in node.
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

/** Installs the stand-in where there is no FileReader (called, not run on import: the package has no side effects). */
export function installFileReader(): void {

	if ( typeof globalThis.FileReader === 'undefined' ) ( globalThis as unknown as { FileReader: unknown } ).FileReader = NodeFileReader;

}
