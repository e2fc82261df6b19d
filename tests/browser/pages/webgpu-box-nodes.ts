// The TSL twins of boxIntersection.ts evaluated on the GPU (WebGPURenderer, WebGL2 backend):
// a full-screen quad reads each sample's ray from float textures, writes the node's answer into a
// float render target, and the page compares every texel with the TypeScript reference.
import { Box3, DataTexture, FloatType, Matrix4, NearestFilter, Quaternion, RGBAFormat, Vector3 } from 'three';
import { MeshBasicNodeMaterial, QuadMesh, RenderTarget, WebGPURenderer } from 'three/webgpu';
import { float, screenUV, texture, uniform, vec3, vec4 } from 'three/tsl';
import {
	LocalCubemapUniforms, boxContains, boxExitDistance, boxExitPoint, correctDirection, correctDirectionNode, localCubemapExitDistance,
	localCubemapProbeNodes, localCubemapRefractRay, lookupRoughnessNode,
} from 'three-local-cubemap/webgpu';
import { refractRay, refractedLookup } from '../../../src/core/math/refractionModels.js';
import { distanceBasedRoughness } from '../../../src/core/math/distanceRoughness.js';

export type BoxNodeVariant = 'correctDirection' | 'exitDistance' | 'uncorrected' | 'centreTied'
	// The refraction and distance-roughness twins (refractionModels.ts, distanceRoughness.ts), and their controls:
	| 'refractedLookup' | 'refractedInside' | 'oneInterface' | 'lookupRoughness' | 'plainRoughness';

const REFRACTION: BoxNodeVariant[] = [ 'refractedLookup', 'refractedInside', 'oneInterface' ];
const ROUGHNESS: BoxNodeVariant[] = [ 'lookupRoughness', 'plainRoughness' ];

export interface BoxNodeResult {
	samples: number;
	/** Samples whose GPU answer lies within 1e-3 · max( 1, |reference| ) of the TypeScript reference. */
	matched: number;
	fraction: number;
	/** Largest relative difference over all samples. */
	maxError: number;
	/** The first few mismatches: origin, direction, GPU answer, reference (diagnostics for the log). */
	mismatches: number[][][];
	/** Samples whose origin lies outside the box (the correction continues there: the far side, or the origin). */
	outside: number;
}

declare global {
	interface Window { runBoxNodes: ( variant: BoxNodeVariant, oriented: boolean ) => Promise<BoxNodeResult> }
}

const SIZE = 64;
const COUNT = SIZE * SIZE;

const renderer = new WebGPURenderer( { forceWebGL: true, antialias: false } );
renderer.setSize( 64, 64 );
document.body.appendChild( renderer.domElement );

function floatTexture( data: Float32Array ): DataTexture {

	const t = new DataTexture( data, SIZE, SIZE, RGBAFormat, FloatType );
	t.minFilter = t.magFilter = NearestFilter;
	t.generateMipmaps = false;
	t.needsUpdate = true;
	return t;

}

/** A probe off the box centre; oriented: rotated, scaled unevenly and moved. */
function probeState( oriented: boolean, random: () => number ) {

	// Corners exact in float32, as the GPU's uniforms hold them: a ray along a wall it starts on
	// (a zero direction component) then ties the same way in both (exit at t = 0).
	const box = new Box3( new Vector3( - 2.125, - 1.25, - 1.875 ), new Vector3( 2.25, 1.375, 2.0 ) );
	const boxMatrix = oriented
		? new Matrix4().compose( new Vector3( 1.3, 0.9, - 0.6 ),
			new Quaternion().setFromAxisAngle( new Vector3( 0.3, 1, 0.2 ).normalize(), 0.7 ), new Vector3( 1.2, 0.8, 1.1 ) )
		: new Matrix4();
	const local = new Vector3( 0.6 + 0.2 * random(), - 0.35, 0.5 );
	return { position: local.applyMatrix4( boxMatrix ), box, boxMatrix };

}

window.runBoxNodes = async ( variant, oriented ) => {

	let seed = oriented ? 7 : 3;
	const random = () => {

		seed = ( seed * 16807 ) % 2147483647;
		return ( seed - 1 ) / 2147483646;

	};

	const state = probeState( oriented, random );
	const uniforms = new LocalCubemapUniforms().updateFrom( state );
	const origins = new Float32Array( COUNT * 4 );
	const extras = new Float32Array( COUNT * 4 );
	const directions = new Float32Array( COUNT * 4 );
	const size = state.box.getSize( new Vector3() );
	for ( let i = 0; i < COUNT; i ++ ) {

		// 85 % inside, 5 % on a wall, 10 % outside; some directions axis-aligned.
		const kind = random();
		const local = new Vector3( random(), random(), random() ).multiply( size ).add( state.box.min );
		if ( kind > 0.85 && kind <= 0.9 ) ( [ 'x', 'y', 'z' ] as const ).forEach( ( axis, k ) => {

			if ( k === i % 3 ) local[ axis ] = random() < 0.5 ? state.box.min[ axis ] : state.box.max[ axis ];

		} );
		if ( kind > 0.9 ) local.x = state.box.max.x + ( 0.1 + random() ) * size.x;
		const origin = local.applyMatrix4( state.boxMatrix );
		const direction = new Vector3( random() * 2 - 1, random() * 2 - 1, random() * 2 - 1 ).multiplyScalar( 0.2 + 2 * random() );
		if ( i % 10 === 0 ) direction.setComponent( i % 3, 0 );
		if ( i % 50 === 0 ) direction.set( 0, 0, 0 ).setComponent( i % 3, random() < 0.5 ? - 1 : 1 );
		origins.set( [ origin.x, origin.y, origin.z, i ], i * 4 );
		directions.set( [ direction.x, direction.y, direction.z, 0 ], i * 4 );
		if ( REFRACTION.includes( variant ) ) {

			// A unit view ray onto a surface whose unit normal faces it (not grazing), ior 1.1–1.9, thickness 0 on every other sample.
			const normal = new Vector3( random() * 2 - 1, random() * 2 - 1, random() * 2 - 1 ).normalize();
			const view = new Vector3( random() * 2 - 1, random() * 2 - 1, random() * 2 - 1 ).normalize();
			if ( view.dot( normal ) > 0 ) view.negate();
			if ( view.dot( normal ) > - 0.15 ) view.addScaledVector( normal, - 0.3 ).normalize();
			directions.set( [ view.x, view.y, view.z, i % 2 === 0 ? 0 : 0.2 + 1.5 * random() ], i * 4 );
			extras.set( [ normal.x, normal.y, normal.z, 1.1 + 0.8 * random() ], i * 4 );

		} else if ( ROUGHNESS.includes( variant ) ) {

			// roughness 0–1, amount 0, 0.5 or 1.
			extras.set( [ random(), ( i % 3 ) / 2, 0, 0 ], i * 4 );

		}

	}

	const originTexture = floatTexture( origins );
	const directionTexture = floatTexture( directions );
	const originSample = texture( originTexture, screenUV );
	const origin = vec3( originSample.xyz );
	const directionSample = texture( directionTexture, screenUV );
	const direction = vec3( directionSample.xyz );
	const extraTexture = floatTexture( extras );
	const extra = texture( extraTexture, screenUV );
	const nodes = localCubemapProbeNodes( uniforms );

	let answer;
	if ( REFRACTION.includes( variant ) ) {

		const thickness = variant === 'oneInterface' ? float( 0 ) : directionSample.w;
		const ray = localCubemapRefractRay( nodes, origin, direction, vec3( extra.xyz ), extra.w, thickness );
		answer = variant === 'refractedInside' ? vec3( ray.inside, 0, 0 ) : correctDirectionNode( nodes, ray.origin, ray.direction );

	} else if ( ROUGHNESS.includes( variant ) ) {

		const roughness = variant === 'plainRoughness' ? extra.x : lookupRoughnessNode( nodes, extra.y, origin, direction, extra.x );
		answer = vec3( roughness, 0, 0 );

	} else if ( variant === 'exitDistance' ) answer = vec3( localCubemapExitDistance( origin, direction, nodes.boxMin, nodes.boxMax,
		nodes.worldToBox ), 0, 0 );
	else if ( variant === 'uncorrected' ) answer = direction;
	else if ( variant === 'centreTied' ) {

		// C tied to the box centre, as three's getParallaxCorrectNormal does: wrong for an off-centre probe.
		const centre = uniform( state.box.getCenter( new Vector3() ).applyMatrix4( state.boxMatrix ) );
		answer = correctDirectionNode( { ...nodes, position: centre }, origin, direction );

	} else answer = correctDirectionNode( nodes, origin, direction );

	const material = new MeshBasicNodeMaterial();
	material.fragmentNode = vec4( answer, originSample.w );
	const quad = new QuadMesh( material );
	const target = new RenderTarget( SIZE, SIZE, { type: FloatType, depthBuffer: false } );
	renderer.setRenderTarget( target );
	quad.render( renderer );
	renderer.setRenderTarget( null );
	const pixels = await renderer.readRenderTargetPixelsAsync( target, 0, 0, SIZE, SIZE ) as Float32Array;

	let matched = 0, maxError = 0, outside = 0;
	const mismatches: number[][][] = [];
	const seen = new Set<number>();
	const o = new Vector3(), d = new Vector3(), expected = new Vector3();
	for ( let p = 0; p < COUNT; p ++ ) {

		const i = Math.round( pixels[ p * 4 + 3 ] );
		seen.add( i );
		o.fromArray( origins, i * 4 );
		d.fromArray( directions, i * 4 );
		const e = new Vector3().fromArray( extras, i * 4 );
		const w = extras[ i * 4 + 3 ], thickness = directions[ i * 4 + 3 ];
		if ( REFRACTION.includes( variant ) ) {

			// The reference is always the truth (the thickness as given): 'oneInterface' is the control.
			if ( variant === 'refractedInside' ) expected.set( refractRay( uniforms, o, d, e, w, thickness ).inside, 0, 0 );
			else expected.copy( refractedLookup( uniforms, uniforms.position, o, d, e, w, thickness ).direction );

		} else if ( ROUGHNESS.includes( variant ) ) {

			// As the GLSL: outside the box the roughness as given.
			const graded = boxContains( uniforms, o ) ? distanceBasedRoughness( boxExitPoint( uniforms, o, d ), o, uniforms.position, e.x, e.y )
				: e.x;
			expected.set( graded, 0, 0 );

		} else if ( variant === 'exitDistance' ) expected.set( boxExitDistance( uniforms, o, d ), 0, 0 );
		else correctDirection( uniforms, uniforms.position, o, d, expected );
		if ( ! boxContains( uniforms, o ) ) outside ++;
		const got = new Vector3( pixels[ p * 4 ], pixels[ p * 4 + 1 ], pixels[ p * 4 + 2 ] );
		const error = got.distanceTo( expected ) / Math.max( 1, expected.length() );
		maxError = Math.max( maxError, Number.isFinite( error ) ? error : Infinity );
		if ( error <= 1e-3 ) matched ++;
		else if ( mismatches.length < 4 ) mismatches.push( [ o.toArray(), d.toArray(), got.toArray(), expected.toArray() ] );

	}

	if ( seen.size !== COUNT ) throw new Error( `read back ${seen.size} distinct samples of ${COUNT}` );
	target.dispose();
	material.dispose();
	originTexture.dispose();
	directionTexture.dispose();
	extraTexture.dispose();
	return { samples: COUNT, matched, fraction: matched / COUNT, maxError, outside, mismatches };

};

await renderer.init();
document.title = 'ready';
