import {
	BoxGeometry, Color, HemisphereLight, Mesh, MeshLambertMaterial, PerspectiveCamera, PlaneGeometry, Scene,
	SphereGeometry, WebGLRenderer,
} from 'three';
import { StereoReflector } from 'three-local-cubemap';

const renderer = new WebGLRenderer( { antialias: true } );
renderer.setSize( innerWidth, innerHeight );
document.body.appendChild( renderer.domElement );
const scene = new Scene();
scene.background = new Color( 0x202830 );
scene.add( new HemisphereLight( 0xffffff, 0x404040, 3 ) );
const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.1, 100 );
camera.position.set( 0, 1.6, 2 );
camera.lookAt( 0, 1.5, - 2 );

const ball = new Mesh( new SphereGeometry( 0.3, 32, 16 ), new MeshLambertMaterial( { color: 0xff2020 } ) );
ball.position.set( 1, 1.5, 0 );                  // in front of the mirror: seen directly and in it
const frame = new Mesh( new BoxGeometry( 4.2, 3.2, 0.1 ), new MeshLambertMaterial( { color: 0x707070 } ) );
frame.position.set( 0, 1.5, - 2.06 );
scene.add( ball, frame );

const mirror = new StereoReflector( new PlaneGeometry( 4, 3 ), { tint: 0xdddddd } );
mirror.position.set( 0, 1.5, - 2 );              // reflects towards its local +z, like PlaneGeometry faces
scene.add( mirror );

renderer.xr.enabled = true;
renderer.setAnimationLoop( () => renderer.render( scene, camera ) ); // nothing else to call
