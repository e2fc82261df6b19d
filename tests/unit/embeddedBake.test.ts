// EXT_local_cubemap_bake read from a node (core/gltf/embeddedBake.ts): a malformed extension is
// refused by name, and a bake whose node changed since (C, box, influence, fields) is refused as stale.
import { Box3, Matrix4, Object3D, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { assertBakeMatchesNode, embeddedBakeOf } from '../../src/core/gltf/embeddedBake.js';
import { parseProbeJSON } from '../../src/core/files/probeParse.js';
import type { GLTFProbeDescription } from '../../src/core/gltf/probeExtras.js';

const object = new Object3D();
object.name = 'Kitchen';

function parserWith( extension: unknown ) {

	return { json: { nodes: [ { extensions: extension === undefined ? {} : { EXT_local_cubemap_bake: extension } } ] },
		associations: new Map( [[ object, { nodes: 0 } ]] ) };

}

const description: GLTFProbeDescription = {
	name: 'Kitchen', object, position: new Vector3( 1, 1.2, 0.5 ), box: new Box3( new Vector3( - 1, 0, - 2 ), new Vector3( 3, 2.5, 2 ) ),
	boxMatrix: new Matrix4(), influence: null, blendDistance: 0.5, priority: 1, resolution: 16, near: undefined, far: undefined,
	distanceRoughness: 0,
};

const json = {
	format: 'three-local-cubemap/probe', version: 1, position: [ 1, 1.2, 0.5 ], box: { min: [ - 1, 0, - 2 ], max: [ 3, 2.5, 2 ] },
	boxMatrix: new Matrix4().elements, influence: null, blendDistance: 0.5, priority: 1, near: 0.05, far: 1000, resolution: 16,
	imageFormat: 'ktx2', cube: 'blob:cube', levels: 5,
};

describe( 'EXT_local_cubemap_bake', () => {

	it( 'reads a node\'s bake, and none where the node has none', () => {

		expect( embeddedBakeOf( parserWith( undefined ), description ) ).toBeNull();
		expect( embeddedBakeOf( parserWith( { version: 1, probe: json, bufferView: 3 } ), description ) ).toEqual( { json, bufferView: 3 } );

	} );

	it( 'refuses a malformed extension by node', () => {

		const read = ( extension: unknown ) => () => embeddedBakeOf( parserWith( extension ), description );
		expect( read( { version: 2, probe: json, bufferView: 0 } ) ).toThrow( 'node "Kitchen" EXT_local_cubemap_bake: version is number 2; this release reads version 1' );
		expect( read( { version: 1, bufferView: 0 } ) ).toThrow( 'probe must be the probe file\'s JSON object' );
		expect( read( { version: 1, probe: json, bufferView: - 1 } ) ).toThrow( 'bufferView must be a buffer view index, got number -1' );
		expect( read( null ) ).toThrow( 'EXT_local_cubemap_bake: version is undefined' );

	} );

	it( 'accepts a bake of the node as it is, and refuses one the node changed since', () => {

		const parsed = parseProbeJSON( 'test', json );
		expect( () => assertBakeMatchesNode( 'test', parsed, description ) ).not.toThrow();
		const moved = { ...description, position: new Vector3( 1.25, 1.2, 0.5 ) };
		expect( () => assertBakeMatchesNode( 'test', parsed, moved ) )
			.toThrow( 'the embedded bake is stale: the node\'s capture point C changed since (capture point C baked [1,1.2,0.5], now [1.25,1.2,0.5])' );
		const scaled = { ...description, box: new Box3( new Vector3( - 1, 0, - 2 ), new Vector3( 3, 3, 2 ) ), priority: 2 };
		expect( () => assertBakeMatchesNode( 'test', parsed, scaled ) ).toThrow( 'the node\'s box, influence, priority changed since' ); // no influence child: the box
		const reached = { ...description, influence: new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 3, 2.5, 2 ) ) };
		expect( () => assertBakeMatchesNode( 'test', parsed, reached ) ).toThrow( 'the node\'s influence changed since' );

	} );

} );
