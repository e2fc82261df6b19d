import {
	BoxGeometry, Color, Mesh, MeshBasicMaterial, MeshNormalMaterial, PerspectiveCamera, PlaneGeometry, Scene,
	WebGLRenderTarget, WebGLRenderer,
} from 'three';
import { onEyeCameras, getEyeIndex } from 'three-local-cubemap';

const renderer = new WebGLRenderer( { antialias: true } );
renderer.setSize( innerWidth, innerHeight );
renderer.xr.enabled = true;
document.body.appendChild( renderer.domElement );
const scene = new Scene();
scene.background = new Color( 0x222222 );
const camera = new PerspectiveCamera( 60, innerWidth / innerHeight, 0.1, 100 );
camera.position.set( 0, 1.6, 1 );

// Another world, drawn per eye into that eye's own texture, shown on a portal in this one.
const otherWorld = new Scene();
otherWorld.background = new Color( 0x1040a0 );
const cube = new Mesh( new BoxGeometry( 0.5, 0.5, 0.5 ), new MeshNormalMaterial() );
cube.position.set( 0, 1.6, - 3 );
otherWorld.add( cube );
const targets = [ new WebGLRenderTarget( 512, 512 ), new WebGLRenderTarget( 512, 512 ) ];
const portal = new Mesh( new PlaneGeometry( 1.2, 1.2 ), new MeshBasicMaterial( { map: targets[ 0 ].texture } ) );
portal.position.set( 0, 1.6, - 1 );
scene.add( portal );

const off = onEyeCameras( scene, ( renderer, _scene, eyes ) => {
	// eyes: [ left, right ] XR cameras with this frame's pose, projection and viewport,
	// or [ camera ] outside XR. Nothing has been drawn yet: render your passes here,
	// and put back what you change.
	const target = renderer.getRenderTarget(), xr = renderer.xr.enabled;
	renderer.xr.enabled = false;
	eyes.forEach( ( eye, i ) => {
		renderer.setRenderTarget( targets[ i ] );
		renderer.render( otherWorld, eye );
	} );
	renderer.xr.enabled = xr;
	renderer.setRenderTarget( target );
} );

portal.onBeforeRender = ( renderer, scene, camera ) => {
	const eye = getEyeIndex( scene, renderer, camera ); // 0, 1, or −1 if the hook did not run for this camera
	if ( eye >= 0 ) portal.material.map = targets[ eye ].texture;
};

renderer.setAnimationLoop( () => {
	cube.rotation.y += 0.01;
	renderer.render( scene, camera );
} );

export { off }; // off() removes the callback (and the hook, if nothing else uses it)
