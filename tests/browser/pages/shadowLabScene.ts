// The shadow oracle's room as a scene, for either renderer (the classes are three's core, shared
// by three and three/webgpu): walls (unlit, opaque, in the capture), a white floor, the window a
// hole in +x, an opaque background, a little ambient light, and a camera looking straight down so
// each pixel is a known floor point (row j, column i as in floorPoint()).
import { AmbientLight, Color, Mesh, OrthographicCamera, PlaneGeometry, Scene, type Material } from 'three';
import { addShadowRoomWalls } from './shadowRoomWalls.js';
import type { ShadowRoom } from '../../oracle/shadowRoom.js';

export interface ShadowLabScene {
	scene: Scene;
	camera: OrthographicCamera;
	floor: Mesh;
	walls: Mesh[];
	/** The geometries made here. */
	geometries: Array<{ dispose(): void }>;
}

/** `wallMaterial`: unlit, grey 0x808080; `floorMaterial`: white, lit. */
export function buildShadowLabScene( room: ShadowRoom, wallMaterial: Material, floorMaterial: Material ): ShadowLabScene {

	const scene = new Scene();
	scene.background = new Color( 0x336699 ); // opaque background: alpha must still come out 0 there
	scene.add( new AmbientLight( 0xffffff, 0.2 ) );
	const [ x0, y0, z0 ] = room.min;
	const [ x1, y1, z1 ] = room.max;
	const walls = addShadowRoomWalls( scene, room, wallMaterial );

	const floorGeometry = new PlaneGeometry( x1 - x0, z1 - z0 );
	const floor = new Mesh( floorGeometry, floorMaterial );
	floor.rotation.x = - Math.PI / 2;
	floor.position.set( ( x0 + x1 ) / 2, y0, ( z0 + z1 ) / 2 );
	floor.receiveShadow = true;
	scene.add( floor );

	const camera = new OrthographicCamera( x0 - ( x0 + x1 ) / 2, x1 - ( x0 + x1 ) / 2, ( z1 - z0 ) / 2, - ( z1 - z0 ) / 2, 0.01, y1 - y0 );
	camera.position.set( ( x0 + x1 ) / 2, y1 - 0.05, ( z0 + z1 ) / 2 );
	camera.up.set( 0, 0, - 1 ); // image top = -z, right = +x: row j, column i as in floorPoint()
	camera.lookAt( camera.position.x, y0, camera.position.z );
	// Layer 0 only: a dynamic box must not hide the floor it shadows.

	return { scene, camera, floor, walls, geometries: [ floorGeometry, ...walls.map( ( wall ) => wall.geometry ) ] };

}

/** v = (shaded - dark) / (lit - dark), per pixel: the light's visibility, whatever the BRDF. */
export function visibilityOf( shaded: ArrayLike<number>, lit: ArrayLike<number>, dark: ArrayLike<number> ): number[] {

	return Array.from( shaded, ( s, k ) => ( s - dark[ k ] ) / Math.max( lit[ k ] - dark[ k ], 1e-6 ) );

}
