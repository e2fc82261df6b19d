import {
	AmbientLight, BackSide, Box3, BoxGeometry, Mesh, MeshLambertMaterial, MeshStandardMaterial, PerspectiveCamera,
	PointLight, Scene, SphereGeometry, Vector3, WebGLRenderer,
} from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';

const renderer = new WebGLRenderer( { antialias: true } );
renderer.setSize( innerWidth, innerHeight );
document.body.appendChild( renderer.domElement );
const scene = new Scene();
const camera = new PerspectiveCamera( 50, innerWidth / innerHeight, 0.1, 100 );
camera.position.set( 0, 1.4, 3.5 );
camera.lookAt( 0, 1.4, 0 );

// The static shell: a room whose walls (+x, −x, ceiling, floor, +z, −z) have six colours.
const roomBox = new Box3( new Vector3( - 5, 0, - 4 ), new Vector3( 5, 4, 4 ) ); // the proxy box, world space
const walls = [ 0xcc3333, 0x33cc33, 0xeeeeee, 0x777777, 0x3366ee, 0xeecc33 ].map( ( color ) => new MeshLambertMaterial( { color, side: BackSide } ) );
const room = new Mesh( new BoxGeometry( 10, 4, 8 ), walls );
room.position.set( 0, 2, 0 );
scene.add( room, new AmbientLight( 0xffffff, 0.6 ) );
const lamp = new PointLight( 0xffffff, 30 );
lamp.position.set( 0, 3.5, 0 );
scene.add( lamp );

// Bake once from C, the static shell only: rgb = radiance, alpha = transparency.
const probe = new LocalCubemap( { position: new Vector3( 0.5, 1.4, 0.3 ), box: roomBox, resolution: 256 } );
probe.capture( renderer, scene );

// The reflective objects come after the capture (or stay off its layers): a mirror ball.
const sphere = new Mesh( new SphereGeometry( 0.8, 64, 32 ), new MeshStandardMaterial( { metalness: 1, roughness: 0 } ) );
sphere.position.set( 0, 1.4, 0 );
scene.add( sphere );
applyLocalCubemap( sphere.material, probe ); // parallax-corrected reflections; roughness still picks the blur

renderer.setAnimationLoop( () => renderer.render( scene, camera ) );
