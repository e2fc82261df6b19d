import { Box3, Mesh, MeshStandardMaterial, PerspectiveCamera, Scene, SphereGeometry, Vector3, WebGLRenderer } from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap } from 'three-local-cubemap';

const renderer = new WebGLRenderer();
const scene = new Scene();
const camera = new PerspectiveCamera();
const floor = new MeshStandardMaterial( { metalness: 1, roughness: 0.1 } );

// Once, in a page: a captured probe (or a whole group) as files, to save beside each other.
const room = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: new Box3( new Vector3( - 4, 0, - 3 ), new Vector3( 4, 3, 3 ) ) } );
room.capture( renderer, scene );
const files = await room.toFiles( renderer );            // probe.json, px.png … nz.png
for ( const { name, data } of files ) console.log( name, data.size );
// group.toFiles( renderer ): group.json, probe0-px.png …

// At start-up: the same probe back, no capture (given the renderer, its PMREM is made at once).
const probe = await LocalCubemap.load( 'probes/room/probe.json', { renderer } );
const house = await LocalCubemapGroup.load( 'probes/house/group.json', { renderer } );
applyLocalCubemap( floor, house );
scene.add( new Mesh( new SphereGeometry(), applyLocalCubemap( new MeshStandardMaterial( { metalness: 1, roughness: 0 } ), probe ) ) );
renderer.render( scene, camera );
