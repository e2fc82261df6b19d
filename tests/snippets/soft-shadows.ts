import {
	AmbientLight, Box3, BoxGeometry, DoubleSide, Mesh, MeshBasicMaterial, MeshLambertMaterial, Path,
	PerspectiveCamera, PlaneGeometry, PointLight, Scene, Shape, ShapeGeometry, Vector3, WebGLRenderer,
} from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';

const renderer = new WebGLRenderer( { antialias: true } );
renderer.setSize( innerWidth, innerHeight );
document.body.appendChild( renderer.domElement );
const scene = new Scene();
scene.add( new AmbientLight( 0xffffff, 0.25 ) );
const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.1, 100 );
camera.position.set( - 2.5, 2.4, 2.5 );
camera.lookAt( 1, 0.3, 0 );

// A 6 × 3 × 6 room, its proxy box, and a window (z −1…1, y 1…2.2) in the +x wall.
const roomBox = new Box3( new Vector3( - 3, 0, - 3 ), new Vector3( 3, 3, 3 ) );
const wallMaterial = new MeshLambertMaterial( { color: 0xd8d0c0, side: DoubleSide } );
const open = new MeshBasicMaterial( { visible: false } ); // the +x face and the floor face are made below
const walls = new Mesh( new BoxGeometry( 6, 3, 6 ), [ open, wallMaterial, wallMaterial, open, wallMaterial, wallMaterial ] );
walls.position.y = 1.5;
const outline = new Shape().moveTo( - 3, 0 ).lineTo( 3, 0 ).lineTo( 3, 3 ).lineTo( - 3, 3 ).closePath();
outline.holes.push( new Path().moveTo( - 1, 1 ).lineTo( 1, 1 ).lineTo( 1, 2.2 ).lineTo( - 1, 2.2 ).closePath() );
const windowWall = new Mesh( new ShapeGeometry( outline ), wallMaterial );
windowWall.rotation.y = - Math.PI / 2; // its shape's x runs along −z… +z, y up
windowWall.position.x = 3;
const floor = new Mesh( new PlaneGeometry( 6, 6 ), new MeshLambertMaterial( { color: 0xffffff } ) );
floor.rotation.x = - Math.PI / 2;
scene.add( walls, windowWall, floor );

const sun = new PointLight( 0xfff1d6, 400, 0, 2 );           // outside the room, by the window
sun.position.set( 7, 5, 0 );
scene.add( sun );

const probe = new LocalCubemap( { position: new Vector3( 0, 1.7, 0 ), box: roomBox, resolution: 256 } );
probe.capture( renderer, scene );                           // alpha: 1 on walls, 0 through the window

const settings = { softness: 0.3 };                         // e.g. bound to a slider
const shadow = { light: sun, softness: settings.softness };
for ( const material of [ floor.material, wallMaterial ] ) {

	applyLocalCubemap( material, probe, { reflections: false, shadows: [ shadow ] } );

}

renderer.setAnimationLoop( ( t ) => {

	sun.position.z = 3 * Math.sin( t / 3000 );                // the shadows follow: nothing else to call
	shadow.softness = settings.softness;                      // read every frame, no recompile
	renderer.render( scene, camera );

} );

export { renderer, scene, camera, sun, floor, probe };
