import {
	AmbientLight, BackSide, Box3, BoxGeometry, Color, Mesh, MeshLambertMaterial, MeshStandardMaterial, PerspectiveCamera,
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

// The quick start's room: walls (+x, −x, ceiling, floor, +z, −z) of six colours.
const roomBox = new Box3( new Vector3( - 5, 0, - 4 ), new Vector3( 5, 4, 4 ) );
const colours = [ 0xcc3333, 0x33cc33, 0xeeeeee, 0x777777, 0x3366ee, 0xeecc33 ];
const room = new Mesh( new BoxGeometry( 10, 4, 8 ), colours.map( ( color ) => new MeshLambertMaterial( { color, side: BackSide } ) ) );
room.position.set( 0, 2, 0 );
const lamp = new PointLight( 0xffffff, 30 );
lamp.position.set( 0, 3.5, 0 );
scene.add( room, lamp, new AmbientLight( 0xffffff, 0.6 ) );

// The glass ball stays out of the capture (layer 3, which the camera sees too), and the probe sits at its centre.
const GLASS = 3;
const radius = 0.8;
const glass = new Mesh( new SphereGeometry( radius, 64, 32 ), new MeshStandardMaterial( { roughness: 0 } ) );
glass.position.set( 0, 1.4, 0 );
glass.layers.set( GLASS );
camera.layers.enable( GLASS );
scene.add( glass );
const probe = new LocalCubemap( { position: glass.position.clone(), box: roomBox, resolution: 256 } );
probe.capture( renderer, scene ); // layer 0: the room only

// Two interfaces through a solid sphere (thickness = its diameter), mixed with the reflection by Fresnel.
applyLocalCubemap( glass.material, probe, {
	refraction: { ior: 1.5, thickness: 2 * radius, dispersion: 1, absorption: new Color( 0.9, 0.97, 1 ) },
} );

renderer.setAnimationLoop( () => renderer.render( scene, camera ) );
