// The window shadow oracle on WebGPURenderer (WebGL2 backend): the WebGL page's room
// (shadowLabScene.ts), node materials bound with three-local-cubemap/webgpu, one capture; the
// spec judges with the WebGL spec's verdict (shadowOracleJudge.ts).
import { Box3, FloatType, LinearSRGBColorSpace, NoToneMapping, PointLight, RGBAFormat, Vector3, type Material } from 'three';
import { MeshBasicNodeMaterial, MeshLambertNodeMaterial, MeshStandardNodeMaterial, RenderTarget, WebGPURenderer,
	type Node } from 'three/webgpu';
import { float, length, min, select, vec3, vec4 } from 'three/tsl';
import { LocalCubemap, applyLocalCubemap, removeLocalCubemap, type LocalCubemapNodeMaterial } from 'three-local-cubemap/webgpu';
import { installShadowHook, type ShadowVisibility } from '../../../src/webgpu/shadow/shadowNodes.js';
import { localCubemapBoxExitDistance, localCubemapContainsBoxPoint, localCubemapDirectionToBox,
	localCubemapPointToBox } from '../../../src/webgpu/boxIntersectionNodes.js';
import { buildShadowLabScene, visibilityOf } from './shadowLabScene.js';
import { ORACLE_ROOM, type Vec3 } from '../../oracle/shadowRoom.js';

export interface NodeShadowOracleResult {
	corrected: number[][];
	uncorrected: number[];
	programsBefore: number;
	programsAfter: number;
	/** The corrected lookup on a MeshStandardNodeMaterial floor (three's physical lighting model), for the first light. */
	standard: number[];
	/** shadows.spec.ts's "only the named lights": mean visibility of a light behind the solid -x wall, unnamed and named. */
	otherWhenUnnamed: number;
	otherWhenNamed: number;
	/** The coverage cube's alpha at C towards the window's centre and towards a solid wall (must be 0 and 1). */
	coverageProbe: { window: number; wall: number };
}

declare global {
	interface Window { runNodeShadowOracle: ( lights: Vec3[], softness: number ) => Promise<NodeShadowOracleResult> }
}

/**
 * The negative control (test-only, as uncorrectedShadows.ts for the WebGL chunk): the visibility
 * with the lookup along the raw direction to the light, as if every fragment stood at C.
 */
const uncorrectedVisibility: ShadowVisibility = ( nodes, coverage, maxLevel, worldPosition, toLight, positional, softness ) => {

	const origin = localCubemapPointToBox( worldPosition, nodes.worldToBox );
	const exitDistance = localCubemapBoxExitDistance( origin, localCubemapDirectionToBox( toLight, nodes.worldToBox ), nodes.boxMin,
		nodes.boxMax );
	const level = min( softness.mul( exitDistance ).mul( length( toLight ) ), maxLevel );
	const visibility = float( 1 ).sub( coverage.sample( vec3( toLight ) ).level( level ).a );
	const throughWall = localCubemapContainsBoxPoint( origin, nodes.insideMin, nodes.insideMax )
		.and( positional.and( exitDistance.greaterThanEqual( 1 ) ).not() );
	return select( throughWall, visibility, float( 1 ) ) as unknown as Node<'float'>;

};

const room = ORACLE_ROOM;
/** shadows.spec.ts's light behind the solid wall. */
const OTHER_LIGHT: Vec3 = [ - 4.5, 3.5, 0.5 ];
const n = room.size;
const renderer = new WebGPURenderer( { forceWebGL: true, antialias: false } );
renderer.setPixelRatio( 1 );
renderer.setSize( 64, 64 );
renderer.outputColorSpace = LinearSRGBColorSpace;
renderer.toneMapping = NoToneMapping;
document.body.appendChild( renderer.domElement );
const target = new RenderTarget( n, n, { type: FloatType, format: RGBAFormat } );

const wallMaterial = new MeshBasicNodeMaterial( { color: 0x808080 } );
let shadowed: LocalCubemapNodeMaterial = new MeshLambertNodeMaterial( { color: 0xffffff } );
let plain: LocalCubemapNodeMaterial = new MeshLambertNodeMaterial( { color: 0xffffff } );
const lab = buildShadowLabScene( room, wallMaterial, shadowed );

/** The red channel of a render of the floor, top row first. */
async function renderFloor( material: Material ): Promise<Float32Array> {

	lab.floor.material = material;
	renderer.setRenderTarget( target );
	renderer.render( lab.scene, lab.camera );
	renderer.setRenderTarget( null );
	const rgba = await renderer.readRenderTargetPixelsAsync( target, 0, 0, n, n ) as Float32Array;
	const red = new Float32Array( n * n );
	for ( let j = 0; j < n; j ++ ) for ( let i = 0; i < n; i ++ ) red[ j * n + i ] = rgba[ ( ( n - 1 - j ) * n + i ) * 4 ];
	return red;

}

/** Lit (the plain twin), dark (light off), shaded: the visibility (lab.ts's measure). */
async function measure( light: PointLight ): Promise<number[]> {

	const intensity = light.intensity;
	const lit = await renderFloor( plain );
	light.intensity = 0;
	const dark = await renderFloor( plain );
	light.intensity = intensity;
	return visibilityOf( await renderFloor( shadowed ), lit, dark );

}

window.runNodeShadowOracle = async ( lights, softness ) => {

	const light = new PointLight( 0xffffff, 3, 0, 0 );
	light.position.set( ...lights[ 0 ] );
	lab.scene.add( light );
	const probe = new LocalCubemap( {
		position: new Vector3( ...room.probe ), box: new Box3( new Vector3( ...room.min ), new Vector3( ...room.max ) ),
		resolution: room.resolution,
	} );
	const shadows = [ { light, softness } ];
	applyLocalCubemap( shadowed, probe, { reflections: false, shadows } );
	probe.capture( renderer, lab.scene ); // the floor already samples the coverage cube

	// The coverage itself, read at C's level 0 through a 1×1 probe of the cube (towards the window, towards the -x wall).
	const sampleCoverage = async ( direction: Vec3 ) => {

		const probeTarget = new RenderTarget( 1, 1, { type: FloatType, format: RGBAFormat } );
		const reader = new MeshBasicNodeMaterial();
		reader.colorNode = vec4( probe.shadowTextureNode.sample( vec3( ...direction ) ).level( float( 0 ) ).a ) as unknown as Node<'vec4'>;
		const saved = lab.floor.material;
		lab.floor.material = reader;
		renderer.setRenderTarget( probeTarget );
		renderer.render( lab.scene, lab.camera );
		renderer.setRenderTarget( null );
		lab.floor.material = saved;
		const value = ( await renderer.readRenderTargetPixelsAsync( probeTarget, 0, 0, 1, 1 ) as Float32Array )[ 0 ];
		probeTarget.dispose();
		reader.dispose();
		return value;

	};

	const w = room.window;
	const toWindow: Vec3 = [ w.wallX - room.probe[ 0 ], ( w.y[ 0 ] + w.y[ 1 ] ) / 2 - room.probe[ 1 ],
		( w.z[ 0 ] + w.z[ 1 ] ) / 2 - room.probe[ 2 ] ];
	const coverageProbe = { window: await sampleCoverage( toWindow ), wall: await sampleCoverage( [ - 1, 0.1, 0.2 ] ) };

	removeLocalCubemap( shadowed );
	const control = installShadowHook( shadowed, probe, shadows, uncorrectedVisibility );
	shadowed.needsUpdate = true;
	const uncorrected = await measure( light );
	control.restore();
	applyLocalCubemap( shadowed, probe, { reflections: false, shadows } );

	const corrected: number[][] = [];
	let programsBefore = 0;
	for ( const [ k, position ] of lights.entries() ) {

		light.position.set( ...position );
		corrected.push( await measure( light ) );
		if ( k === 0 ) programsBefore = renderer.info.memory.programs;

	}

	const programsAfter = renderer.info.memory.programs;

	// The other lighting model (Standard, Physical): the WebGL spec's floor of that kind.
	removeLocalCubemap( shadowed );
	shadowed = new MeshStandardNodeMaterial( { color: 0xffffff, roughness: 0.7, metalness: 0 } );
	plain = new MeshStandardNodeMaterial( { color: 0xffffff, roughness: 0.7, metalness: 0 } );
	light.position.set( ...lights[ 0 ] );
	applyLocalCubemap( shadowed, probe, { reflections: false, shadows } );
	const standard = await measure( light );

	// Only the named lights: another light behind the solid -x wall, measured alone.
	const other = new PointLight( 0xffffff, 3, 0, 0 );
	other.position.set( ...OTHER_LIGHT );
	lab.scene.add( other );
	light.intensity = 0;
	const mean = ( v: number[] ) => v.reduce( ( sum, x ) => sum + x, 0 ) / v.length;
	const otherWhenUnnamed = mean( await measure( other ) );
	applyLocalCubemap( shadowed, probe, { reflections: false, shadows: [ ...shadows, { light: other, softness: 0 } ] } );
	const otherWhenNamed = mean( await measure( other ) );

	lab.scene.remove( light, other );
	return { corrected, uncorrected, programsBefore, programsAfter, standard, otherWhenUnnamed, otherWhenNamed, coverageProbe };

};

await renderer.init();
document.title = 'ready';
