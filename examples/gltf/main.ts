// A glTF scene with its probes inside: public/gltf/house.glb (scripts/make-gltf-house.mjs, the house
// example with a box-shaped empty per room as extras) loaded by GLTFLoader with
// LocalCubemapGLTFPlugin, which makes the rooms' LocalCubemapGroup; applyGLTFLocalCubemaps binds it
// to the file's PBR materials. The lights are the file's (the sun and a lamp per room). The probes
// are captured at start-up (the file carries no bake yet).
import { Color, Mesh, MeshStandardMaterial, NeutralToneMapping, PerspectiveCamera, Scene, SphereGeometry, Vector3 } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import GUI from 'lil-gui';
import {
	LocalCubemapGLTFPlugin, LocalCubemapHelper, applyGLTFLocalCubemaps, applyLocalCubemap, type GLTFLocalCubemaps,
} from 'three-local-cubemap';
import { addInfo, createRenderer, isTest, startLoop } from '../shared/harness.js';
import { EXAMPLES } from '../shared/catalogue.js';
import { loadingScreen, readyToDraw } from '../shared/loading.js';
import { captureProbes, startupSteps, timed } from '../shared/probes.js';

const example = EXAMPLES.find( ( e ) => e.name === 'gltf' );
loadingScreen( example?.title ?? 'A glTF scene with probes' );

/** The mirror ball and the helper: not in the cubemaps. */
const DYNAMIC_LAYER = 3;

const renderer = createRenderer();
renderer.toneMapping = NeutralToneMapping;
const scene = new Scene();
// The sky: the bake command's --background gives its captures the same.
scene.background = new Color( '#8ec5f0' );

const loader = new GLTFLoader();
loader.register( ( parser ) => new LocalCubemapGLTFPlugin( parser, { renderer } ) );
const url = `${import.meta.env.DEV ? '/' : '../'}gltf/house.glb`;
const gltf = await timed( 'load the glTF file', () => loader.loadAsync( url ) );
scene.add( gltf.scene );
const probes = gltf.userData.localCubemaps as GLTFLocalCubemaps;

// The floors and furniture (the file's PBR materials) reflect the rooms through the group.
const glossy = ( material: unknown ) => ( material as MeshStandardMaterial ).roughness < 0.9;
const bound = applyGLTFLocalCubemaps( gltf.scene, probes, { filter: glossy } );

await captureProbes( [ { name: `${probes.uncaptured.length} probes of the file`, capture: ( options ) => probes.captureAsync( renderer, scene, options ) } ] );
const captureMs = startupSteps.find( ( s ) => s.step.startsWith( 'capture' ) )?.ms ?? 0;
const names: string[] = [];
gltf.scene.traverse( ( object ) => {

	if ( probes.probeOf( object ) ) names.push( object.name );

} );

const ball = new Mesh( new SphereGeometry( 0.35, 48, 24 ), new MeshStandardMaterial( { metalness: 1, roughness: 0.05 } ) );
applyLocalCubemap( ball.material, probes.source! );
ball.position.set( 3.0, 0.5, 3.1 );
ball.layers.set( DYNAMIC_LAYER );
scene.add( ball );

const helper = new LocalCubemapHelper( probes.group ?? probes.probes[ 0 ], { mirrorBall: 0.12 } );
helper.visible = params( 'helper' );
helper.traverse( ( o ) => o.layers.set( DYNAMIC_LAYER ) );
scene.add( helper );

const camera = new PerspectiveCamera( 65, innerWidth / innerHeight, 0.05, 120 );
camera.position.set( 4.8, 1.6, 6.6 );
camera.layers.enable( DYNAMIC_LAYER );
const controls = new OrbitControls( camera, renderer.domElement );
controls.target.copy( new Vector3( 0.5, 0.6, 2.5 ) );
controls.update();

function params( name: string ): boolean {

	return new URLSearchParams( location.search ).has( name );

}

if ( ! isTest ) {

	const gui = new GUI( { title: 'glTF' } );
	gui.add( helper, 'visible' ).name( 'show probes (helper)' );

}

// The time stays out of the test image (it differs run to run).
addInfo( `<b>${example?.title ?? 'glTF'}</b><br>house.glb: ${probes.probes.length} probes from the file's extras (${names.join( ', ' )}), ` +
	`one group, bound to ${bound.length} materials.<br>Captured at start-up: ${probes.uncaptured.length} probes` +
	`${isTest ? '' : ` in ${captureMs.toFixed( 0 )} ms`} (the file carries no bake).` );

window.__example = { renderer, scene, camera, group: probes.group, probes: probes.probes, helper, ball, captureMs: () => captureMs,
	startup: startupSteps };
await readyToDraw( { renderer, scene, camera } );

startLoop( {
	renderer,
	testFrames: 2,
	frame: () => {

		controls.update();
		renderer.render( scene, camera );

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );
