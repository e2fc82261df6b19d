// A ShaderMaterial of your own can use the same chunks: register them, then #include them.
import { Color, Mesh, PerspectiveCamera, Scene, ShaderMaterial, SphereGeometry, TorusKnotGeometry, Vector3 } from 'three';
import { LocalCubemap, registerLocalCubemapChunks } from 'three-local-cubemap';
import { addInfo, createRenderer, startLoop } from '../shared/harness.js';
import { createRoom } from '../shared/room.js';
import { addModeSwitch, captureLive, loadingScreen, readyToDraw } from '../shared/loading.js';
import { captureProbes, loadBakedProbes, startupSteps } from '../shared/probes.js';

loadingScreen( 'The chunks in a ShaderMaterial' );

const renderer = createRenderer();
const scene = new Scene();
scene.background = new Color( '#202020' );
const camera = new PerspectiveCamera( 55, innerWidth / innerHeight, 0.05, 100 );
camera.position.set( 3.5, 2.2, 4.5 );
camera.lookAt( 0, 1.2, 0 );
/** The shiny objects: off the capture's layer, or a capture would draw them into the cube they sample. */
const DYNAMIC_LAYER = 3; // 1 and 2 are three's eye layers in WebXR
camera.layers.enable( DYNAMIC_LAYER );

const room = createRoom( new Vector3( 8, 4, 8 ), new Vector3( 0, 2, 0 ) );
for ( const material of room.materials ) {

	// Unlit walls: this example has no lights.
	( material as unknown as { emissive: Color; emissiveMap: unknown; map: unknown } ).emissive?.set( 0xffffff );
	( material as unknown as { emissiveMap: unknown; map: unknown } ).emissiveMap = ( material as unknown as { map: unknown } ).map;

}

scene.add( room.group );

let probe: LocalCubemap;
if ( captureLive ) {

	probe = new LocalCubemap( { position: new Vector3( 0, 1.5, 0 ), box: room.box, resolution: 128 } );
	await captureProbes( [ { name: 'the room', capture: ( options ) => probe.captureAsync( renderer, scene, options ) } ] );

} else {

	[ probe ] = await loadBakedProbes( 'shader-material', [ 'probe' ], renderer );

}

registerLocalCubemapChunks(); // puts localcubemap_* into THREE.ShaderChunk, once

const material = new ShaderMaterial( {
	defines: { USE_LOCAL_CUBEMAP: '' },
	uniforms: {
		localCubemap: probe.uniform,
		probeTexture: { value: probe.texture },
		// three samples a cube of images (a loaded probe) mirrored in x, a cube render target (a captured one) not.
		probeFlipX: { value: probe.texture.isRenderTargetTexture ? 1 : - 1 },
	},
	vertexShader: /* glsl */`
		#include <common>
		#include <localcubemap_pars_vertex>
		varying vec3 vNormalWorld;
		void main() {
			vec3 transformed = position;
			#include <localcubemap_vertex>
			vNormalWorld = normalize( mat3( modelMatrix ) * normal );
			gl_Position = projectionMatrix * viewMatrix * vec4( vLocalCubemapWorldPosition, 1.0 );
		}`,
	fragmentShader: /* glsl */`
		#include <common>
		#include <localcubemap_pars_fragment>
		uniform samplerCube probeTexture;
		uniform float probeFlipX;
		varying vec3 vNormalWorld;
		void main() {
			vec3 view = normalize( vLocalCubemapWorldPosition - cameraPosition );
			vec3 reflected = reflect( view, normalize( vNormalWorld ) );
			// Sample along C→P, where the reflected ray leaves the proxy box.
			vec3 lookup = localCubemapCorrectDirection( vLocalCubemapWorldPosition, reflected );
			gl_FragColor = vec4( textureCube( probeTexture, vec3( probeFlipX * lookup.x, lookup.yz ) ).rgb, 1.0 );
			#include <colorspace_fragment>
		}`,
} );

const knot = new Mesh( new TorusKnotGeometry( 0.6, 0.22, 160, 24 ), material );
knot.position.set( - 0.9, 1.3, 0 );
knot.layers.set( DYNAMIC_LAYER );
scene.add( knot );
const ball = new Mesh( new SphereGeometry( 0.55, 48, 24 ), material );
ball.position.set( 1.0, 0.9, 0.6 );
ball.layers.set( DYNAMIC_LAYER );
scene.add( ball );

addInfo( '<b>ShaderMaterial</b><br>A hand-written shader using <code>#include &lt;localcubemap_pars_fragment&gt;</code> and ' +
	'<code>localCubemapCorrectDirection()</code>.' );

window.__example = { renderer, scene, camera, probe, startup: startupSteps };
addModeSwitch();
await readyToDraw( { renderer, scene, camera } );

startLoop( {
	renderer,
	testFrames: 2,
	frame: ( time ) => {

		knot.rotation.y = time * 0.5;
		renderer.render( scene, camera );

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );
