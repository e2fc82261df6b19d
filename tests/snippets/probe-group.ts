import {
	AmbientLight, Box3, BoxGeometry, Color, DoubleSide, Mesh, MeshLambertMaterial, MeshStandardMaterial, PerspectiveCamera,
	PlaneGeometry, PointLight, Scene, SphereGeometry, Vector3, WebGLRenderer,
} from 'three';
import { LocalCubemap, LocalCubemapGroup, LocalCubemapHelper, applyLocalCubemap } from 'three-local-cubemap';

const renderer = new WebGLRenderer( { antialias: true } );
renderer.setSize( innerWidth, innerHeight );
document.body.appendChild( renderer.domElement );
const scene = new Scene();
scene.background = new Color( 0x202020 );
const camera = new PerspectiveCamera( 50, innerWidth / innerHeight, 0.1, 100 );
camera.position.set( 0, 5, 10 );
camera.lookAt( 0, 1, 0 );

// Two rooms side by side, open at the top and the front, a warm one (x < 0) and a cool one (x > 0), and a doorway
// in the wall between them.
function room( x: number, floor: number, walls: number ) {

	const wall = new MeshLambertMaterial( { color: walls, side: DoubleSide } );
	const parts = [
		new Mesh( new PlaneGeometry( 6, 6 ).rotateX( - Math.PI / 2 ), new MeshLambertMaterial( { color: floor } ) ),
		new Mesh( new PlaneGeometry( 6, 3 ).translate( 0, 1.5, - 3 ), wall ),
		new Mesh( new PlaneGeometry( 6, 3 ).rotateY( Math.PI / 2 ).translate( 3 * Math.sign( x ), 1.5, 0 ), wall ),
	];
	parts.forEach( ( part ) => { part.position.x = x; scene.add( part ); } );

}

room( - 3, 0x994422, 0xdd6644 );
room( 3, 0x224499, 0x4466dd );
// The wall between them, with the doorway at z = 0.
const divider = new MeshLambertMaterial( { color: 0xdddddd } );
for ( const z of [ - 2, 2 ] ) scene.add( new Mesh( new BoxGeometry( 0.1, 3, 2 ), divider ).translateY( 1.5 ).translateZ( z ) );
scene.add( new AmbientLight( 0xffffff, 1 ) );
const lamp = new PointLight( 0xffffff, 40 );
lamp.position.set( 0, 4, 0 );
scene.add( lamp );

// A probe per room: `box` is the room (the projection), `influence` where the probe applies:
// the room grown by the blend distance, so the probes fade into each other through the doorway.
const warmBox = new Box3( new Vector3( - 6, 0, - 3 ), new Vector3( 0, 3, 3 ) );
const coolBox = new Box3( new Vector3( 0, 0, - 3 ), new Vector3( 6, 3, 3 ) );
const warm = new LocalCubemap( { position: new Vector3( - 3, 1.2, 0 ), box: warmBox, influence: warmBox.clone().expandByScalar( 0.6 ), blendDistance: 0.6 } );
const cool = new LocalCubemap( { position: new Vector3( 3, 1.2, 0 ), box: coolBox, influence: coolBox.clone().expandByScalar( 0.6 ), blendDistance: 0.6 } );
const house = new LocalCubemapGroup( [ warm, cool ], { fallback: null } ); // null: what no probe covers stays black
house.capture( renderer, scene );

// One material for mirror balls in both rooms: each pixel blends the probes whose influence holds it.
const mirror = applyLocalCubemap( new MeshStandardMaterial( { metalness: 1, roughness: 0.05 } ), house );
for ( const x of [ - 3, 3 ] ) {

	const ball = new Mesh( new SphereGeometry( 0.7, 64, 32 ), mirror );
	ball.position.set( x, 0.7, 0.5 );
	scene.add( ball );

}

scene.add( new LocalCubemapHelper( house ) ); // boxes, influence volumes, blend zones and C

renderer.setAnimationLoop( () => renderer.render( scene, camera ) );
