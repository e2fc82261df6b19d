import { Mesh, MeshStandardMaterial, PerspectiveCamera, Scene, SphereGeometry, WebGLRenderer } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { LocalCubemapGLTFPlugin, LocalCubemapGroup, applyGLTFLocalCubemaps, applyLocalCubemap, type GLTFLocalCubemaps } from 'three-local-cubemap';

const renderer = new WebGLRenderer( { antialias: true } );
renderer.setSize( innerWidth, innerHeight );
document.body.appendChild( renderer.domElement );
const scene = new Scene();
const camera = new PerspectiveCamera( 65, innerWidth / innerHeight, 0.05, 100 );
camera.position.set( 4.8, 1.6, 6.6 );
camera.lookAt( 0.5, 0.6, 2.5 );

// The plugin reads the file's probes (extras.localCubemap, MX_reflection_probes) into LocalCubemaps.
const loader = new GLTFLoader();
loader.register( ( parser ) => new LocalCubemapGLTFPlugin( parser, { renderer } ) );
const gltf = await loader.loadAsync( 'house.glb' );
scene.add( gltf.scene );
const probes = gltf.userData.localCubemaps as GLTFLocalCubemaps;

// Either capture them here, or load what `npx three-local-cubemap bake house.glb` wrote.
const baked = new URLSearchParams( location.search ).has( 'baked' );
const source = baked ? await LocalCubemapGroup.load( 'house-probes/group.json', { renderer } ) : probes.group!;
if ( ! baked ) probes.capture( renderer, scene );

// Every glossy material of the file reflects its room; a mirror ball added after the capture too.
applyGLTFLocalCubemaps( gltf.scene, baked ? { ...probes, source } : probes,
	{ filter: ( material ) => ( material as MeshStandardMaterial ).roughness < 0.9 } );
const ball = new Mesh( new SphereGeometry( 0.35, 48, 24 ), new MeshStandardMaterial( { metalness: 1, roughness: 0.05 } ) );
ball.position.set( 3.0, 0.5, 3.1 );
scene.add( ball );
applyLocalCubemap( ball.material, source );

renderer.setAnimationLoop( () => renderer.render( scene, camera ) );
