// Bake to files and load, round trip: a room with a window, captured; its probe baked to files
// (in memory, as blob: URLs) and loaded back; reflections (Basic: the cube; Standard: the PMREM),
// the soft shadow of the window and refraction rendered with each and compared. Negative controls
// built from the same files: C moved, two faces swapped, and faces written without the texel move
// that three's mirrored CubeTexture lookup needs (the wrong x flip). Then a group of two; then the
// room made brighter than 1 (a lamp, a stronger sun and ambient, tinted balls that show it): its
// KTX2 bake renders as captured, its PNG bake (clipped at 1) does not. Errors for bad files, and
// the memory a loaded probe frees.
import {
	AmbientLight, Box3, BoxGeometry, Color, DataTexture, DirectionalLight, DoubleSide, Mesh, MeshBasicMaterial,
	MeshLambertMaterial, MeshStandardMaterial, NearestFilter, PerspectiveCamera, PlaneGeometry, RGBAFormat, Scene,
	SphereGeometry, SRGBColorSpace, Vector3, WebGLCubeRenderTarget, HalfFloatType, LinearMipmapLinearFilter, WebGLRenderer,
	type Material,
} from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap, removeLocalCubemap, type BakedFile } from 'three-local-cubemap';
import { encodeFaces, quantizeFaces, readCubeFaces } from '../../../src/webgl/probe/probeBake.js';
import { faceFileNames } from '../../../src/core/files/probeFile.js';

const WIDTH = 160, HEIGHT = 120, RESOLUTION = 64;
/** Objects that are not in the capture (they only sample it). */
const DYNAMIC_LAYER = 3;

const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
renderer.setPixelRatio( 1 );
renderer.setSize( WIDTH, HEIGHT );
document.body.appendChild( renderer.domElement );

const scene = new Scene();
scene.background = new Color( '#8ec5f0' ); // the sky behind the window: coverage 0, a colour all the same
const box = new Box3( new Vector3( - 3, 0, - 2 ), new Vector3( 3, 3, 2 ) );
const window_ = { y: [ 1.0, 2.4 ], z: [ - 1.2, 0.6 ] };

/** A checker with a bright corner, so that a mirrored or swapped face shows. */
function checker( a: string, b: string, seed: number ): DataTexture {

	const n = 8, data = new Uint8Array( n * n * 4 );
	const ca = new Color( a ), cb = new Color( b );
	for ( let y = 0; y < n; y ++ ) for ( let x = 0; x < n; x ++ ) {

		const c = ( x + y ) % 2 ? ca : cb;
		const mark = x === ( seed % n ) && y < 2;
		data.set( mark ? [ 255, 255, 255, 255 ] : [ c.r * 255, c.g * 255, c.b * 255, 255 ], ( y * n + x ) * 4 );

	}

	const texture = new DataTexture( data, n, n, RGBAFormat );
	texture.magFilter = texture.minFilter = NearestFilter;
	texture.colorSpace = SRGBColorSpace;
	texture.needsUpdate = true;
	return texture;

}

function rect( material: Material, axis: 'x' | 'y' | 'z', at: number, a0: number, a1: number, b0: number, b1: number ): void {

	if ( a1 - a0 <= 0 || b1 - b0 <= 0 ) return;
	const mesh = new Mesh( new PlaneGeometry( a1 - a0, b1 - b0 ), material );
	const ca = ( a0 + a1 ) / 2, cb = ( b0 + b1 ) / 2;
	if ( axis === 'x' ) {

		mesh.rotation.y = - Math.PI / 2; mesh.position.set( at, cb, ca );

	} // a = z, b = y

	if ( axis === 'y' ) {

		mesh.rotation.x = Math.PI / 2; mesh.position.set( ca, at, cb );

	} // a = x, b = z

	if ( axis === 'z' ) mesh.position.set( ca, cb, at ); // a = x, b = y
	scene.add( mesh );

}

const wall = ( a: string, b: string, seed: number ) => new MeshLambertMaterial( { map: checker( a, b, seed ), side: DoubleSide } );
const { min, max } = box;
rect( wall( '#c0504d', '#f2dcdb', 1 ), 'x', min.x, min.z, max.z, min.y, max.y );
rect( wall( '#4f81bd', '#dbe5f1', 2 ), 'z', min.z, min.x, max.x, min.y, max.y );
rect( wall( '#9bbb59', '#ebf1de', 3 ), 'z', max.z, min.x, max.x, min.y, max.y );
rect( wall( '#8064a2', '#e5e0ec', 4 ), 'y', max.y, min.x, max.x, min.z, max.z );
const windowWall = wall( '#f79646', '#fde9d9', 5 );
rect( windowWall, 'x', max.x, min.z, window_.z[ 0 ], min.y, max.y );
rect( windowWall, 'x', max.x, window_.z[ 1 ], max.z, min.y, max.y );
rect( windowWall, 'x', max.x, window_.z[ 0 ], window_.z[ 1 ], min.y, window_.y[ 0 ] );
rect( windowWall, 'x', max.x, window_.z[ 0 ], window_.z[ 1 ], window_.y[ 1 ], max.y );
// The floor takes the sun through the window, shadowed by the probe's alpha.
const floor = new MeshLambertMaterial( { map: checker( '#7f7f7f', '#d8d8d8', 6 ), side: DoubleSide } );
rect( floor, 'y', min.y, min.x, max.x, min.z, max.z );
const block = new Mesh( new BoxGeometry( 0.8, 1.2, 0.8 ), new MeshLambertMaterial( { color: '#f1c232' } ) );
block.position.set( - 2, 0.6, 1.2 );
scene.add( block );

const ambient = new AmbientLight( 0xffffff, 0.6 );
scene.add( ambient );
const sun = new DirectionalLight( 0xffffff, 2.2 );
sun.position.set( 8, 5, - 1 );
scene.add( sun );

// What samples the probe: a mirror ball (the cube), a rough metal ball (the PMREM), a glass ball (refraction).
const mirror = new MeshBasicMaterial( { color: 0xffffff } );
const metal = new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness: 0.25 } );
const glass = new MeshBasicMaterial( { color: 0xffffff } );
[[ mirror, - 1.3 ], [ metal, 0 ], [ glass, 1.3 ]].forEach( ( [ material, x ] ) => {

	const ball = new Mesh( new SphereGeometry( 0.6, 32, 16 ), material as Material );
	ball.position.set( x as number, 1.1, 0 );
	ball.layers.set( DYNAMIC_LAYER );
	scene.add( ball );

} );

// A ceiling lamp far above 1, shown only in the HDR part.
const lamp = new Mesh( new BoxGeometry( 1.2, 0.05, 0.6 ), new MeshBasicMaterial() );
lamp.material.color.setRGB( 8, 7, 5 );
lamp.position.set( - 0.5, max.y - 0.05, - 0.6 );
lamp.visible = false;
scene.add( lamp );

/** The HDR room: radiance above 1 (lamp, sun through the window, walls in a strong ambient), balls dark enough to show it. */
function brighten( on: boolean ): void {

	lamp.visible = on;
	sun.intensity = on ? 7 : 2.2;
	ambient.intensity = on ? 5 : 0.6;
	mirror.color.setScalar( on ? 0.3 : 1 );
	metal.color.setScalar( on ? 0.35 : 1 );
	glass.color.setScalar( on ? 0.35 : 1 );

}

const camera = new PerspectiveCamera( 70, WIDTH / HEIGHT, 0.05, 50 );
camera.position.set( - 0.4, 1.6, 1.9 );
camera.lookAt( 0.3, 0.8, - 0.6 );
camera.layers.enable( DYNAMIC_LAYER );

function bind( probe: LocalCubemap | LocalCubemapGroup | null ): void {

	for ( const m of [ mirror, metal, glass, floor ] ) removeLocalCubemap( m );
	if ( ! probe ) return;
	applyLocalCubemap( mirror, probe );
	applyLocalCubemap( metal, probe );
	applyLocalCubemap( glass, probe, { reflections: false, refraction: { ior: 1.45, thickness: 1.2 } } );
	applyLocalCubemap( floor, probe, { reflections: false, shadows: [ { light: sun, softness: 0.4 } ] } );

}

function pixels(): Uint8Array {

	renderer.render( scene, camera );
	const gl = renderer.getContext();
	const out = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, out );
	return out;

}

/** The golden-image measure: pixels whose largest channel difference exceeds 12 / 255, as a fraction. */
function differing( a: Uint8Array, b: Uint8Array ): number {

	let n = 0;
	for ( let i = 0; i < a.length; i += 4 ) {

		const d = Math.max( Math.abs( a[ i ] - b[ i ] ), Math.abs( a[ i + 1 ] - b[ i + 1 ] ), Math.abs( a[ i + 2 ] - b[ i + 2 ] ) );
		if ( d > 12 ) n ++;

	}

	return n / ( a.length / 4 );

}

const urls: string[] = [];
function blobUrl( blob: Blob ): string {

	const url = URL.createObjectURL( blob );
	urls.push( url );
	return url;

}

/** The baked files in memory: each face (or KTX2 cube) as a blob: URL, the JSON rewritten to point at them (and changed by `edit`). */
async function serve( files: BakedFile[], edit: ( json: Record<string, unknown> ) => void = () => {} ): Promise<string> {

	const [ main, ...faces ] = files;
	const byName = new Map( faces.map( ( f ) => [ f.name, blobUrl( f.data ) ] ) );
	const json = JSON.parse( await main.data.text() );
	const relink = ( entry: { faces?: string[]; cube?: string } ) => {

		if ( entry.faces ) entry.faces = entry.faces.map( ( name ) => byName.get( name ) ?? name );
		if ( entry.cube ) entry.cube = byName.get( entry.cube ) ?? entry.cube;

	};

	if ( json.probes ) json.probes.forEach( relink ); else relink( json );
	edit( json );
	return blobUrl( new Blob( [ JSON.stringify( json ) ], { type: 'application/json' } ) );

}

async function message( promise: Promise<unknown> ): Promise<string> {

	try {

		await promise;
		return 'resolved';

	} catch ( error ) {

		return ( error as Error ).message;

	}

}

/** The room brighter than 1: captured vs its KTX2 bake (auto picks it) vs its PNG bake (clipped); bad KTX2 files. */
async function runHDR() {

	brighten( true );
	const probe = new LocalCubemap( { position: new Vector3( 0.4, 1.3, - 0.3 ), box, resolution: RESOLUTION } );
	bind( probe );
	probe.capture( renderer, scene );
	const reference = pixels();
	const memoryBefore = { ...renderer.info.memory };

	const files = await probe.toFiles( renderer ); // format 'auto'
	const json = JSON.parse( await files[ 0 ].data.text() );
	const warnings: string[] = [];
	const warn = console.warn;
	console.warn = ( ...args: unknown[] ) => {

		warnings.push( args.join( ' ' ) );

	};

	let pngFiles: BakedFile[];
	try {

		pngFiles = await probe.toFiles( renderer, { format: 'png' } );

	} finally {

		console.warn = warn;

	}

	const loaded = await LocalCubemap.load( await serve( files ), { renderer } );
	bind( loaded );
	const ktx2 = pixels();
	const loadedState = {
		type: loaded.texture.type, isCubeTexture: loaded.texture.isCubeTexture, flipX: loaded.shadowUniforms.localCubemapShadowFlipX.value,
		maxLevel: loaded.shadowUniforms.localCubemapShadowMaxLevel.value, environmentIsPMREM: loaded.environmentTexture !== loaded.texture,
		resolution: loaded.toJSON().resolution,
	};
	// What the committed example files use: radiance rounded to 7 mantissa bits (the coverage exact).
	const roundedFiles = await probe.toFiles( renderer, { mantissaBits: 7 } );
	const rounded = await LocalCubemap.load( await serve( roundedFiles ), { renderer } );
	bind( rounded );
	const ktx2Rounded = pixels();
	const pngProbe = await LocalCubemap.load( await serve( pngFiles ), { renderer } );
	bind( pngProbe );
	const png = pixels();
	bind( probe );
	loaded.dispose();
	rounded.dispose();
	pngProbe.dispose();
	const memoryAfter = { ...renderer.info.memory };

	// Bad KTX2 files: each error names the problem.
	const cube = new Uint8Array( await files[ 1 ].data.arrayBuffer() );
	const patched = ( at: number, value: number ) => {

		const copy = cube.slice();
		new DataView( copy.buffer ).setUint32( at, value, true );
		return blobUrl( new Blob( [ copy ] ) );

	};

	const withCube = ( url: string, edit: ( j: Record<string, unknown> ) => void = () => {} ) => serve( files, ( j ) => {

		j.cube = url; edit( j );

	} );
	const errors = {
		vkFormat: await message( LocalCubemap.load( await withCube( patched( 12, 37 ) ) ) ),
		faceCount: await message( LocalCubemap.load( await withCube( patched( 36, 1 ) ) ) ),
		notKTX2: await message( LocalCubemap.load( await withCube( blobUrl( pngFiles[ 1 ].data ) ) ) ),
		size: await message( LocalCubemap.load( await serve( files, ( j ) => {

			j.resolution = 32; j.levels = 6;

		} ) ) ),
		levels: await message( LocalCubemap.load( await serve( files, ( j ) => {

			j.levels = 5;

		} ) ) ),
		missing: await message( LocalCubemap.load( await withCube( '/tests/browser/pages/no-such-cube.ktx2' ) ) ),
	};

	probe.dispose();
	brighten( false );
	return {
		json, names: files.map( ( f ) => f.name ), pngNames: pngFiles.map( ( f ) => f.name ), warnings, loadedState, errors,
		bytes: { ktx2: files.reduce( ( n, f ) => n + f.data.size, 0 ), ktx2Rounded: roundedFiles.reduce( ( n, f ) => n + f.data.size, 0 ),
			png: pngFiles.reduce( ( n, f ) => n + f.data.size, 0 ) },
		ktx2: differing( reference, ktx2 ), ktx2Rounded: differing( reference, ktx2Rounded ), png: differing( reference, png ), memoryBefore,
		memoryAfter,
		roundedRadiance: JSON.parse( await roundedFiles[ 0 ].data.text() ).radiance,
	};

}

async function run() {

	// The probe renders into a target of the test's own, so that the controls can read its faces raw.
	const target = new WebGLCubeRenderTarget( RESOLUTION,
		{ type: HalfFloatType, generateMipmaps: true, minFilter: LinearMipmapLinearFilter } );
	const probeOptions = { position: new Vector3( 0.4, 1.3, - 0.3 ), box };
	const captured = new LocalCubemap( { ...probeOptions, texture: target } );
	captured.distanceRoughness = 0.5;
	bind( captured );
	captured.capture( renderer, scene );
	const reference = pixels();

	const files = await captured.toFiles( renderer );
	const json = JSON.parse( await files[ 0 ].data.text() );
	const bytes = files.reduce( ( n, f ) => n + f.data.size, 0 );

	const memoryBefore = { ...renderer.info.memory };
	const loadStart = performance.now();
	const loaded = await LocalCubemap.load( await serve( files ), { renderer } );
	const loadMs = performance.now() - loadStart;
	bind( loaded );
	const roundTrip = pixels();
	const loadedState = {
		position: loaded.position.toArray(), box: [ loaded.box.min.toArray(), loaded.box.max.toArray() ],
		distanceRoughness: loaded.distanceRoughness, flipX: loaded.shadowUniforms.localCubemapShadowFlipX.value,
		maxLevel: loaded.shadowUniforms.localCubemapShadowMaxLevel.value, environmentIsPMREM: loaded.environmentTexture !== loaded.texture,
	};
	loaded.dispose();
	const memoryAfter = { ...renderer.info.memory };

	// Negative controls, each from the same files: what a bake or a load must not get wrong.
	async function control( url: string ): Promise<number> {

		const probe = await LocalCubemap.load( url, { renderer } );
		bind( probe );
		const image = pixels();
		bind( null );
		probe.dispose();
		return differing( reference, image );

	}

	const moved = await control( await serve( files, ( j ) => {

		( j.position as number[] )[ 0 ] += 0.8;

	} ) );
	const swapped = await control( await serve( files, ( j ) => {

		const f = j.faces as string[]; [ f[ 4 ], f[ 5 ] ] = [ f[ 5 ], f[ 4 ] ];

	} ) );
	// The faces as the render target stores them, without the texel move for three's mirrored lookup.
	const raw = await encodeFaces( quantizeFaces( readCubeFaces( renderer, target ) ).faces, RESOLUTION, faceFileNames() );
	const unflipped = await control( await serve( [ files[ 0 ], ...raw ] ) );

	// A group of two probes, baked and loaded: the same reflections, shadows and refraction.
	const left = new LocalCubemap( { position: new Vector3( - 1.5, 1.3, 0 ), box,
		influence: new Box3( new Vector3( - 3, 0, - 2 ), new Vector3( 0.5, 3, 2 ) ), blendDistance: 0.8, priority: 1, resolution: RESOLUTION } );
	const right = new LocalCubemap( { position: new Vector3( 1.5, 1.3, 0 ), box, resolution: RESOLUTION } );
	const group = new LocalCubemapGroup( [ left, right ], { maxProbesPerMaterial: 2 } );
	group.capture( renderer, scene );
	bind( group );
	const groupReference = pixels();
	const groupFiles = await group.toFiles( renderer );
	const loadedGroup = await LocalCubemapGroup.load( await serve( groupFiles ), { renderer } );
	bind( loadedGroup );
	const groupRoundTrip = pixels();
	const groupState = loadedGroup.probes.map( ( p ) => ( { position: p.position.toArray(), priority: p.priority,
		blendDistance: p.blendDistance, influence: p.influence?.max.toArray() ?? null } ) );
	const hdr = await runHDR();
	// Last, the scene without the probe: a material rendered unbound and then bound again would keep
	// the uniforms of its first binding (three reuses a cached program's uniforms only while it is
	// the material's current one), so nothing is bound after this.
	bind( null );
	const unbound = pixels();
	loadedGroup.dispose();
	group.dispose();

	// Bad files: each error names the problem.
	const png = raw[ 0 ].data;
	const small = await encodeFaces( quantizeFaces( Array.from( { length: 6 }, () => new Float32Array( 16 * 16 * 4 ) ) ).faces, 16,
		faceFileNames() );
	const errors = {
		missing: await message( LocalCubemap.load( '/tests/browser/pages/no-such-probe.json' ) ),
		notJson: await message( LocalCubemap.load( blobUrl( png ) ) ),
		notProbe: await message( LocalCubemap.load( blobUrl( new Blob( [ '{ "format": "something" }' ] ) ) ) ),
		faceMissing: await message( LocalCubemap.load( await serve( files, ( j ) => {

			( j.faces as string[] )[ 2 ] = '/tests/browser/pages/no-such-face.png';

		} ) ) ),
		faceNotImage: await message( LocalCubemap.load( await serve( files, ( j ) => {

			( j.faces as string[] )[ 1 ] = blobUrl( new Blob( [ 'text' ] ) );

		} ) ) ),
		faceSize: await message( LocalCubemap.load( await serve( [ files[ 0 ], ...small ] ) ) ),
		outsideBox: await message( LocalCubemap.load( await serve( files, ( j ) => {

			( j.position as number[] )[ 1 ] = 9;

		} ) ) ),
		groupProbe: await message( LocalCubemapGroup.load( await serve( groupFiles, ( j ) => {

			( j.probes as Array<{ near: unknown }> )[ 1 ].near = 'x';

		} ) ) ),
	};

	captured.dispose();
	target.dispose();
	urls.forEach( ( url ) => URL.revokeObjectURL( url ) );

	return {
		json, bytes, names: files.map( ( f ) => f.name ), loadMs, loadedState, memoryBefore, memoryAfter,
		roundTrip: differing( reference, roundTrip ), unbound: differing( reference, unbound ),
		controls: { moved, swapped, unflipped },
		group: { roundTrip: differing( groupReference, groupRoundTrip ), unbound: differing( groupReference, unbound ), state: groupState },
		hdr,
		errors,
	};

}

declare global {

	interface Window { bakeRoundTrip: { run: typeof run } }

}

window.bakeRoundTrip = { run };

