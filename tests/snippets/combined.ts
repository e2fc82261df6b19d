import {
	AmbientLight, BackSide, Box3, BoxGeometry, CircleGeometry, DirectionalLight, Layers, Mesh, MeshLambertMaterial,
	MeshStandardMaterial, PerspectiveCamera, Scene, SphereGeometry, Vector3, WebGLRenderer,
} from 'three';
import { LocalCubemap, StereoReflector } from 'three-local-cubemap';

const renderer = new WebGLRenderer( { antialias: true } );
renderer.setSize( innerWidth, innerHeight );
document.body.appendChild( renderer.domElement );
const scene = new Scene();
const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.1, 100 );
camera.position.set( 0, 2.2, 4.5 );
camera.lookAt( 0, 0.3, 0 );

// The static room (layer 0, what the probe bakes): coloured walls around a frozen lake.
const roomBox = new Box3( new Vector3( - 4, 0, - 4 ), new Vector3( 4, 4, 6 ) );
const room = new Mesh( new BoxGeometry( 8, 4, 10 ), [ 0xcc4444, 0x44aa44, 0xdddddd, 0x555566, 0x4466cc, 0xccaa44 ].map( ( color ) => new MeshLambertMaterial( { color, side: BackSide } ) ) );
room.position.set( 0, 2, 1 );
const ambient = new AmbientLight( 0xffffff, 0.5 );
const light = new DirectionalLight( 0xffffff, 2 );
light.position.set( 1, 4, 2 );
scene.add( room, ambient, light );

// The moving things on a layer of their own: the planar pass renders only that layer.
const DYNAMIC = 3;                  // not 1 or 2: three uses those for the left and right eye in XR
const ball = new Mesh( new SphereGeometry( 0.4, 32, 16 ), new MeshStandardMaterial( { color: 0xffaa00, roughness: 0.5 } ) );
ball.position.set( 0, 0.7, 0 );
const movingThings = [ ball ];
movingThings.forEach( ( o ) => { o.layers.set( DYNAMIC ); scene.add( o ); } );
camera.layers.enable( DYNAMIC );
light.layers.enable( DYNAMIC );     // lights light only what shares a layer with the camera…
ambient.layers.enable( DYNAMIC );   // …the ambient too, or the reflected undersides are black

const probe = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: roomBox } );
probe.capture( renderer, scene );   // layer 0: the static room

const dynamic = new Layers();
dynamic.set( DYNAMIC );
const lake = new StereoReflector( new CircleGeometry( 2.6, 96 ), { probe, layers: dynamic, tint: '#d4ecff' } );
lake.rotation.x = - Math.PI / 2;
lake.position.y = 0.01;
scene.add( lake );

renderer.setAnimationLoop( ( t ) => {

	ball.position.x = 0.8 * Math.sin( t / 1000 );
	renderer.render( scene, camera );

} );
