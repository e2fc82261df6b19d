// The Ice Cave: sunlight through openings as soft cubemap shadows and shafts in the air, ridged
// icy walls and crystals with parallax-corrected reflections, a frozen pool reflecting the cave
// (probe) and the moving things (planar, per eye), an ice statue, snow and fireflies, ordinary
// shadow maps for the moving objects. Desktop (orbit controls, a fly-through, a side-by-side
// comparison with three.js's plain envMap) and WebXR (thumbstick walking).
import { Box3Helper, LineBasicMaterial, Mesh, MeshBasicMaterial, PerspectiveCamera, SphereGeometry, Vector3 } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { addInfo, createRenderer, isTest, params, startLoop } from '../shared/harness.js';
import { setupXR } from '../shared/xr.js';
import { createIceCave, DYNAMIC_LAYER, POOL_LAYER } from './cave.js';
import { caveTextureBytes, formatBudget, measureFrame, type FrameBudget } from './budget.js';
import { tourPose, VIEWS } from './tour.js';
import { loadingScreen, readyToDraw } from '../shared/loading.js';
import { timed, startupSteps } from '../shared/probes.js';

loadingScreen( 'The Ice Cave' );
const renderer = createRenderer();
renderer.shadowMap.enabled = true;
// The cave's probe is captured live (no baked file for it yet), with captureAsync(): the geometry
// is built at once (painted first), then the probe a task per step, the loading screen following.
const screen = loadingScreen();
await screen.step( 'Building the cave', 0, 1, 'geometry, normal map' );
const cave = await timed( 'build the cave', () => createIceCave( { renderer, captureAtStart: false } ) );
await timed( 'capture the cave', () => cave.captureAsync( {
	onProgress: ( fraction, step ) => screen.set( 'Capturing the cave\'s probe', fraction, 1, step ),
} ) );
const { scene, probe } = cave;

// ?view=pool|statue|floor: a fixed view; ?time=<s>: the scene's clock starts there (tests, README).
const view = VIEWS[ params.get( 'view' ) ?? '' ] ?? null;
const startTime = Number( params.get( 'time' ) ?? view?.time ?? 0 );
if ( ! Number.isFinite( startTime ) ) throw new Error( `Ice Cave: ?time= must be a number of seconds, got ${params.get( 'time' )}` );

const camera = new PerspectiveCamera( 65, innerWidth / innerHeight, 0.05, 100 );
camera.position.copy( view?.position ?? cave.start.position );
camera.layers.enable( DYNAMIC_LAYER );
camera.layers.enable( POOL_LAYER );
const controls = new OrbitControls( camera, renderer.domElement );
controls.target.copy( view?.target ?? cave.start.target );
controls.maxDistance = 6;
controls.update();

const xr = setupXR( renderer, { scene, camera, start: new Vector3( - 3.8, 0, 3.4 ), lookAt: new Vector3( 1.0, 0, - 0.6 ) } );

// Helpers: the proxy box and the probe, off by default. Drawn over everything (no depth test):
// the box lies inside the walls, where a depth-tested line would never show.
const boxHelper = new Box3Helper( probe.box, 0xffe066 );
const probeMarker = new Mesh( new SphereGeometry( 0.08, 12, 6 ), new MeshBasicMaterial( { color: 0xffe066 } ) );
probeMarker.position.copy( probe.position );
for ( const helper of [ boxHelper, probeMarker ] ) {

	const material = helper.material as LineBasicMaterial | MeshBasicMaterial;
	material.depthTest = false;
	material.depthWrite = false;
	material.transparent = true;
	material.toneMapped = false;
	helper.renderOrder = 100;
	helper.layers.set( DYNAMIC_LAYER );
	helper.visible = false;
	scene.add( helper );

}

const settings = {
	reflections: true,
	cubemapShadows: true,
	shadowMaps: true,
	pool: true,
	showProbe: params.has( 'probe' ),
	// The fly-through runs on a desktop visit by default; tests ask for it (?tour).
	tour: params.has( 'tour' ) || ( ! isTest && ! view ),
	sideBySide: params.has( 'split' ),
	budget: params.has( 'budget' ) || ! isTest,
	paused: false,
};
boxHelper.visible = probeMarker.visible = settings.showProbe;

const gui = new GUI( { title: 'Ice Cave' } );
gui.add( settings, 'reflections' ).name( 'local cubemap reflections' )
	.onChange( ( on: boolean ) => cave.setTechniques( { reflections: on ? 'local' : 'none' } ) );
gui.add( settings, 'cubemapShadows' ).name( 'cubemap soft shadows' )
	.onChange( ( on: boolean ) => cave.setTechniques( { cubemapShadows: on } ) );
gui.add( settings, 'shadowMaps' ).name( 'shadow maps (moving objects)' )
	.onChange( ( on: boolean ) => cave.setTechniques( { shadowMaps: on ? 'sun' : 'none' } ) );
gui.add( settings, 'pool' ).name( 'frozen pool (StereoReflector)' )
	.onChange( ( on: boolean ) => cave.setTechniques( { pool: on ? 'combined' : 'none' } ) );
gui.add( settings, 'showProbe' ).name( 'show proxy box and probe' ).onChange( ( on: boolean ) => {

	boxHelper.visible = probeMarker.visible = on;

} );
const tourToggle = gui.add( settings, 'tour' ).name( 'fly-through (desktop)' );
gui.add( settings, 'sideBySide' ).name( 'side by side: ours | three.js plain envMap' ).onChange( () => updateSplitLabels() );
gui.add( settings, 'budget' ).name( 'show budget' );
gui.add( settings, 'paused' ).name( 'pause' );
if ( isTest ) gui.close();

// Dragging the view takes over from the fly-through.
controls.addEventListener( 'start', () => {

	if ( ! settings.tour ) return;
	settings.tour = false;
	tourToggle.updateDisplay();

} );

const info = addInfo( '<b>Ice Cave</b> · three-local-cubemap · <a href="../">all examples</a>' );
const budgetPanel = document.createElement( 'div' );
budgetPanel.className = 'info';
Object.assign( budgetPanel.style, { top: 'auto', bottom: '8px', fontFamily: 'ui-monospace, monospace', fontSize: '12px' } );
document.body.appendChild( budgetPanel );

// The side-by-side labels (above the VR button) and the divider (DOM, not in the rendered image).
const splitLabels = [ 'this package: local cubemap reflections + soft shadows', 'three.js: plain envMap, no cubemap shadows' ].map( ( text,
	i ) => {

	const label = document.createElement( 'div' );
	label.className = 'info';
	label.textContent = text;
	Object.assign( label.style, { top: 'auto', bottom: '64px', left: i === 0 ? 'auto' : 'calc(50% + 8px)',
		right: i === 0 ? 'calc(50% + 8px)' : 'auto' } );
	document.body.appendChild( label );
	return label;

} );
const divider = document.createElement( 'div' );
Object.assign( divider.style, { position: 'fixed', top: '0', bottom: '0', left: 'calc(50% - 1px)', width: '2px',
	background: 'rgba(255,255,255,0.7)', pointerEvents: 'none' } );
document.body.appendChild( divider );

function updateSplitLabels(): void {

	const on = settings.sideBySide && ! renderer.xr.isPresenting;
	for ( const element of [ ...splitLabels, divider ] ) element.style.display = on ? '' : 'none';

}

updateSplitLabels();
renderer.xr.addEventListener( 'sessionstart', updateSplitLabels );
renderer.xr.addEventListener( 'sessionend', updateSplitLabels );


let lastBudget: FrameBudget | null = null;
let sinceBudget = Infinity; // the first frame fills the budget panel at once (it stood empty for half a second)
let time = startTime;
/** Milliseconds from the page's start to the end of its first frame (performance.now's origin). */
let startupMs: number | null = null;

/**
 * The frame: this package's techniques, or with "side by side" the left half so and the right half
 * with three.js's plain equivalent (scissored halves of the same view, so the seam compares them).
 */
function render(): void {

	if ( ! settings.sideBySide || renderer.xr.isPresenting ) {

		renderer.render( scene, camera );
		return;

	}

	const width = renderer.domElement.width / renderer.getPixelRatio(), height = renderer.domElement.height / renderer.getPixelRatio();
	const half = Math.floor( width / 2 );
	renderer.setScissorTest( true );
	renderer.setScissor( 0, 0, half, height );
	renderer.render( scene, camera );
	cave.showPlain( true );
	renderer.setScissor( half, 0, width - half, height );
	renderer.render( scene, camera );
	cave.showPlain( false );
	renderer.setScissorTest( false );

}

/** One measured frame, for the budget panel and the tests. */
function measureBudget(): FrameBudget {

	return measureFrame( renderer, render, {
		textureBytes: caveTextureBytes( cave ),
		lights: [ cave.sun ],
		cubemapsRenderedPerFrame: cave.techniques.reflections === 'cubeCamera' ? 1 : 0,
	} );

}

// Tests read the budget of the last frame rendered (measured every frame in test mode).
window.__example = { renderer, scene, camera, cave, settings, xr, render, helpers: [ boxHelper, probeMarker ], budget: () => lastBudget,
	startupMs: () => startupMs, startup: startupSteps };

function renderFrame( delta: number ): void {

	sinceBudget += delta;
	if ( isTest || ( settings.budget && sinceBudget > 0.5 ) ) {

		sinceBudget = 0;
		lastBudget = measureBudget();
		budgetPanel.innerHTML = formatBudget( lastBudget )
			+ ( startupMs !== null ? `<br>first frame after ${( startupMs / 1000 ).toFixed( 1 )} s` : '' );

	} else render();

	if ( startupMs === null ) startupMs = performance.now();

}

const tourTarget = new Vector3();

const entering = params.has( 'emulate' ) && params.has( 'enter' );
await readyToDraw( { renderer, scene, camera } );

startLoop( {
	renderer,
	testFrames: 4,
	readyWhen: entering ? () => renderer.xr.isPresenting : undefined,
	frame: ( _t, delta ) => {

		if ( ! settings.paused && ( ! entering || renderer.xr.isPresenting || ! isTest ) ) time += delta;
		cave.update( time );
		xr.locomotion( delta );
		if ( settings.tour && ! renderer.xr.isPresenting ) {

			tourPose( time, camera.position, tourTarget );
			camera.lookAt( tourTarget );
			controls.target.copy( tourTarget );

		} else if ( ! isTest ) controls.update();

		renderFrame( delta );

		budgetPanel.style.display = settings.budget ? '' : 'none';

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );

// Say what works where: the orbit controls here, the thumbstick in a headset.
const desktopHint = 'Desktop: drag to look around, scroll to zoom (this stops the fly-through; the panel turns it on again).';
info.innerHTML += `<br>${desktopHint}<br><span class="vr-hint">VR: checking for WebXR…</span>`;
const vrHint = info.querySelector( '.vr-hint' ) as HTMLElement;
const setVRHint = ( supported: boolean ) => {

	vrHint.textContent = supported
		? 'VR headset: press ENTER VR below, then walk with the thumbstick (the desktop controls do nothing in VR).'
		: 'VR headset: this browser has no WebXR (hence "VR NOT SUPPORTED" below); open the page in a headset\'s browser, or add ?emulate for ' +
			'an emulated one.';

};

if ( navigator.xr ) navigator.xr.isSessionSupported( 'immersive-vr' ).then( setVRHint, () => setVRHint( false ) );
else setVRHint( false );
if ( entering ) xr.enter().catch( ( error ) => console.error( error ) );
