// Cubemap shadows in emulated WebXR (iwer, both eyes side by side): three draws each eye with its
// own view matrix and its own view-space light uniforms, and the shader must still recognise the
// shadowed light in both. Returns, per eye, the floor point and brightness under every pixel.
import {
	Box3, Color, DoubleSide, Euler, Mesh, MeshBasicMaterial, MeshLambertMaterial, PerspectiveCamera, PlaneGeometry,
	PointLight, Quaternion, Scene, Vector3,
} from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';
import { createEmulatedHeadset } from './emulatedHeadset.js';
import { logGLErrors } from './glErrors.js';
import { setUncorrectedShadows } from './uncorrectedShadows.js';
import { addShadowRoomWalls } from './shadowRoomWalls.js';
import { ORACLE_ROOM, type Vec3 } from '../../oracle/shadowRoom.js';

const WIDTH = 512;
const HEIGHT = 256;

// A wide IPD: the eyes' view spaces differ by 30 cm, far beyond the light-matching tolerance.
const { device, renderer } = createEmulatedHeadset( WIDTH, HEIGHT );

const camera = new PerspectiveCamera( 90, WIDTH / HEIGHT, 0.05, 20 );
const scene = new Scene();
scene.background = new Color( 0x000000 );

// The oracle room: unlit walls with the window hole in +x, a white Lambert floor, no ambient light.
const room = ORACLE_ROOM;
const [ x0, y0, z0 ] = room.min;
const [ x1, , z1 ] = room.max;
const wallMaterial = new MeshBasicMaterial( { color: 0x404040, side: DoubleSide } );
addShadowRoomWalls( scene, room, wallMaterial );
const floorMaterial = new MeshLambertMaterial( { color: 0xffffff } );
const floor = new Mesh( new PlaneGeometry( x1 - x0, z1 - z0 ), floorMaterial );
floor.rotation.x = - Math.PI / 2;
floor.position.set( ( x0 + x1 ) / 2, y0, ( z0 + z1 ) / 2 );
scene.add( floor );

const light = new PointLight( 0xffffff, 3, 0, 0 );
scene.add( light );

const probe = new LocalCubemap( { position: new Vector3( ...room.probe ),
	box: new Box3( new Vector3( ...room.min ), new Vector3( ...room.max ) ), resolution: room.resolution } );
applyLocalCubemap( floorMaterial, probe, { reflections: false, shadows: [ { light, softness: 0.25 } ] } );

let lastPixels = new Uint8Array( 0 );
let lastSize = [ 0, 0 ];

/** Renders `count` frames; reads the default framebuffer right after the last one is drawn. */
function frames( count: number ): Promise<void> {

	return new Promise( ( resolve ) => {

		let n = 0;
		renderer.setAnimationLoop( () => {

			renderer.render( scene, camera );
			logGLErrors( renderer, `in frame ${n}` );
			if ( ++ n >= count ) {

				const gl = renderer.getContext() as WebGL2RenderingContext;
				lastSize = [ gl.drawingBufferWidth, gl.drawingBufferHeight ];
				lastPixels = new Uint8Array( lastSize[ 0 ] * lastSize[ 1 ] * 4 );
				const bound = gl.getParameter( gl.FRAMEBUFFER_BINDING ) as WebGLFramebuffer | null;
				gl.bindFramebuffer( gl.READ_FRAMEBUFFER, null );
				gl.readPixels( 0, 0, lastSize[ 0 ], lastSize[ 1 ], gl.RGBA, gl.UNSIGNED_BYTE, lastPixels );
				gl.bindFramebuffer( gl.READ_FRAMEBUFFER, bound );
				renderer.setAnimationLoop( null );
				resolve();

			}

		} );

	} );

}

const api = {

	/** `uncorrected`: the test-only negative control, the raw light direction looked up from C. */
	async run( lightPosition: Vec3, uncorrected = false ) {

		setUncorrectedShadows( floorMaterial, uncorrected );
		light.position.set( ...lightPosition );
		probe.capture( renderer, scene );

		// Standing by the -x wall, looking down at the floor in front of the window.
		device.position.set( - 1.2, 2.2, 0 );
		const q = new Quaternion().setFromEuler( new Euler( - 1.0, - Math.PI / 2, 0, 'YXZ' ) );
		device.quaternion.set( q.x, q.y, q.z, q.w );

		const session = await ( navigator as Navigator & { xr: XRSystem } )
			.xr.requestSession( 'immersive-vr', { requiredFeatures: [ 'local-floor' ] } );
		await renderer.xr.setSession( session as unknown as XRSession );
		await frames( 4 );

		const pixels = lastPixels;
		const [ width ] = lastSize;
		const eyes = renderer.xr.getCamera().cameras;
		const eyeViews = eyes.map( ( eye ) => eye.matrixWorldInverse.toArray() );

		// Every pixel of each eye whose ray meets the floor inside the room: [ x, z, red ].
		const samples = eyes.map( ( eye ) => {

			const viewport = ( eye as unknown as { viewport: { x: number; y: number; z: number; w: number } } ).viewport;
			const out: number[][] = [];
			const origin = new Vector3(), through = new Vector3();
			for ( let py = viewport.y; py < viewport.y + viewport.w; py += 2 ) for ( let px = viewport.x; px < viewport.x + viewport.z; px += 2 ) {

				const ndcX = ( px + 0.5 - viewport.x ) / viewport.z * 2 - 1;
				const ndcY = ( py + 0.5 - viewport.y ) / viewport.w * 2 - 1;
				origin.setFromMatrixPosition( eye.matrixWorld );
				through.set( ndcX, ndcY, 0.5 ).applyMatrix4( eye.projectionMatrixInverse ).applyMatrix4( eye.matrixWorld );
				const dy = through.y - origin.y;
				if ( dy >= - 1e-6 ) continue;
				const t = - origin.y / dy;
				const x = origin.x + ( through.x - origin.x ) * t, z = origin.z + ( through.z - origin.z ) * t;
				if ( x < x0 + 0.05 || x > x1 - 0.05 || z < z0 + 0.05 || z > z1 - 0.05 ) continue;
				out.push( [ x, z, pixels[ ( py * width + px ) * 4 ] ] );

			}

			return out;

		} );

		await renderer.xr.getSession()?.end();
		const viewports = eyes.map( ( eye ) => ( eye as unknown as { viewport: { toArray(): number[] } } ).viewport.toArray() );
		return { samples, eyeViews, viewports, size: lastSize };

	},

};

declare global {
	interface Window { shadowsXR: typeof api }
}

window.shadowsXR = api;
