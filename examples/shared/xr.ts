// WebXR for the examples: three.js's VRButton, an emulated headset (?emulate, iwer's Quest 3)
// for desktop browsers and headless tests, and thumbstick locomotion.
import { Group, Vector3, type PerspectiveCamera, type Scene, type WebGLRenderer } from 'three';
import { VRButton } from 'three/examples/jsm/webxr/VRButton.js';
import { XRDevice, metaQuest3 } from 'iwer';
import { params } from './harness.js';

export interface XRSetup {
	/** The emulated headset, when ?emulate. */
	device: XRDevice | null;
	button: HTMLElement;
	/** Carries the camera: where the viewer stands and faces while in XR. */
	dolly: Group;
	/** Moves the viewer with the thumbsticks: call once per frame with the step in seconds. */
	locomotion( delta: number ): void;
	/** Starts an immersive session without the button (tests, ?emulate&enter). */
	enter(): Promise<void>;
}

export interface XRSetupOptions {
	scene: Scene;
	camera: PerspectiveCamera;
	/** Where the viewer's feet are when the session starts (world). */
	start: Vector3;
	/** What the viewer faces when the session starts (world). */
	lookAt?: Vector3;
	/** Emulated eye separation (?ipd= overrides); exaggerate it to see the stereo difference. */
	ipd?: number;
	/** Walking speed, m/s. */
	speed?: number;
}

export function setupXR( renderer: WebGLRenderer, options: XRSetupOptions ): XRSetup {

	renderer.xr.enabled = true;
	renderer.xr.setReferenceSpaceType( 'local-floor' );

	let device: XRDevice | null = null;
	if ( params.has( 'emulate' ) ) {

		device = new XRDevice( metaQuest3 );
		device.installRuntime( { forceInstall: true } ); // Chromium has a native navigator.xr: replace it
		device.stereoEnabled = true;
		device.ipd = Number( params.get( 'ipd' ) ?? options.ipd ?? 0.063 );
		device.position.set( 0, 1.6, 0 );

	}

	// VRButton says "VR NOT SUPPORTED" by itself where there is no WebXR; nothing else breaks.
	const button = VRButton.createButton( renderer );
	document.body.appendChild( button );

	// three.js places the XR cameras under the camera's parent: moving that parent moves the viewer.
	const dolly = new Group();
	dolly.name = 'xr dolly';
	options.scene.add( dolly );
	dolly.add( options.camera );

	const toTarget = options.lookAt ? options.lookAt.clone().sub( options.start ) : new Vector3( 0, 0, - 1 );
	const yaw = Math.atan2( - toTarget.x, - toTarget.z ); // turns the default forward (-z) towards lookAt

	renderer.xr.addEventListener( 'sessionstart', () => {

		dolly.position.copy( options.start );
		dolly.rotation.set( 0, yaw, 0 );

	} );
	renderer.xr.addEventListener( 'sessionend', () => {

		dolly.position.set( 0, 0, 0 );
		dolly.rotation.set( 0, 0, 0 );

	} );

	const forward = new Vector3();
	const right = new Vector3();
	const up = new Vector3( 0, 1, 0 );
	const speed = options.speed ?? 1.6;

	return {
		device,
		button,
		dolly,
		locomotion( delta: number ) {

			const session = renderer.xr.getSession();
			if ( ! session ) return;
			let x = 0, y = 0;
			for ( const source of session.inputSources ) {

				const axes = source.gamepad?.axes;
				if ( axes && axes.length >= 4 ) {

					x += axes[ 2 ];
					y += axes[ 3 ];

				}

			}

			if ( Math.abs( x ) < 0.15 && Math.abs( y ) < 0.15 ) return;
			// The user camera, not xr.getCamera(): three keeps the former's world matrix in step with
			// the headset under the dolly, while getWorldDirection() would recompute the ArrayCamera's
			// without the dolly (it has no parent) and walk the wrong way once the dolly has turned.
			options.camera.getWorldDirection( forward );
			forward.y = 0;
			if ( forward.lengthSq() < 1e-6 ) return;
			forward.normalize();
			right.crossVectors( forward, up ).normalize();
			dolly.position.addScaledVector( forward, - y * speed * delta ).addScaledVector( right, x * speed * delta );

		},
		async enter() {

			if ( ! navigator.xr ) throw new Error( 'WebXR is not available in this browser' );
			const session = await navigator.xr.requestSession( 'immersive-vr', { optionalFeatures: [ 'local-floor' ] } );
			await renderer.xr.setSession( session );

		},
	};

}
