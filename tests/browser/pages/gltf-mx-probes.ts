// MX_reflection_probes through LocalCubemapGLTFPlugin, judged by the reflection oracle
// (reflectionOracleScene.ts): a hand-made glTF whose probe is a node at the checker room's centre
// with size = the room, and whose texture is an equirectangular PNG of the room seen from there
// (painted on the CPU by the oracle's own trace). A mirror ball bound to the loaded probe must
// show the room the trace sees; three's plain envMap of the same cube is the negative control.
import { Box3, Matrix4, Mesh, MeshBasicMaterial, MeshStandardMaterial, Scene, SphereGeometry, Vector3 } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { LocalCubemapGLTFPlugin, applyLocalCubemap, removeLocalCubemap, type GLTFLocalCubemaps } from 'three-local-cubemap';
import { createOracleRenderer, traceRoom } from './checkerRoomWalls.js';
import {
	HEIGHT, LOCAL_MAX, LOCAL_MIN, SPHERE_RADIUS, WIDTH, oracleCamera, oracleRoom, scoreReflection, type OracleResult,
} from './reflectionOracleScene.js';

export interface MXVariant {
	material: 'basic' | 'standard';
	oriented: boolean;
	/** false: three's plain envMap of the same cube, the negative control. */
	correction: boolean;
}

export interface MXResult extends OracleResult {
	/** What the plugin made of the file, as the test checks it. */
	probes: number;
	faceSize: number;
	position: number[];
	box: number[];
}

declare global {
	interface Window {
		runMXOracle: ( variant: MXVariant ) => Promise<MXResult>;
		runMXLifecycle: ( cycles: number ) => Promise<{ before: number[]; after: number[]; bound: number }>;
	}
}

const PANORAMA = [ 1024, 512 ];

/** The room from `centre` as an equirectangular PNG, top row up (three's equirectangular lookup, u from +x towards +z). */
function paintPanorama( room: ReturnType<typeof oracleRoom>[ 'room' ], centre: Vector3 ): string {

	const [ width, height ] = PANORAMA;
	const canvas = document.createElement( 'canvas' );
	canvas.width = width;
	canvas.height = height;
	const context = canvas.getContext( '2d' )!;
	const image = context.createImageData( width, height );
	const direction = new Vector3();
	for ( let row = 0; row < height; row ++ ) for ( let col = 0; col < width; col ++ ) {

		const latitude = ( 0.5 - ( row + 0.5 ) / height ) * Math.PI;
		const longitude = ( ( col + 0.5 ) / width - 0.5 ) * 2 * Math.PI;
		direction.set( Math.cos( latitude ) * Math.cos( longitude ), Math.sin( latitude ), Math.cos( latitude ) * Math.sin( longitude ) );
		const colour = traceRoom( room, centre, direction );
		const k = ( row * width + col ) * 4;
		for ( let c = 0; c < 3; c ++ ) image.data[ k + c ] = Math.round( colour[ c ] * 255 );
		image.data[ k + 3 ] = 255;

	}

	context.putImageData( image, 0, 0 );
	return canvas.toDataURL( 'image/png' );

}

/** A glTF file as Third Room writes one: the probe on a node (matrix = the room's frame at its centre), the texture embedded. */
function mxFile( matrix: Matrix4, centreLocal: Vector3, size: Vector3, panorama: string ): object {

	const node = matrix.clone().multiply( new Matrix4().makeTranslation( centreLocal ) );
	return {
		asset: { version: '2.0' }, extensionsUsed: [ 'MX_reflection_probes' ],
		extensions: { MX_reflection_probes: { reflectionProbes: [ { reflectionProbeTexture: { index: 0 }, size: size.toArray() } ] } },
		scene: 0, scenes: [ { nodes: [ 0 ] } ],
		nodes: [ { name: 'Room probe', matrix: node.elements, extensions: { MX_reflection_probes: { reflectionProbe: 0 } } } ],
		textures: [ { source: 0 } ], images: [ { uri: panorama, mimeType: 'image/png' } ],
	};

}

const renderer = createOracleRenderer( WIDTH, HEIGHT );
const loaded = new Map<boolean, Promise<GLTFLocalCubemaps>>();

const files = new Map<boolean, object>();

async function load( oriented: boolean ): Promise<GLTFLocalCubemaps> {

	const { matrix, room } = oracleRoom( oriented );
	const centreLocal = new Box3( LOCAL_MIN, LOCAL_MAX ).getCenter( new Vector3() );
	if ( ! files.has( oriented ) ) {

		const panorama = paintPanorama( room, centreLocal.clone().applyMatrix4( matrix ) );
		files.set( oriented, mxFile( matrix, centreLocal, LOCAL_MAX.clone().sub( LOCAL_MIN ), panorama ) );

	}

	const file = files.get( oriented )!;
	const loader = new GLTFLoader();
	loader.register( ( parser ) => new LocalCubemapGLTFPlugin( parser, { renderer } ) );
	const gltf = await loader.parseAsync( JSON.stringify( file ), '' );
	return gltf.userData.localCubemaps as GLTFLocalCubemaps;

}

window.runMXOracle = async ( variant: MXVariant ): Promise<MXResult> => {

	if ( ! loaded.has( variant.oriented ) ) loaded.set( variant.oriented, load( variant.oriented ) );
	const found = await loaded.get( variant.oriented )!;
	const probe = found.probes[ 0 ];
	const { matrix, room, sphereWorld } = oracleRoom( variant.oriented );
	const material = variant.material === 'basic' ? new MeshBasicMaterial( { color: 0xffffff } )
		: new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness: 0 } );
	if ( variant.correction ) applyLocalCubemap( material, probe );
	else material.envMap = probe.envMapFor( material );
	const scene = new Scene();
	const sphere = new Mesh( new SphereGeometry( SPHERE_RADIUS, 128, 64 ), material );
	sphere.position.copy( sphereWorld );
	scene.add( sphere );

	const camera = oracleCamera( matrix, sphereWorld );
	renderer.render( scene, camera );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	const result = scoreReflection( pixels, camera, room );

	if ( variant.correction ) removeLocalCubemap( material );
	material.dispose();
	sphere.geometry.dispose();
	const image = ( probe.texture.image as Array<{ width: number }> | { width: number } );
	return {
		...result, probes: found.probes.length, faceSize: Array.isArray( image ) ? image[ 0 ].width : image.width,
		position: probe.position.toArray(), box: [ ...probe.box.min.toArray(), ...probe.box.max.toArray() ],
	};

};

/** Loads the file, binds a mirror to its probe, draws a frame and frees it all, `cycles` times: renderer.info.memory before and after. */
window.runMXLifecycle = async ( cycles: number ) => {

	const memory = () => [ renderer.info.memory.geometries, renderer.info.memory.textures ];
	const { matrix, sphereWorld } = oracleRoom( false );
	const camera = oracleCamera( matrix, sphereWorld );
	const geometry = new SphereGeometry( SPHERE_RADIUS, 32, 16 );
	const before = memory();
	let bound = 0;
	for ( let i = 0; i < cycles; i ++ ) {

		const found = await load( false );
		const material = applyLocalCubemap( new MeshBasicMaterial(), found.probes[ 0 ] );
		const scene = new Scene();
		scene.add( new Mesh( geometry, material ) );
		renderer.render( scene, camera );
		bound += memory()[ 1 ] > before[ 1 ] ? 1 : 0;
		removeLocalCubemap( material );
		material.dispose();
		found.dispose();

	}

	geometry.dispose();
	renderer.renderLists.dispose();
	return { before, after: memory(), bound };

};

document.title = 'ready';
