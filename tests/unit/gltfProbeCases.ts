// The extras convention (docs/gltf.md) read from a .glb that three's GLTFExporter made of userData,
// as a DCC exporter writes custom properties: every field checked against values worked out by hand;
// and every malformed case its message, naming the node. One entry's plugin per call
// (gltfProbes.test.ts: the main entry; webgpuGltfProbes.test.ts: the WebGPU one).
import { describe, expect, it } from 'vitest';
import { Group, Mesh, MeshStandardMaterial, Object3D, PlaneGeometry, REVISION, Scene, type Box3 } from 'three';
import { probeFaceSize } from '../../src/core/probe/probeGroup.js';
import { exportGLB, loadGLTF } from './gltfFiles.js';

function empty( name: string, userData: object = {}, at: [ number, number, number ] = [ 0, 0, 0 ] ): Object3D {

	const object = new Object3D();
	object.name = name;
	object.position.set( ...at );
	Object.assign( object.userData, userData );
	return object;

}

const probeExtras = ( extra: object = {} ) => ( { localCubemap: { version: 1, ...extra } } );
const capture = { localCubemap: { version: 1, role: 'capture' } };
const influence = { localCubemap: { version: 1, role: 'influence' } };

/** Two rooms: an aligned kitchen with C and influence children, a hall turned 90° about y with the defaults. */
function houseScene(): Scene {

	const scene = new Scene();
	const kitchen = empty( 'Kitchen', probeExtras( { resolution: 16, blendDistance: 0.5, priority: 2, near: 0.1, far: 50, distanceRoughness: 0.25 } ),
		[ 2, 1.5, - 1 ] );
	kitchen.scale.set( 3, 1.5, 2 );
	const reach = empty( 'Kitchen influence', influence );
	reach.scale.set( 1.25, 1, 1.5 );
	kitchen.add( empty( 'Kitchen C', capture, [ 0.2, - 0.2, 0.25 ] ), reach );
	const hall = empty( 'Hall', probeExtras( { resolution: 16 } ), [ - 4, 1.5, 0 ] );
	hall.rotation.y = Math.PI / 2;
	hall.scale.set( 2, 1.5, 4 );
	const floor = new Mesh( new PlaneGeometry( 4, 4 ), new MeshStandardMaterial( { roughness: 0.2 } ) );
	floor.name = 'Floor';
	scene.add( kitchen, hall, floor );
	return scene;

}

const corners = ( box: Box3 | null ) => box && [ ...box.min.toArray(), ...box.max.toArray() ];
const close = ( values: number[] | null, expected: number[] ) => {

	expect( values ).not.toBeNull();
	values!.forEach( ( v, i ) => expect( v, `component ${i} of [${values}]` ).toBeCloseTo( expected[ i ], 5 ) );

};

/** What a test needs of an entry. */
interface Entry {
	LocalCubemapGLTFPlugin: new ( parser: never, options?: object ) => object;
	LocalCubemapGroup: abstract new ( ...args: never[] ) => object;
	applyGLTFLocalCubemaps( root: Object3D, found: never, options?: object ): unknown[];
	getLocalCubemap( material: never ): unknown;
}

/** The plugin's tests on one entry; `label` names it in the messages ('LocalCubemapGLTFPlugin (WebGPU)'). */
export function describeGLTFPlugin( name: string, entry: Entry, label: string ): void {

	describe( `LocalCubemapGLTFPlugin (${name})`, () => {

		const plugin = ( options = {} ) => ( parser: unknown ) => new entry.LocalCubemapGLTFPlugin( parser as never, options );

		it( 'refuses bad plugin options at construction, naming the option', () => {

			const make = ( options: unknown ) => () => new entry.LocalCubemapGLTFPlugin( {} as never, options as never );
			expect( make( 'fast' ) ).toThrow( `three-local-cubemap: ${label}: options must be an object { renderer, resolution, group, ` +
				'groupOptions }, got the string \'fast\'' );
			expect( make( { resolution: 0 } ) ).toThrow( `three-local-cubemap: ${label}: options.resolution must be a positive integer ` +
				'(a face size), got number 0' );
			expect( make( { resoluton: 64 } ) ).toThrow( /resoluton/ );
			expect( make( { resolution: 64, group: false } ) ).not.toThrow();

		} );

		it( 'reads every field of the extras convention from a GLTFExporter .glb', async () => {

			const gltf = await loadGLTF( await exportGLB( houseScene() ), plugin() );
			const found = gltf.userData.localCubemaps;
			expect( found.probes ).toHaveLength( 2 );
			const [ kitchen, hall ] = found.probes;
			expect( found.group ).toBeInstanceOf( entry.LocalCubemapGroup );
			expect( found.group.probes ).toEqual( [ kitchen, hall ] );
			expect( found.source ).toBe( found.group );
			expect( found.uncaptured ).toEqual( [ kitchen, hall ] );
			expect( found.environment ).toBeNull();

			// Kitchen: centre (2, 1.5, -1), half size = scale (3, 1.5, 2); C = centre + scale * (0.2, -0.2, 0.25).
			close( kitchen.position.toArray(), [ 2.6, 1.2, - 0.5 ] );
			close( corners( kitchen.box ), [ - 1, 0, - 3, 5, 3, 1 ] );
			close( kitchen.boxMatrix.elements, [ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 ] );
			// Influence: the kitchen's scale times (1.25, 1, 1.5) = half size (3.75, 1.5, 3) about the centre.
			close( corners( kitchen.influence ), [ - 1.75, 0, - 4, 5.75, 3, 2 ] );
			expect( [ kitchen.blendDistance, kitchen.priority, kitchen.near, kitchen.far, kitchen.distanceRoughness ] )
				.toEqual( [ 0.5, 2, 0.1, 50, 0.25 ] );
			expect( probeFaceSize( kitchen ) ).toBe( 16 );

			// Hall: turned 90° about y: a box of half size (2, 1.5, 4) in box space, boxMatrix = T(-4, 1.5, 0) · Ry(90°); C its centre.
			close( hall.position.toArray(), [ - 4, 1.5, 0 ] );
			close( corners( hall.box ), [ - 2, - 1.5, - 4, 2, 1.5, 4 ] );
			close( hall.boxMatrix.elements, [ 0, 0, - 1, 0, 0, 1, 0, 0, 1, 0, 0, 0, - 4, 1.5, 0, 1 ] );
			expect( hall.influence ).toBeNull();
			expect( [ hall.blendDistance, hall.priority, hall.near, hall.far, hall.distanceRoughness ] ).toEqual( [ 0, 0, 0.05, 1000, 0 ] );
			expect( probeFaceSize( hall ) ).toBe( 16 );

			// Each probe by its node's object; the markers made nothing; the extras stay as the file had them.
			expect( found.probeOf( gltf.scene.getObjectByName( 'Kitchen' )! ) ).toBe( kitchen );
			expect( found.probeOf( gltf.scene.getObjectByName( 'Hall' )! ) ).toBe( hall );
			expect( found.probeOf( gltf.scene.getObjectByName( 'Kitchen C' )! ) ).toBeNull();
			expect( gltf.scene.getObjectByName( 'Hall' )!.userData.localCubemap ).toEqual( { version: 1, resolution: 16 } );
			found.dispose();

		} );

		it( 'binds the group (or the one probe) to the scene\'s materials, filter picks', async () => {

			const glb = await exportGLB( houseScene() );
			const gltf = await loadGLTF( glb, plugin() );
			const found = gltf.userData.localCubemaps;
			const floor = ( gltf.scene.getObjectByName( 'Floor' ) as Mesh ).material;
			expect( entry.applyGLTFLocalCubemaps( gltf.scene, found as never, { filter: () => false } ) ).toEqual( [] );
			expect( entry.getLocalCubemap( floor as never ) ).toBeNull();
			// A group's Standard reflections need three r171+ (docs/groups-and-baking.md): on 0.170 the refusal says so.
			if ( Number( REVISION ) >= 171 ) {

				expect( entry.applyGLTFLocalCubemaps( gltf.scene, found as never ) ).toEqual( [ floor ] );
				expect( entry.getLocalCubemap( floor as never ) ).toBe( found.group );

			} else expect( () => entry.applyGLTFLocalCubemaps( gltf.scene, found as never ) ).toThrow( /this three.js version is not supported/ );

			expect( () => entry.applyGLTFLocalCubemaps( gltf.scene, gltf.userData as never ) ).toThrow( /needs gltf.userData.localCubemaps/ );
			found.dispose();

			const smaller = ( await loadGLTF( glb, plugin( { resolution: 8 } ) ) ).userData.localCubemaps;
			expect( smaller.probes.map( probeFaceSize ) ).toEqual( [ 8, 8 ] );
			smaller.dispose();
			expect( () => plugin( { resolution: 0.5 } )( {} ) ).toThrow( `${label}: options.resolution must be a positive integer` );

			const apart = await loadGLTF( glb, plugin( { group: false } ) );
			const alone = apart.userData.localCubemaps;
			expect( alone.group ).toBeNull();
			expect( alone.source ).toBe( alone.probes[ 0 ] );
			const material = ( apart.scene.getObjectByName( 'Floor' ) as Mesh ).material;
			expect( entry.applyGLTFLocalCubemaps( apart.scene, alone as never ) ).toEqual( [ material ] );
			expect( entry.getLocalCubemap( material as never ) ).toBe( alone.probes[ 0 ] );
			alone.dispose();

		} );

		it( 'a file without probes gives none', async () => {

			const scene = new Scene();
			scene.add( new Mesh( new PlaneGeometry(), new MeshStandardMaterial() ) );
			const found = ( await loadGLTF( await exportGLB( scene ), plugin() ) ).userData.localCubemaps;
			expect( [ found.probes, found.group, found.source ] ).toEqual( [[], null, null ] );

		} );


		it( 'refuses malformed probes, naming the node', async () => {

			for ( const [ what, build, message ] of MALFORMED ) {

				const scene = new Scene();
				scene.add( ...build() );
				await expect( loadGLTF( await exportGLB( scene ), plugin() ), what ).rejects.toThrow( message );

			}

		} );

		it( 'refuses malformed MX_reflection_probes files by name', async () => {

			for ( const [ what, file, message ] of MX_MALFORMED ) await expect( loadGLTF( file, plugin() ), what ).rejects.toThrow( message );

		} );

		it( 'refuses unknown options by name', () => {

			expect( () => new entry.LocalCubemapGLTFPlugin( {} as never, { renderr: 1 } ) ).toThrow( `${label}: options has unknown key "renderr"` );

		} );

	} );

}

/** A scene whose export must be refused, and the message that names the node and the problem. */
const MALFORMED: Array<[ string, () => Object3D[], RegExp ]> = [
	[ 'extras not an object', () => [ empty( 'Den', { localCubemap: 5 } ) ], /node "Den": extras.localCubemap must be an object \{ version: 1, … \}, got number 5/ ],
	[ 'no version', () => [ empty( 'Den', { localCubemap: { resolution: 64 } } ) ],
		/node "Den": extras.localCubemap.version is undefined; this release reads version 1/ ],
	[ 'a newer version', () => [ empty( 'Den', probeExtras( { version: 2 } ) ) ], /node "Den": extras.localCubemap.version is number 2/ ],
	[ 'an unknown role', () => [ empty( 'Den', probeExtras( { role: 'camera' } ) ) ],
		/node "Den": extras.localCubemap.role is the string 'camera'; known roles: probe, capture, influence/ ],
	[ 'a misspelt key', () => [ empty( 'Den', probeExtras( { resolutoin: 64 } ) ) ], /node "Den": extras.localCubemap has unknown key "resolutoin"/ ],
	[ 'a probe key on a marker', () => {

		const den = empty( 'Den', probeExtras() );
		den.add( empty( 'Den C', { localCubemap: { version: 1, role: 'capture', priority: 1 } } ) );
		return [ den ];

	}, /child node "Den C": extras.localCubemap has unknown key "priority" \(known: version, role\)/ ],
	[ 'resolution 0', () => [ empty( 'Den', probeExtras( { resolution: 0 } ) ) ],
		/node "Den": extras.localCubemap.resolution must be a positive integer \(the face size\), got number 0/ ],
	[ 'a negative blendDistance', () => [ empty( 'Den', probeExtras( { blendDistance: - 1 } ) ) ],
		/node "Den": extras.localCubemap.blendDistance must be a number >= 0, got number -1/ ],
	[ 'far below near', () => [ empty( 'Den', probeExtras( { near: 2, far: 1 } ) ) ], /node "Den": extras.localCubemap.far must be a number above near \(2\)/ ],
	[ 'distanceRoughness above 1', () => [ empty( 'Den', probeExtras( { distanceRoughness: 2 } ) ) ], /distanceRoughness must be a number from 0 to 1/ ],
	[ 'a flat box', () => {

		const den = empty( 'Den', probeExtras() );
		den.scale.set( 2, 0, 2 );
		return [ den ];

	}, /node "Den": its box is flat: scale y is 0/ ],
	[ 'a mirrored box', () => {

		const den = empty( 'Den', probeExtras() );
		den.scale.set( - 2, 1, 1 );
		return [ den ];

	}, /node "Den": its world transform mirrors \(a negative scale\)/ ],
	[ 'a sheared box', () => {

		const wing = new Group();
		wing.name = 'Wing';
		wing.scale.set( 3, 1, 1 );
		const den = empty( 'Den', probeExtras() );
		den.rotation.y = Math.PI / 4;
		wing.add( den );
		return [ wing ];

	}, /node "Den": its world transform shears/ ],
	[ 'C outside the box', () => {

		const den = empty( 'Den', probeExtras() );
		den.add( empty( 'Den C', capture, [ 1.5, 0, 0 ] ) );
		return [ den ];

	}, /node "Den": its capture point node "Den C" at \(1.5, 0, 0\) lies outside its box/ ],
	[ 'two capture points', () => {

		const den = empty( 'Den', probeExtras() );
		den.add( empty( 'C1', capture ), empty( 'C2', capture ) );
		return [ den ];

	}, /node "Den": has 2 children with role "capture" \(node "C1", node "C2"\); give it one/ ],
	[ 'a capture point outside a probe', () => {

		const shelf = empty( 'Shelf' );
		shelf.add( empty( 'Stray C', capture ) );
		return [ shelf ];

	}, /node "Stray C": has role "capture" but its parent node "Shelf" is not a probe/ ],
	[ 'a rotated influence', () => {

		const den = empty( 'Den', probeExtras() );
		const reach = empty( 'Den reach', influence );
		reach.rotation.z = 0.3;
		den.add( reach );
		return [ den ];

	}, /node "Den": influence node "Den reach" is rotated against the probe's box/ ],
	[ 'probes of different sizes in one group', () => [ empty( 'Den', probeExtras( { resolution: 16 } ) ),
		empty( 'Loft', probeExtras( { resolution: 32 } ), [ 5, 0, 0 ] ) ], /every probe of a group needs the same cubemap size/ ],
	[ 'a fractional resolution', () => [ empty( 'Den', probeExtras( { resolution: 1.5 } ) ) ],
		/resolution must be a positive integer/ ],
];

/** A hand-made glTF JSON with MX_reflection_probes (no images are fetched: each case fails before). */
function mxFile( root: object, node: object, scene: object = {} ): object {

	return {
		asset: { version: '2.0' }, extensionsUsed: [ 'MX_reflection_probes' ],
		extensions: { MX_reflection_probes: root },
		scene: 0, scenes: [ { nodes: [ 0 ], ...scene } ], nodes: [ { name: 'Atrium', ...node } ],
		textures: [ { source: 0 } ], images: [ { uri: 'data:image/png;base64,' } ],
	};

}

const mxProbe = ( index: unknown ) => ( { extensions: { MX_reflection_probes: { reflectionProbe: index } } } );
const MX_MALFORMED: Array<[ string, object, RegExp ]> = [
	[ 'reflectionProbes not an array', mxFile( { reflectionProbes: {} }, {} ), /MX_reflection_probes \(the root extension\): reflectionProbes must be an array/ ],
	[ 'no texture', mxFile( { reflectionProbes: [ { size: [ 1, 1, 1 ] } ] }, mxProbe( 0 ) ),
		/reflectionProbes\[0\]: reflectionProbeTexture.index must be a texture index, got undefined/ ],
	[ 'a bad size', mxFile( { reflectionProbes: [ { reflectionProbeTexture: { index: 0 }, size: [ 1, 0, 1 ] } ] }, mxProbe( 0 ) ),
		/reflectionProbes\[0\]: size must be three positive numbers \(the box in metres\), got \[1,0,1\]/ ],
	[ 'an index beyond the list', mxFile( { reflectionProbes: [ { reflectionProbeTexture: { index: 0 } } ] }, mxProbe( 3 ) ),
		/node "Atrium": MX_reflection_probes.reflectionProbe is number 3; the file has 1 reflection probes \(0 to 0\)/ ],
	[ 'a node probe without size', mxFile( { reflectionProbes: [ { reflectionProbeTexture: { index: 0 } } ] }, mxProbe( 0 ) ),
		/node "Atrium" \(MX_reflection_probes reflectionProbes\[0\]\): a node's reflection probe needs size/ ],
	[ 'a probe twice', mxFile( { reflectionProbes: [ { reflectionProbeTexture: { index: 0 }, size: [ 2, 2, 2 ] } ] },
		{ ...mxProbe( 0 ), extras: probeExtras() } ), /node "Atrium": is a probe twice: by extras.localCubemap and by MX_reflection_probes/ ],
	[ 'the scene\'s index beyond the list', mxFile( { reflectionProbes: [] }, {}, mxProbe( 0 ) ),
		/scenes\[0\]: MX_reflection_probes.reflectionProbe is number 0; the file has 0 reflection probes/ ],
	[ 'no renderer', mxFile( { reflectionProbes: [ { reflectionProbeTexture: { index: 0 }, size: [ 2, 2, 2 ] } ] }, mxProbe( 0 ) ),
		/the file has MX_reflection_probes: give the plugin the renderer/ ],
];
