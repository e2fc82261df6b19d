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

// The quick start's room: walls (+x, −x, ceiling, floor, +z, −z) of six colours, one probe.
const roomBox = new Box3( new Vector3( - 5, 0, - 4 ), new Vector3( 5, 4, 4 ) );
const colours = [ 0xcc3333, 0x33cc33, 0xeeeeee, 0x777777, 0x3366ee, 0xeecc33 ];
const walls = colours.map( ( color ) => new MeshLambertMaterial( { color, side: BackSide } ) );
const room = new Mesh( new BoxGeometry( 10, 4, 8 ), walls );
room.position.set( 0, 2, 0 );
const lamp = new PointLight( 0xffffff, 30 );
lamp.position.set( 0, 3.5, 0 );
scene.add( room, lamp, new AmbientLight( 0xffffff, 0.6 ) );
const probe = new LocalCubemap( { position: new Vector3( 0.5, 1.4, 0.3 ), box: roomBox, resolution: 256 } );
probe.capture( renderer, scene );

// Left: the corrected lookup. Right: the same probe's PMREM as a plain envMap, the lookup three
// makes for an environment infinitely far away. No second PMREM is made: it is the probe's own.
const corrected = new Mesh( new SphereGeometry( 0.6, 64, 32 ), new MeshStandardMaterial( { metalness: 1, roughness: 0 } ) );
corrected.position.set( - 1.2, 1.4, 1 );
applyLocalCubemap( corrected.material, probe );
const uncorrected = new Mesh( new SphereGeometry( 0.6, 64, 32 ), new MeshStandardMaterial( { metalness: 1, roughness: 0 } ) );
uncorrected.position.set( 1, 1.4, 1 );
uncorrected.material.envMap = probe.environmentTexture; // for Basic, Lambert and Phong: probe.texture
scene.add( corrected, uncorrected );

renderer.setAnimationLoop( () => renderer.render( scene, camera ) );

export { probe, corrected, uncorrected };
