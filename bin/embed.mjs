// `three-local-cubemap bake --embed`: a copy of the scene's glTF with each probe's bake inside, as the
// EXT_local_cubemap_bake extension on its node (docs/gltf.md): the probe file toFiles() wrote (its JSON,
// without the cube's URL) and its KTX2 cube in a buffer view. Read and written with glTF-Transform;
// only the command imports this module (the library entries never do).
import { Extension, NodeIO } from '@gltf-transform/core';
import { KHRONOS_EXTENSIONS } from '@gltf-transform/extensions';

export const LOCAL_CUBEMAP_BAKE = 'EXT_local_cubemap_bake';

/** Writes, on the nodes it was given, each probe's JSON and its cube (a buffer view of the first buffer). */
class LocalCubemapBake extends Extension {

	static EXTENSION_NAME = LOCAL_CUBEMAP_BAKE;
	extensionName = LOCAL_CUBEMAP_BAKE;
	prewriteTypes = [ 'Buffer' ];
	/** node → { json, bytes } */
	bakes = new Map();

	read() {

		// A file baked before: its old bakes are replaced (the writer drops buffer views nothing references).
		return this;

	}

	prewrite( context ) {

		const buffer = this.document.getRoot().listBuffers()[ 0 ];
		const views = context.otherBufferViews.get( buffer ) ?? [];
		for ( const { bytes } of this.bakes.values() ) views.push( bytes );
		context.otherBufferViews.set( buffer, views );
		return this;

	}

	write( context ) {

		for ( const [ node, { json, bytes } ] of this.bakes ) {

			const nodeDef = context.jsonDoc.json.nodes[ context.nodeIndexMap.get( node ) ];
			nodeDef.extensions = { ...nodeDef.extensions, [ LOCAL_CUBEMAP_BAKE ]: {
				version: 1, probe: json, bufferView: context.otherBufferViewsIndexMap.get( bytes ),
			} };

		}

		return this;

	}

}

/** The probe files of a bake (toFiles() output, KTX2) as [ probe JSON without its cube URL, cube bytes ], in probe order. */
function probesOf( files ) {

	const byName = new Map( files.map( ( file ) => [ file.name, Buffer.from( file.base64, 'base64' ) ] ) );
	const group = byName.get( 'group.json' );
	const probes = group ? JSON.parse( group ).probes : [ JSON.parse( byName.get( 'probe.json' ) ) ];
	return probes.map( ( probe ) => {

		if ( probe.imageFormat !== 'ktx2' || ! byName.has( probe.cube ) ) throw new Error( `the bake gave no KTX2 cube for ${probe.cube}` );
		const { cube, ...json } = probe;
		return { json, bytes: new Uint8Array( byName.get( cube ) ) };

	} );

}

/**
 * The .glb bytes of `scene` (a .glb or .gltf path) with the bake embedded: `files` is what the bake
 * page returned (toFiles() in KTX2), `nodes` the glTF node index of each probe, in the same order.
 */
export async function embedBake( scene, files, nodes ) {

	const io = new NodeIO().registerExtensions( [ ...KHRONOS_EXTENSIONS, LocalCubemapBake ] );
	const known = new Set( [ ...KHRONOS_EXTENSIONS, LocalCubemapBake ].map( ( e ) => e.EXTENSION_NAME ) );
	const json = await io.readAsJSON( scene );
	const unknown = ( json.json.extensionsUsed ?? [] ).filter( ( name ) => ! known.has( name ) );
	if ( unknown.length > 0 ) {

		throw new Error( `--embed rewrites the file with glTF-Transform, which would drop its extension${unknown.length > 1 ? 's' : ''} ` +
			`${unknown.join( ', ' )}: bake without --embed (the probe files), or remove ${unknown.length > 1 ? 'them' : 'it'}` );

	}

	const document = await io.readJSON( json );
	const probes = probesOf( files );
	if ( probes.length !== nodes.length ) throw new Error( `the bake gave ${probes.length} probes for ${nodes.length} probe nodes` );
	const extension = document.createExtension( LocalCubemapBake );
	const allNodes = document.getRoot().listNodes();
	probes.forEach( ( probe, i ) => extension.bakes.set( allNodes[ nodes[ i ] ], probe ) );
	if ( document.getRoot().listBuffers().length === 0 ) document.createBuffer();
	return io.writeBinary( document );

}
