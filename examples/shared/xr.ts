// WebXR for the examples: three.js's VRButton, an emulated headset (?emulate, iwer's Quest 3)
// for desktop browsers and headless tests, and thumbstick locomotion.
import { Vector3, type WebGLRenderer } from 'three';
import { VRButton } from 'three/examples/jsm/webxr/VRButton.js';
import { XRDevice, metaQuest3 } from 'iwer';
import { params } from './harness.js';

export interface XRSetup {
	/** The emulated headset, when ?emulate. */
	device: XRDevice | null;
	button: HTMLElement;
	/** Moves the viewer: call once per frame with the step in seconds. */
	locomotion( delta: number ): void;
	/** Starts an immersive session without the button (tests, ?emulate&enter). */
	enter(): Promise<void>;
}

export interface XRSetupOptions {
	/** Where the viewer's feet are when the session starts (world). */
	start: Vector3;
	/** What the viewer faces when the session starts (world). */
	lookAt?: Vector3;
	/** Emulated eye separation; exaggerate it to see the stereo difference. */
	ipd?: number;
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

	}

	// VRButton says "VR NOT SUPPORTED" by itself where there is no WebXR; nothing else breaks.
	const button = VRButton.createButton( renderer );
	document.body.appendChild( button );

	const offset = options.start.clone();
	// Heading: the yaw that turns the default forward (-z) towards lookAt.
	const toTarget = options.lookAt ? options.lookAt.clone().sub( options.start ) : new Vector3( 0, 0, - 1 );
	const yaw = Math.atan2( - toTarget.x, - toTarget.z );
	const heading = { x: 0, y: Math.sin( yaw / 2 ), z: 0, w: Math.cos( yaw / 2 ) };
	const forward = new Vector3();
	const right = new Vector3();
	const speed = options.speed ?? 1.6;

	const applyOffset = () => {

		if ( device ) {

			// iwer 2.5 builds offset spaces from the transform object instead of its matrix, so the
			// emulated headset itself is moved there instead.
			device.position.set( offset.x, offset.y + 1.6, offset.z );
			device.quaternion.set( heading.x, heading.y, heading.z, heading.w );
			return;

		}

		const base = baseSpace;
		if ( ! base ) return;
		// The offset is the inverse of where the viewer's origin should stand in the world.
		const viewer = new XRRigidTransform( { x: offset.x, y: offset.y, z: offset.z }, heading );
		renderer.xr.setReferenceSpace( base.getOffsetReferenceSpace( viewer.inverse ) );

	};

	let baseSpace: XRReferenceSpace | null = null;
	if ( device ) applyOffset();
	renderer.xr.addEventListener( 'sessionstart', () => {

		baseSpace = renderer.xr.getReferenceSpace();
		applyOffset();

	} );
	renderer.xr.addEventListener( 'sessionend', () => {

		baseSpace = null;

	} );

	return {
		device,
		button,
		locomotion( delta: number ) {

			const session = renderer.xr.getSession();
			if ( ! session || ! baseSpace ) return;
			let x = 0, y = 0;
			for ( const source of session.inputSources ) {

				const axes = source.gamepad?.axes;
				if ( axes && axes.length >= 4 ) {

					x += axes[ 2 ];
					y += axes[ 3 ];

				}

			}

			if ( Math.abs( x ) < 0.15 && Math.abs( y ) < 0.15 ) return;
			const head = renderer.xr.getCamera();
			head.getWorldDirection( forward );
			forward.y = 0;
			if ( forward.lengthSq() < 1e-6 ) return;
			forward.normalize();
			right.crossVectors( forward, head.up ).normalize();
			offset.addScaledVector( forward, - y * speed * delta ).addScaledVector( right, x * speed * delta );
			applyOffset();

		},
		async enter() {

			if ( ! navigator.xr ) throw new Error( 'WebXR is not available in this browser' );
			const session = await navigator.xr.requestSession( 'immersive-vr', { optionalFeatures: [ 'local-floor' ] } );
			await renderer.xr.setSession( session );

		},
	};

}
