// Pins the group GLSL (shaders/localcubemap_group_pars_fragment.glsl) to its TypeScript twin
// (src/core/math/probeWeights.ts): the shader evaluates the weights and shares of four influence
// boxes at a few thousand points, one point per texel of a float target, and the page compares
// them with the TypeScript at the same points. Also the box correction
// (shaders/localcubemap_pars_fragment.glsl against src/core/math/boxIntersection.ts) for rays whose
// origin lies just inside or just outside a box face, where the correction must not jump.
import {
	BufferGeometry, DataTexture, FloatType, Float32BufferAttribute, GLSL3, Matrix4, Mesh, NearestFilter, OrthographicCamera,
	Quaternion, RGBAFormat, Scene, ShaderMaterial, Vector3, WebGLRenderTarget, WebGLRenderer, Box3,
} from 'three';
import groupParsFragment from '../../../shaders/localcubemap_group_pars_fragment.glsl?raw';
import localCubemapParsFragment from '../../../shaders/localcubemap_pars_fragment.glsl?raw';
import { influenceWeight, sharesAt, type InfluenceVolume } from '../../../src/core/math/probeWeights.js';
import { boxContains, correctDirection } from '../../../src/core/math/boxIntersection.js';
import { LocalCubemapUniforms } from '../../../src/core/probe/LocalCubemapUniforms.js';

export interface WeightsResult {
	points: number;
	/** Largest |GPU - TypeScript| over every weight, share and fallback. */
	maxWeightError: number;
	maxShareError: number;
	maxFallbackError: number;
	/** The same comparison against the TypeScript with the blend order reversed: must be large. */
	reversedOrderError: number;
	/** Points where at least two probes had a share in (0, 1): the test covers real blending. */
	blendedPoints: number;
}

export interface CorrectionResult {
	samples: number;
	/** Samples whose origin lies outside the box (just beyond a face). */
	outside: number;
	/** Samples where the GPU's direction lies within 1e-3 · max( 1, |reference| ) of boxIntersection.ts's. */
	matched: number;
	/** Outside samples where the GPU's answer equals the old rule's (the uncorrected direction outside the box): the negative control. */
	outsideMatchingOldRule: number;
}

declare global {
	interface Window { runProbeWeights: () => WeightsResult; runBoxCorrection: () => CorrectionResult }
}

const SIZE = 64; // SIZE² points
const PROBES = 4;

let seed = 1234567;
const random = () => ( seed = ( seed * 16807 ) % 2147483647 ) / 2147483647;

function makeVolumes(): InfluenceVolume[] {

	// Overlapping boxes: a hard-edged one (blendDistance 0), fades, one oriented and scaled box.
	const specs: Array<{ min: [ number, number, number ]; max: [ number, number, number ]; blend: number; matrix: Matrix4 }> = [
		{ min: [ - 3, 0, - 2 ], max: [ 0.5, 3, 2 ], blend: 0.8, matrix: new Matrix4() },
		{ min: [ - 0.5, 0, - 2 ], max: [ 3, 3, 2 ], blend: 1.2, matrix: new Matrix4() },
		{ min: [ - 1, - 1, - 1 ], max: [ 1, 1, 1 ], blend: 0.3,
			matrix: new Matrix4().makeRotationY( 0.6 ).multiply( new Matrix4().makeScale( 1.5, 1, 1 ) ).setPosition( 0, 1.5, 0 ) },
		{ min: [ 1, 0.5, - 0.5 ], max: [ 2, 2.5, 1.5 ], blend: 0, matrix: new Matrix4() },
	];
	return specs.map( ( s ) => {

		const min = new Vector3( ...s.min ), max = new Vector3( ...s.max );
		return {
			influenceMin: min, influenceMax: max, worldToInfluence: s.matrix.clone().invert(), blendDistance: s.blend,
			insideTolerance: 1e-4 * max.distanceTo( min ),
		};

	} );

}

const renderer = new WebGLRenderer();
renderer.setSize( 1, 1 );

window.runProbeWeights = (): WeightsResult => {

	const volumes = makeVolumes();
	const count = SIZE * SIZE;
	const points: Vector3[] = [];
	const pointData = new Float32Array( count * 4 );
	for ( let i = 0; i < count; i ++ ) {

		// Mostly inside the union of the boxes, some outside; every fifth point on a box face.
		const p = new Vector3( random() * 8 - 4, random() * 4 - 0.5, random() * 5 - 2.5 );
		if ( i % 5 === 0 ) p.x = [ - 3, 0.5, - 0.5, 3, 1, 2 ][ i % 6 ];
		// The shader sees float32: compare at the rounded point.
		pointData.set( [ p.x, p.y, p.z, 1 ], i * 4 );
		points.push( new Vector3( pointData[ i * 4 ], pointData[ i * 4 + 1 ], pointData[ i * 4 + 2 ] ) );

	}

	const pointTexture = new DataTexture( pointData, SIZE, SIZE, RGBAFormat, FloatType );
	pointTexture.minFilter = pointTexture.magFilter = NearestFilter;
	pointTexture.needsUpdate = true;

	const material = new ShaderMaterial( {
		glslVersion: GLSL3,
		defines: { LOCAL_CUBEMAP_GROUP: String( PROBES ) },
		uniforms: {
			points: { value: pointTexture },
			mode: { value: 0 },
			localCubemapGroupCount: { value: PROBES },
			localCubemapInfluences: { value: volumes.map( ( v ) => ( {
				worldToInfluence: v.worldToInfluence, influenceMin: v.influenceMin, influenceMax: v.influenceMax,
				blendDistance: v.blendDistance, insideTolerance: v.insideTolerance,
			} ) ) },
		},
		vertexShader: 'void main() { gl_Position = vec4( position.xy, 0.0, 1.0 ); }',
		fragmentShader: `
			precision highp float;
			uniform highp sampler2D points;
			uniform int mode;
			out highp vec4 result;
			${groupParsFragment}
			void main() {
				vec3 p = texelFetch( points, ivec2( gl_FragCoord.xy ), 0 ).xyz;
				float shares[ LOCAL_CUBEMAP_GROUP ];
				float fallback = localCubemapGroupShares( p, shares );
				if ( mode == 0 ) result = vec4( shares[ 0 ], shares[ 1 ], shares[ 2 ], shares[ 3 ] );
				else if ( mode == 1 ) result = vec4( localCubemapInfluenceWeight( localCubemapInfluences[ 0 ], p ),
					localCubemapInfluenceWeight( localCubemapInfluences[ 1 ], p ),
					localCubemapInfluenceWeight( localCubemapInfluences[ 2 ], p ), localCubemapInfluenceWeight( localCubemapInfluences[ 3 ], p ) );
				else result = vec4( fallback );
			}
		`,
	} );

	const geometry = new BufferGeometry();
	geometry.setAttribute( 'position', new Float32BufferAttribute( [ - 1, - 1, 0, 3, - 1, 0, - 1, 3, 0 ], 3 ) );
	const scene = new Scene();
	const quad = new Mesh( geometry, material );
	quad.frustumCulled = false;
	scene.add( quad );
	const camera = new OrthographicCamera();
	const target = new WebGLRenderTarget( SIZE, SIZE, { type: FloatType, format: RGBAFormat, depthBuffer: false } );

	const read = ( mode: number ): Float32Array => {

		material.uniforms.mode.value = mode;
		renderer.setRenderTarget( target );
		renderer.render( scene, camera );
		renderer.setRenderTarget( null );
		const out = new Float32Array( count * 4 );
		renderer.readRenderTargetPixels( target, 0, 0, SIZE, SIZE, out );
		return out;

	};

	const gpuShares = read( 0 );
	const gpuWeights = read( 1 );
	const gpuFallback = read( 2 );
	const reversed = [ ...volumes ].reverse();

	let maxWeightError = 0, maxShareError = 0, maxFallbackError = 0, reversedOrderError = 0, blendedPoints = 0;
	for ( let i = 0; i < count; i ++ ) {

		const expected = sharesAt( volumes, points[ i ] );
		const wrong = sharesAt( reversed, points[ i ] ).shares.reverse();
		let blending = 0;
		for ( let k = 0; k < PROBES; k ++ ) {

			maxWeightError = Math.max( maxWeightError, Math.abs( gpuWeights[ i * 4 + k ] - influenceWeight( volumes[ k ], points[ i ] ) ) );
			maxShareError = Math.max( maxShareError, Math.abs( gpuShares[ i * 4 + k ] - expected.shares[ k ] ) );
			reversedOrderError = Math.max( reversedOrderError, Math.abs( gpuShares[ i * 4 + k ] - wrong[ k ] ) );
			if ( expected.shares[ k ] > 1e-3 && expected.shares[ k ] < 1 - 1e-3 ) blending ++;

		}

		maxFallbackError = Math.max( maxFallbackError, Math.abs( gpuFallback[ i * 4 ] - expected.fallback ) );
		if ( blending >= 2 ) blendedPoints ++;

	}

	target.dispose();
	material.dispose();
	geometry.dispose();
	pointTexture.dispose();
	return { points: count, maxWeightError, maxShareError, maxFallbackError, reversedOrderError, blendedPoints };

};

/** A full-screen pass of `fragmentShader` over a SIZE² float target, read back. */
function renderPass( material: ShaderMaterial ): Float32Array {

	const geometry = new BufferGeometry();
	geometry.setAttribute( 'position', new Float32BufferAttribute( [ - 1, - 1, 0, 3, - 1, 0, - 1, 3, 0 ], 3 ) );
	const quad = new Mesh( geometry, material );
	quad.frustumCulled = false;
	const scene = new Scene().add( quad );
	const target = new WebGLRenderTarget( SIZE, SIZE, { type: FloatType, format: RGBAFormat, depthBuffer: false } );
	renderer.setRenderTarget( target );
	renderer.render( scene, new OrthographicCamera() );
	renderer.setRenderTarget( null );
	const out = new Float32Array( SIZE * SIZE * 4 );
	renderer.readRenderTargetPixels( target, 0, 0, SIZE, SIZE, out );
	target.dispose();
	geometry.dispose();
	return out;

}

function floatTexture( data: Float32Array<ArrayBuffer> ): DataTexture {

	const texture = new DataTexture( data, SIZE, SIZE, RGBAFormat, FloatType );
	texture.minFilter = texture.magFilter = NearestFilter;
	texture.needsUpdate = true;
	return texture;

}

window.runBoxCorrection = (): CorrectionResult => {

	// An oriented, unevenly scaled box with C off its centre; corners exact in float32.
	const boxMatrix = new Matrix4().compose( new Vector3( 0.7, 1.1, - 0.4 ),
		new Quaternion().setFromAxisAngle( new Vector3( 0.2, 1, 0.3 ).normalize(), 0.5 ), new Vector3( 1.1, 0.9, 1.2 ) );
	const box = new Box3( new Vector3( - 2, - 1.25, - 1.5 ), new Vector3( 2.5, 1.5, 1.75 ) );
	const uniforms = new LocalCubemapUniforms()
		.updateFrom( { position: new Vector3( 0.6, - 0.3, 0.4 ).applyMatrix4( boxMatrix ), box, boxMatrix } );
	const size = box.getSize( new Vector3() );
	const count = SIZE * SIZE;
	const origins = new Float32Array( count * 4 ), directions = new Float32Array( count * 4 );
	for ( let i = 0; i < count; i ++ ) {

		// A point of a face, moved 1–5 % of the box's size inwards or outwards along the face's axis.
		const local = new Vector3( random(), random(), random() ).multiply( size ).add( box.min );
		const axis = i % 3, high = ( i >> 2 ) % 2 === 1, outwards = i % 2 === 0;
		const offset = ( 0.01 + 0.04 * random() ) * size.getComponent( axis ) * ( high === outwards ? 1 : - 1 );
		local.setComponent( axis, ( high ? box.max : box.min ).getComponent( axis ) + offset );
		const origin = local.applyMatrix4( boxMatrix );
		const direction = new Vector3( random() - 0.5, random() - 0.5, random() - 0.5 ).normalize();
		origins.set( [ origin.x, origin.y, origin.z, 1 ], i * 4 );
		directions.set( [ direction.x, direction.y, direction.z, 0 ], i * 4 );

	}

	const originTexture = floatTexture( origins ), directionTexture = floatTexture( directions );
	const material = new ShaderMaterial( {
		glslVersion: GLSL3,
		defines: { USE_LOCAL_CUBEMAP: '' },
		uniforms: { origins: { value: originTexture }, directions: { value: directionTexture }, localCubemap: { value: uniforms } },
		vertexShader: 'out vec3 vLocalCubemapWorldPosition; void main() { vLocalCubemapWorldPosition = vec3( 0.0 ); gl_Position = vec4( ' +
			'position.xy, 0.0, 1.0 ); }',
		fragmentShader: `
			precision highp float;
			uniform highp sampler2D origins;
			uniform highp sampler2D directions;
			out highp vec4 result;
			${localCubemapParsFragment}
			void main() {
				ivec2 texel = ivec2( gl_FragCoord.xy );
				result = vec4( localCubemapCorrectDirection( texelFetch( origins, texel, 0 ).xyz, texelFetch( directions, texel, 0 ).xyz ), 1.0 );
			}
		`,
	} );
	const gpu = renderPass( material );

	let outside = 0, matched = 0, outsideMatchingOldRule = 0;
	const o = new Vector3(), d = new Vector3(), expected = new Vector3(), got = new Vector3();
	for ( let i = 0; i < count; i ++ ) {

		o.fromArray( origins, i * 4 );
		d.fromArray( directions, i * 4 );
		got.fromArray( gpu, i * 4 );
		correctDirection( uniforms, uniforms.position, o, d, expected );
		if ( got.distanceTo( expected ) <= 1e-3 * Math.max( 1, expected.length() ) ) matched ++;
		if ( ! boxContains( uniforms, o ) ) {

			outside ++;
			if ( got.distanceTo( d ) <= 1e-3 ) outsideMatchingOldRule ++;

		}

	}

	material.dispose();
	originTexture.dispose();
	directionTexture.dispose();
	return { samples: count, outside, matched, outsideMatchingOldRule };

};

document.title = 'ready';
