// The Ice Cave: sunlight through openings as soft cubemap shadows, icy walls and crystals with
// parallax-corrected reflections, a frozen pool reflecting the cave (probe) and the moving
// objects (planar, per eye), ordinary shadow maps for the moving objects. Desktop and WebXR.
import { Box3Helper, Mesh, MeshBasicMaterial, PerspectiveCamera, SphereGeometry, Vector3 } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { addInfo, createRenderer, isTest, params, startLoop } from '../shared/harness.js';
import { setupXR } from '../shared/xr.js';
import { createIceCave, DYNAMIC_LAYER, POOL_LAYER } from './cave.js';
import { caveTextureBytes, formatBudget, measureFrame, type FrameBudget } from './budget.js';

const renderer = createRenderer();
renderer.shadowMap.enabled = true;
const cave = createIceCave( { renderer } );
const { scene, probe } = cave;

const camera = new PerspectiveCamera( 65, innerWidth / innerHeight, 0.05, 100 );
camera.position.copy( cave.start.position );
camera.layers.enable( DYNAMIC_LAYER );
camera.layers.enable( POOL_LAYER );
const controls = new OrbitControls( camera, renderer.domElement );
controls.target.copy( cave.start.target );
controls.maxDistance = 6;
controls.update();

const xr = setupXR( renderer, { scene, camera, start: new Vector3( - 3.8, 0, 3.4 ), lookAt: new Vector3( 1.0, 0, - 0.6 ) } );

// Helpers: the proxy box and the probe, off by default.
const boxHelper = new Box3Helper( probe.box, 0xffe066 );
const probeMarker = new Mesh( new SphereGeometry( 0.08, 12, 6 ), new MeshBasicMaterial( { color: 0xffe066 } ) );
probeMarker.position.copy( probe.position );
for ( const helper of [ boxHelper, probeMarker ] ) {

	helper.layers.set( DYNAMIC_LAYER );
	helper.visible = false;
	scene.add( helper );

}

const settings = {
	reflections: true,
	cubemapShadows: true,
	shadowMaps: true,
	pool: true,
	showProbe: false,
	budget: params.has( 'budget' ) || ! isTest,
	paused: false,
};

const gui = new GUI( { title: 'Ice Cave' } );
gui.add( settings, 'reflections' ).name( 'local cubemap reflections' ).onChange( ( on: boolean ) => cave.setTechniques( { reflections: on ? 'local' : 'none' } ) );
gui.add( settings, 'cubemapShadows' ).name( 'cubemap soft shadows' ).onChange( ( on: boolean ) => cave.setTechniques( { cubemapShadows: on } ) );
gui.add( settings, 'shadowMaps' ).name( 'shadow maps (moving objects)' ).onChange( ( on: boolean ) => cave.setTechniques( { shadowMaps: on ? 'sun' : 'none' } ) );
gui.add( settings, 'pool' ).name( 'frozen pool (StereoReflector)' ).onChange( ( on: boolean ) => cave.setTechniques( { pool: on ? 'combined' : 'none' } ) );
gui.add( settings, 'showProbe' ).name( 'show proxy box and probe' ).onChange( ( on: boolean ) => {

	boxHelper.visible = probeMarker.visible = on;

} );
gui.add( settings, 'budget' ).name( 'show budget' );
gui.add( settings, 'paused' ).name( 'pause' );
if ( isTest ) gui.close();

const info = addInfo( '<b>Ice Cave</b> · three-local-cubemap · <a href="../">all examples</a>' );
const budgetPanel = document.createElement( 'div' );
budgetPanel.className = 'info';
Object.assign( budgetPanel.style, { top: 'auto', bottom: '8px', fontFamily: 'ui-monospace, monospace', fontSize: '12px' } );
document.body.appendChild( budgetPanel );


let lastBudget: FrameBudget | null = null;
let sinceBudget = 0;
let time = 0;

/** One measured frame, for the budget panel and the tests. */
function measureBudget(): FrameBudget {

	return measureFrame( renderer, () => renderer.render( scene, camera ), {
		textureBytes: caveTextureBytes( cave ),
		lights: [ cave.sun ],
		cubemapsRenderedPerFrame: cave.techniques.reflections === 'cubeCamera' ? 1 : 0,
	} );

}

// Tests read the budget of the last frame rendered (measured every frame in test mode).
window.__example = { renderer, scene, camera, cave, settings, xr, budget: () => lastBudget };

function renderFrame( delta: number ): void {

	sinceBudget += delta;
	if ( isTest || ( settings.budget && sinceBudget > 0.5 ) ) {

		sinceBudget = 0;
		lastBudget = measureBudget();
		budgetPanel.innerHTML = formatBudget( lastBudget );

	} else renderer.render( scene, camera );

}

const entering = params.has( 'emulate' ) && params.has( 'enter' );

startLoop( {
	renderer,
	testFrames: 4,
	readyWhen: entering ? () => renderer.xr.isPresenting : undefined,
	frame: ( _t, delta ) => {

		if ( ! settings.paused && ( ! entering || renderer.xr.isPresenting || ! isTest ) ) time += delta;
		cave.update( time );
		xr.locomotion( delta );
		if ( ! isTest ) controls.update();

		renderFrame( delta );

		budgetPanel.style.display = settings.budget ? '' : 'none';

	},
	onResize: ( w, h ) => {

		camera.aspect = w / h;
		camera.updateProjectionMatrix();

	},
} );

info.innerHTML += renderer.xr.enabled ? '<br>Enter VR with the button below; move with the thumbstick.' : '';
if ( entering ) xr.enter().catch( ( error ) => console.error( error ) );
