// Continues the soft-shadows snippet (tests/snippets/soft-shadows.ts): its room, sun and probe.
import { Mesh, MeshStandardMaterial, SphereGeometry, TorusKnotGeometry } from 'three';
import { applyLocalCubemap } from 'three-local-cubemap';
import { renderer, scene, camera, sun, floor, probe } from './soft-shadows.js';

const DYNAMIC = 3;                              // not 1 or 2: three's eye layers in WebXR
renderer.shadowMap.enabled = true;
sun.castShadow = true;
sun.shadow.camera.layers.set( DYNAMIC );       // the shadow map sees moving objects only (three r176+)

const knot = new Mesh( new TorusKnotGeometry( 0.25, 0.08, 96, 12 ), new MeshStandardMaterial( { color: 0x3388ff } ) );
knot.position.set( 0, 0.6, - 1.6 );
const ball = new Mesh( new SphereGeometry( 0.3, 32, 16 ), new MeshStandardMaterial( { color: 0xff5533 } ) );
ball.position.set( 1.8, 0.5, 0 );               // between the window and its patch of light
for ( const mover of [ knot, ball ] ) {

	mover.layers.set( DYNAMIC );                 // not in the cubemap (capture sees layer 0)…
	mover.castShadow = true;                     // …but in the shadow map
	scene.add( mover );

}

camera.layers.enable( DYNAMIC );               // the viewer sees both layers
floor.receiveShadow = true;                    // the floor takes both shadows
applyLocalCubemap( floor.material, probe, { reflections: false, shadows: [ { light: sun, softness: 0.3 } ] } );
