// Programs, memory and renderer state around probes and materials, on a real WebGL2 context.
import {
	AmbientLight, Box3, BoxGeometry, Color, Matrix4, Mesh, MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial,
	MeshPhysicalMaterial, MeshStandardMaterial, PerspectiveCamera, Scene, SphereGeometry, Vector3, Vector4,
	WebGLRenderTarget, WebGLRenderer, type Material,
} from 'three';
import { LocalCubemap, applyLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';

const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
renderer.setPixelRatio( 1 );
renderer.setSize( 128, 96 );
document.body.appendChild( renderer.domElement );

function glErrors(): number[] {

	const gl = renderer.getContext();
	const errors: number[] = [];
	for ( let e = gl.getError(); e !== gl.NO_ERROR && errors.length < 8; e = gl.getError() ) errors.push( e );
	return errors;

}

interface Room { scene: Scene; camera: PerspectiveCamera; dispose(): void }

/** A small lit room with a few coloured boxes, and whatever meshes a test adds. */
function makeRoom(): Room {

	const scene = new Scene();
	scene.background = new Color( 0x102030 );
	const disposables: Array<{ dispose(): void }> = [];
	const add = ( geometry: BoxGeometry, colour: number, at: Vector3, backSide = false ) => {

		const material = new MeshLambertMaterial( { color: colour, side: backSide ? 1 : 0 } );
		const mesh = new Mesh( geometry, material );
		mesh.position.copy( at );
		scene.add( mesh );
		disposables.push( geometry, material );

	};

	add( new BoxGeometry( 8, 4, 8 ), 0x887766, new Vector3( 0, 2, 0 ), true );
	add( new BoxGeometry( 1, 1, 1 ), 0xff3300, new Vector3( 2, 0.5, - 2 ) );
	add( new BoxGeometry( 1, 2, 1 ), 0x0066ff, new Vector3( - 2.5, 1, 1.5 ) );
	scene.add( new AmbientLight( 0xffffff, 2 ) );
	const camera = new PerspectiveCamera( 60, 128 / 96, 0.05, 50 );
	camera.position.set( 2.5, 1.6, 3 );
	camera.lookAt( 0, 0.8, 0 );
	return { scene, camera, dispose: () => disposables.forEach( ( d ) => d.dispose() ) };

}

const roomBox = () => new Box3( new Vector3( - 4, 0, - 4 ), new Vector3( 4, 4, 4 ) );

function pixelsHash(): number {

	const gl = renderer.getContext();
	const pixels = new Uint8Array( 128 * 96 * 4 );
	gl.readPixels( 0, 0, 128, 96, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	let hash = 0;
	for ( let i = 0; i < pixels.length; i ++ ) hash = ( hash * 31 + pixels[ i ] ) >>> 0;
	return hash;

}

function programOf( material: Material ): unknown {

	return ( renderer.properties.get( material ) as { currentProgram?: unknown } ).currentProgram;

}

const api = {

	/** Materials of one type and configuration share one program, whatever their probe. */
	programSharing() {

		const room = makeRoom();
		const probeA = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: roomBox(), resolution: 32 } ).capture( renderer, room.scene );
		const probeB = new LocalCubemap( { position: new Vector3( 1, 1, - 1 ), box: roomBox(), resolution: 32 } ).capture( renderer, room.scene );
		const geometry = new SphereGeometry( 0.4, 16, 8 );
		const types = [ MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshStandardMaterial, MeshPhysicalMaterial ];
		const groups: Material[][] = types.map( ( Type, t ) => [ 0, 1, 2 ].map( ( k ) => {

			const material = applyLocalCubemap( new Type( { color: new Color().setHSL( k / 3, 0.5, 0.5 ) } ), k === 1 ? probeB : probeA );
			const mesh = new Mesh( geometry, material );
			mesh.position.set( - 2 + t, 0.5 + k * 0.8, 0 );
			room.scene.add( mesh );
			return material;

		} ) );
		const before = renderer.info.programs?.length ?? 0;
		renderer.render( room.scene, room.camera );
		const after = renderer.info.programs?.length ?? 0;
		const distinctPerType = groups.map( ( g ) => new Set( g.map( programOf ) ).size );
		const distinctOverall = new Set( groups.flat().map( programOf ) ).size;
		return { newPrograms: after - before, distinctPerType, distinctOverall, errors: glErrors() };

	},

	/** Moving the probe, its box or the box matrix changes the image and compiles nothing. */
	moveWithoutRecompile() {

		const room = makeRoom();
		const probe = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: roomBox(), resolution: 64 } ).capture( renderer, room.scene );
		const floor = new Mesh( new BoxGeometry( 7.9, 0.02, 7.9 ), applyLocalCubemap( new MeshStandardMaterial( { roughness: 0.05, metalness: 1 } ), probe ) );
		floor.position.y = 0.01;
		const ball = new Mesh( new SphereGeometry( 0.5, 32, 16 ), applyLocalCubemap( new MeshBasicMaterial(), probe ) );
		ball.position.set( 0, 1, 0 );
		room.scene.add( floor, ball );

		renderer.render( room.scene, room.camera );
		const programs = renderer.info.programs?.length ?? 0;
		const hashes = [ pixelsHash() ];

		probe.position.set( 1.2, 1.1, - 0.8 );
		probe.update();
		renderer.render( room.scene, room.camera );
		hashes.push( pixelsHash() );

		probe.box.max.set( 5, 5, 5 );
		probe.update();
		renderer.render( room.scene, room.camera );
		hashes.push( pixelsHash() );

		probe.boxMatrix.makeRotationY( 0.3 );
		probe.update();
		renderer.render( room.scene, room.camera );
		hashes.push( pixelsHash() );

		return { programsBefore: programs, programsAfter: renderer.info.programs?.length ?? 0, distinctImages: new Set( hashes ).size, errors: glErrors() };

	},

	/**
	 * Rebinding a rendered material to another probe with the same options (same program) must
	 * render exactly what a material bound to that probe from the start renders.
	 */
	rebindToAnotherProbe() {

		const room = makeRoom();
		const probeA = new LocalCubemap( { position: new Vector3( - 2, 0.5, - 2 ), box: new Box3( new Vector3( - 3, 0, - 3 ), new Vector3( 3, 3, 3 ) ), resolution: 32 } ).capture( renderer, room.scene );
		const probeB = new LocalCubemap( { position: new Vector3( 1, 2, 1 ), box: roomBox(), resolution: 32 } ).capture( renderer, room.scene );
		const geometry = new SphereGeometry( 0.9, 32, 16 );
		const rebound = applyLocalCubemap( new MeshStandardMaterial( { metalness: 1, roughness: 0 } ), probeA );
		const mesh = new Mesh( geometry, rebound );
		mesh.position.set( 0, 1, 0 );
		room.scene.add( mesh );
		renderer.render( room.scene, room.camera );
		const withA = pixelsHash();
		applyLocalCubemap( rebound, probeB );
		renderer.render( room.scene, room.camera );
		const rebind = pixelsHash();
		mesh.material = applyLocalCubemap( new MeshStandardMaterial( { metalness: 1, roughness: 0 } ), probeB );
		renderer.render( room.scene, room.camera );
		const fresh = pixelsHash();
		return { withA, rebind, fresh, errors: glErrors() };

	},

	/** Create/capture/apply/render/dispose cycles leave memory and programs where they started. */
	disposeCycles( cycles: number ) {

		const start = { ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 };
		for ( let n = 0; n < cycles; n ++ ) {

			const room = makeRoom();
			const probe = new LocalCubemap( { position: new Vector3( 0.3, 1.5, - 0.2 ), box: roomBox(), resolution: 32, boxMatrix: new Matrix4() } );
			const materials = [ new MeshBasicMaterial(), new MeshStandardMaterial( { roughness: 0.3 } ), new MeshPhongMaterial() ];
			const geometry = new SphereGeometry( 0.4, 16, 8 );
			materials.forEach( ( m, i ) => {

				applyLocalCubemap( m, probe );
				const mesh = new Mesh( geometry, m );
				mesh.position.set( i - 1, 1, 0 );
				room.scene.add( mesh );

			} );
			probe.capture( renderer, room.scene ); // with bound materials in the scene: the feedback guard
			renderer.render( room.scene, room.camera );
			probe.capture( renderer, room.scene );
			renderer.render( room.scene, room.camera );
			removeLocalCubemap( materials[ 2 ] );
			renderer.render( room.scene, room.camera );

			materials.forEach( ( m ) => m.dispose() );
			geometry.dispose();
			probe.dispose();
			room.dispose();

		}

		const end = { ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 };
		return { start, end, errors: glErrors() };

	},

	/** A capture leaves the renderer's target, viewport, clear state and settings as it found them. */
	captureKeepsRendererState() {

		const room = makeRoom();
		const target = new WebGLRenderTarget( 64, 48 );
		renderer.setRenderTarget( target );
		renderer.setClearColor( 0x123456, 0.25 );
		renderer.autoClear = false;
		renderer.setViewport( 3, 4, 50, 40 );
		const viewport = new Vector4();
		const read = () => ( {
			target: renderer.getRenderTarget() === target,
			clearColor: renderer.getClearColor( new Color() ).getHex(),
			clearAlpha: renderer.getClearAlpha(),
			autoClear: renderer.autoClear,
			viewport: renderer.getViewport( viewport ).toArray(),
			activeCubeFace: renderer.getActiveCubeFace(),
			mipmapLevel: renderer.getActiveMipmapLevel(),
			xr: renderer.xr.enabled,
			background: ( room.scene.background as Color ).getHex(),
		} );
		const before = read();
		const probe = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: roomBox(), resolution: 32 } );
		probe.capture( renderer, room.scene );
		const after = read();
		renderer.setRenderTarget( null );
		renderer.autoClear = true;
		renderer.setClearColor( 0x000000, 0 );
		renderer.setViewport( 0, 0, 128, 96 );
		probe.dispose();
		target.dispose();
		room.dispose();
		return { before, after, errors: glErrors() };

	},

};

declare global {
	interface Window { lifecycle: typeof api }
}

window.lifecycle = api;
document.title = 'ready';
