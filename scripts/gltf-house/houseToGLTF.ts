// The house example as a glTF scene with its probes as extras (docs/gltf.md), what an artist's
// Blender export would hold: each room's probe a box-shaped empty (scale = the room's half size),
// C and the influence as child empties. The generated textures stay out (colours instead) to keep
// the file small. The lights are in the file (KHR_lights_punctual: the sun and a lamp per room), so
// that a bake of the file alone sees what the page does. scripts/make-gltf-house.mjs runs this.
import { writeFileSync } from 'node:fs';
import { Box3, Color, DirectionalLight, Object3D, PointLight, Scene, Vector3, type Material, type MeshLambertMaterial, type MeshStandardMaterial } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { buildHouse, type HouseRoom } from '../../examples/house/house.js';
import { installFileReader } from './nodeFileReader.js';

installFileReader();

/** Face size the example's probes are baked at. */
const RESOLUTION = 64;

function empty( name: string, userData: object, position: Vector3, scale = new Vector3( 1, 1, 1 ) ): Object3D {

	const object = new Object3D();
	object.name = name;
	object.position.copy( position );
	object.scale.copy( scale );
	Object.assign( object.userData, userData );
	return object;

}

/** A room's probe: the box as the empty's frame, C and the influence in the empty's unit-cube space. */
function probeEmpty( room: HouseRoom ): Object3D {

	const centre = room.box.getCenter( new Vector3() );
	const half = room.box.getSize( new Vector3() ).multiplyScalar( 0.5 );
	const probe = empty( `${room.spec.name} probe`, { localCubemap: {
		version: 1, resolution: RESOLUTION, blendDistance: room.blendDistance, priority: room.spec.priority,
	} }, centre, half );
	const local = ( point: Vector3 ) => point.clone().sub( centre ).divide( half );
	const reach = room.influence;
	probe.add(
		empty( `${room.spec.name} C`, { localCubemap: { version: 1, role: 'capture' } }, local( room.probe ) ),
		empty( `${room.spec.name} influence`, { localCubemap: { version: 1, role: 'influence' } }, local( reach.getCenter( new Vector3() ) ),
			reach.getSize( new Vector3() ).multiplyScalar( 0.5 ).divide( half ) ),
	);
	return probe;

}

/** The generated textures become their room's colour (plaster walls, planks, tiles). */
function dropTextures( house: ReturnType<typeof buildHouse> ): void {

	for ( const room of house.rooms ) {

		( room.walls as MeshLambertMaterial ).color = new Color( room.spec.colour );
		( room.floor.material as MeshStandardMaterial ).color = new Color( room.spec.floorColour );

	}

	for ( const material of house.materials as Array<Material & { map?: unknown }> ) material.map = null;

}

/** The sun, low in the south-east, and a lamp under each room's ceiling. */
function lights( house: ReturnType<typeof buildHouse> ): Object3D {

	const group = new Object3D();
	group.name = 'lights';
	const sun = new DirectionalLight( 0xffe9c8, 3 );
	sun.name = 'sun';
	sun.position.set( 13.5, 10.5, - 9 );
	group.add( sun, sun.target );
	for ( const room of house.rooms ) {

		const lamp = new PointLight( 0xfff1dc, 9, 0, 2 );
		lamp.name = `${room.spec.name} lamp`;
		lamp.position.set( room.probe.x, room.box.max.y - 0.4, room.probe.z );
		group.add( lamp );

	}

	return group;

}

const house = buildHouse();
dropTextures( house );
const scene = new Scene();
scene.name = 'house';
scene.add( house.group );
for ( const room of house.rooms ) scene.add( probeEmpty( room ) );
scene.add( lights( house ) );
const bounds = new Box3().setFromObject( house.group );
const glb = await new GLTFExporter().parseAsync( scene, { binary: true } ) as ArrayBuffer;
const out = process.argv[ 2 ] ?? 'public/gltf/house.glb';
writeFileSync( out, new Uint8Array( glb ) );
console.log( `wrote ${out}: ${( glb.byteLength / 1024 ).toFixed( 0 )} kB, ${house.rooms.length} probes, house ` +
	`${bounds.min.toArray().map( ( v ) => v.toFixed( 1 ) )} … ${bounds.max.toArray().map( ( v ) => v.toFixed( 1 ) )}` );
