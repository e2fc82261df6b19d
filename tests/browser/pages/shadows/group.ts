// Shadows from a probe group: two rooms side by side, a window each, one light outside both
// (tests/oracle/shadowRoom.ts GROUP_SHADOW_ROOMS). The west probe's box is its room; the east
// probe's box reaches 1 m into the west room (z from 1) and its influence 1.5 m, with priority, so
// that on the west floor there is a strip where only the east probe's influence reaches (z 0.5–1:
// its box does not contain the floor there) and one where both boxes contain it (z 1–2), beside
// the deep west room (z < 0.5) and the east room. Per room the floor is seen from above; every
// image is a visibility (see lab.ts measure()).
import { AmbientLight, Box3, Color, DoubleSide, Mesh, MeshBasicMaterial, MeshLambertMaterial, OrthographicCamera, PlaneGeometry,
	PointLight, RGBAFormat, FloatType, Scene, Vector3, WebGLRenderTarget } from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap } from 'three-local-cubemap';
import { glErrors } from '../glErrors.js';
import { addShadowRoomWalls } from '../shadowRoomWalls.js';
import { renderer, renderFloor, measure, type Lab } from './lab.js';
import { GROUP_SHADOW_ROOMS, floorPoint, type ShadowRoom } from '../../../oracle/shadowRoom.js';

export interface GroupShadowImages {
	/**
	 * Per room (west, east): the group's visibility, each probe alone's ([ west, east ]), and the group's shadow weights of each probe at
	 * every pixel.
	 */
	rooms: Array<{ group: number[]; alone: [ number[], number[] ]; weights: [ number[], number[] ]; shares: [ number[], number[] ] }>;
	programs: number;
	errors: number[];
}

function roomCamera( room: ShadowRoom ): OrthographicCamera {

	const [ x0, y0, z0 ] = room.min;
	const [ x1, y1, z1 ] = room.max;
	const camera = new OrthographicCamera( x0 - ( x0 + x1 ) / 2, x1 - ( x0 + x1 ) / 2, ( z1 - z0 ) / 2, - ( z1 - z0 ) / 2, 0.01, y1 - y0 );
	camera.position.set( ( x0 + x1 ) / 2, y1 - 0.05, ( z0 + z1 ) / 2 );
	camera.up.set( 0, 0, - 1 ); // image top = -z, right = +x: row j, column i as in floorPoint()
	camera.lookAt( camera.position.x, y0, camera.position.z );
	return camera;

}

export const groupShadowScenarios = {

	groupShadows( softness: number ): GroupShadowImages {

		const [ west, east ] = GROUP_SHADOW_ROOMS.rooms;
		const scene = new Scene();
		scene.background = new Color( 0x336699 );
		scene.add( new AmbientLight( 0xffffff, 0.2 ) );
		const wallMaterial = new MeshBasicMaterial( { color: 0x808080, side: DoubleSide } );
		const walls = [ ...addShadowRoomWalls( scene, west, wallMaterial ), ...addShadowRoomWalls( scene, east, wallMaterial ) ];
		const floorGeometry = new PlaneGeometry( 4, 8 );
		const plain = new MeshLambertMaterial( { color: 0xffffff } );
		const floor = new Mesh( floorGeometry, plain );
		floor.rotation.x = - Math.PI / 2;
		floor.position.set( 0, 0, 2 );
		scene.add( floor );
		const light = new PointLight( 0xffffff, 3, 0, 0 );
		light.position.set( ...GROUP_SHADOW_ROOMS.light );
		scene.add( light );

		const box = ( min: number[], max: number[] ) => new Box3( new Vector3( ...min ), new Vector3( ...max ) );
		const westProbe = new LocalCubemap( {
			position: new Vector3( ...west.probe ), box: box( west.min, west.max ), resolution: west.resolution,
			influence: box( [ - 3, - 1, - 3 ], [ 3, 4, 3 ] ), blendDistance: 1,
		} );
		const eastProbe = new LocalCubemap( {
			position: new Vector3( ...east.probe ), box: box( [ - 2, 0, 1 ], east.max ), resolution: east.resolution,
			influence: box( [ - 3, - 1, 0.5 ], [ 3, 4, 7 ] ), blendDistance: 1, priority: 1,
		} );
		const group = new LocalCubemapGroup( [ westProbe, eastProbe ] );
		const shadowed = ( source: LocalCubemap | LocalCubemapGroup ) => applyLocalCubemap( new MeshLambertMaterial( { color: 0xffffff } ),
			source, { reflections: false, shadows: [ { light, softness } ] } );
		const materials = { group: shadowed( group ), west: shadowed( westProbe ), east: shadowed( eastProbe ) };
		floor.material = materials.group; // captured with the group bound: the feedback guard
		group.capture( renderer, scene );

		const targets: WebGLRenderTarget[] = [];
		const rooms = [ west, east ].map( ( room ) => {

			const target = new WebGLRenderTarget( room.size, room.size, { type: FloatType, format: RGBAFormat } );
			targets.push( target );
			const lab = { room, scene, camera: roomCamera( room ), floor, target, plain } as unknown as Lab;
			const image = ( material: MeshLambertMaterial ) => measure( lab, light, () => renderFloor( lab, material ) );
			const weights: [ number[], number[] ] = [[], []];
			const shares: [ number[], number[] ] = [[], []];
			const slot = [ westProbe, eastProbe ].map( ( probe ) => group.order.indexOf( probe ) );
			for ( let j = 0; j < room.size; j ++ ) for ( let i = 0; i < room.size; i ++ ) {

				const point = new Vector3( ...floorPoint( room, i, j ) );
				const w = group.shadowWeightsAt( point );
				const s = group.sharesAt( point ).shares;
				for ( const k of [ 0, 1 ] ) {

					weights[ k ].push( w[ slot[ k ] ] );
					shares[ k ].push( s[ slot[ k ] ] );

				}

			}

			return { group: image( materials.group ), alone: [ image( materials.west ), image( materials.east ) ] as [ number[], number[] ],
				weights, shares };

		} );

		const programs = renderer.info.programs?.length ?? - 1;
		for ( const m of Object.values( materials ) ) m.dispose();
		for ( const t of targets ) t.dispose();
		for ( const w of walls ) w.geometry.dispose();
		wallMaterial.dispose();
		plain.dispose();
		floorGeometry.dispose();
		group.dispose();
		return { rooms, programs, errors: glErrors( renderer ) };

	},

};
