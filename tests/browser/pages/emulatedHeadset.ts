// What the XR test pages share: iwer's Quest 3 with both eyes side by side on the canvas, a wide
// IPD so the eyes differ clearly, and an XR-enabled renderer of the given size.
import { XRDevice, metaQuest3 } from 'iwer';
import { WebGLRenderer } from 'three';

export function createEmulatedHeadset( width: number, height: number, ipd = 0.3 ): { device: XRDevice; renderer: WebGLRenderer } {

	const device = new XRDevice( metaQuest3, { stereoEnabled: true, ipd } );
	device.installRuntime( { forceInstall: true } ); // Chromium has a native navigator.xr: replace it
	device.stereoEnabled = true;
	device.ipd = ipd;

	const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
	renderer.setPixelRatio( 1 );
	renderer.setSize( width, height );
	renderer.xr.enabled = true;
	renderer.xr.setReferenceSpaceType( 'local-floor' );
	document.body.appendChild( renderer.domElement );
	return { device, renderer };

}
