// A box room built in code: six inward-facing walls with generated tile textures.
import {
	Box3, BoxGeometry, Color, DataTexture, Group, Mesh, MeshLambertMaterial, MeshStandardMaterial, NearestFilter, LinearMipmapLinearFilter,
	RepeatWrapping, RGBAFormat, SRGBColorSpace, Vector3, type Material,
} from 'three';

/** A tiled texture: two tones per tile, a grout line, a little deterministic noise. */
export function tileTexture( base: Color, tiles = 4, size = 64, seed = 1 ): DataTexture {

	const data = new Uint8Array( size * size * 4 );
	const tile = size / tiles;
	let s = seed * 9301 + 49297;
	const random = () => ( s = ( s * 9301 + 49297 ) % 233280 ) / 233280;
	const tone = Array.from( { length: tiles * tiles }, () => 0.75 + 0.25 * random() );
	for ( let y = 0; y < size; y ++ ) for ( let x = 0; x < size; x ++ ) {

		const tx = Math.floor( x / tile ), ty = Math.floor( y / tile );
		const grout = x % tile === 0 || y % tile === 0;
		const k = grout ? 0.25 : tone[ ty * tiles + tx ] * ( ( tx + ty ) % 2 ? 1 : 0.8 );
		const i = ( y * size + x ) * 4;
		data[ i ] = Math.round( 255 * base.r * k );
		data[ i + 1 ] = Math.round( 255 * base.g * k );
		data[ i + 2 ] = Math.round( 255 * base.b * k );
		data[ i + 3 ] = 255;

	}

	const texture = new DataTexture( data, size, size, RGBAFormat );
	texture.colorSpace = SRGBColorSpace;
	texture.magFilter = NearestFilter; // crisp grout up close
	// Mipmaps and anisotropy far away: without them the grout lines alias into streaks and moiré on
	// walls seen at a grazing angle (a DataTexture makes no mipmaps unless asked).
	texture.generateMipmaps = true;
	texture.minFilter = LinearMipmapLinearFilter;
	texture.anisotropy = 8;
	texture.wrapS = texture.wrapT = RepeatWrapping;
	texture.needsUpdate = true;
	return texture;

}

export interface Room {
	group: Group;
	/** The room's inner box: the natural proxy box of a probe inside it. */
	box: Box3;
	floor: Mesh;
	materials: Material[];
	dispose(): void;
}

const WALL_COLOURS = [ '#d9a066', '#6fa8dc', '#eeeeee', '#8e7cc3', '#93c47d', '#e06666' ]; // +x -x +y -y +z -z

/**
 * Walls as six planes of one BoxGeometry seen from inside, each face its own tiled material;
 * the floor is a separate mesh so it can take a reflective material.
 */
export function createRoom( size = new Vector3( 10, 4, 8 ), center = new Vector3( 0, 2, 0 ) ): Room {

	const group = new Group();
	const box = new Box3().setFromCenterAndSize( center, size );
	const materials: Material[] = [];

	const wallMaterials = WALL_COLOURS.map( ( colour, i ) => {

		const map = tileTexture( new Color( colour ), 4, 64, i + 1 );
		map.repeat.set( 2, 1 );
		const material = new MeshLambertMaterial( { map, side: 1 /* BackSide */ } );
		materials.push( material );
		return material;

	} );

	const walls = new Mesh( new BoxGeometry( size.x, size.y, size.z ), wallMaterials );
	walls.position.copy( center );
	walls.name = 'walls';
	group.add( walls );

	const floorMap = tileTexture( new Color( '#bcb0a0' ), 8, 128, 11 );
	floorMap.repeat.set( 2, 2 );
	const floorMaterial = new MeshStandardMaterial( { map: floorMap, roughness: 0.15, metalness: 0.0 } );
	materials.push( floorMaterial );
	const floor = new Mesh( new BoxGeometry( size.x, 0.02, size.z ), floorMaterial );
	floor.position.set( center.x, box.min.y + 0.01, center.z );
	floor.name = 'floor';
	group.add( floor );

	return {
		group, box, floor, materials,
		dispose() {

			group.traverse( ( o ) => ( o as Mesh ).geometry?.dispose() );
			for ( const m of materials ) {

				( m as MeshStandardMaterial ).map?.dispose();
				m.dispose();

			}

		},
	};

}
