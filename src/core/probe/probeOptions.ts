import { Matrix4, type Box3, type Layers, type TextureDataType, type Vector3 } from 'three';
import { boxContains } from '../math/boxIntersection.js';
import type { LocalCubemapUniforms } from './LocalCubemapUniforms.js';
import { CAPTURE_MEMORY_LIMIT, CAPTURE_MEMORY_WARNING, estimateCaptureBytes, formatBytes } from './captureMemory.js';
import { assertFiniteVector, assertInvertibleMatrix, assertKnownKeys, assertValidBox, describeValue, fail } from '../utils/validation.js';

/**
 * A probe's options, the same in both entries; `Texture` is what each entry's probe accepts as a
 * cubemap made elsewhere (a loaded CubeTexture, or that renderer's cube render target).
 */
export interface ProbeOptions<Texture> {
	/** C: where the cubemap is (or was) baked, in world space. Must lie inside the box. */
	position: Vector3;
	/** The proxy box: world space, or the space of `boxMatrix` when given. */
	box: Box3;
	/** Box space → world, for an oriented (rotated, moved) box. */
	boxMatrix?: Matrix4;
	/** Face size of the cubemap `capture()` renders. Default 256. */
	resolution?: number;
	/** Texel type of the captured cubemap. Default HalfFloatType (HDR radiance). */
	type?: TextureDataType;
	/** A cubemap made elsewhere (capture() renders into a render target given here). */
	texture?: Texture;
	/** Capture camera clip planes. Defaults 0.05 and 1000. */
	near?: number;
	far?: number;
	/**
	 * Where the probe applies in a LocalCubemapGroup, in the same space as `box`. Default: the box.
	 * A probe alone ignores it.
	 */
	influence?: Box3;
	/** In a group: the width of the fade inside the influence box (box-space units). Default 0: no fade. */
	blendDistance?: number;
	/** In a group: higher priorities blend over lower ones. Default 0. */
	priority?: number;
}

export interface CaptureOptions {
	/** Which layers the capture sees (e.g. static geometry only), a THREE.Layers. Default: layer 0 only. */
	layers?: Layers;
	/**
	 * Bakes this many times in a row, so that PBR surfaces bound to the probe carry the previous
	 * bake's reflections into the next (a second bounce). Default 1.
	 */
	bounces?: number;
}

/** captureAsync()'s options: capture()'s, and how it reports and stops. */
export interface ProgressiveCaptureOptions extends CaptureOptions {
	/** Called after each step with the fraction done (0–1] and what the step was ('compile', 'colour', …). */
	onProgress?: ( fraction: number, step: string ) => void;
	/** Aborting it stops the capture between two steps: the promise rejects with an AbortError and the probe keeps its last cubemap. */
	signal?: AbortSignal;
}

/**
 * A probe's events: `capture` after each bake, `update` after update() (and when distanceRoughness
 * turns on from 0 or back), `dispose` before its GPU memory goes.
 */
export interface LocalCubemapEventMap {
	capture: object;
	update: object;
	dispose: object;
}

/**
 * The options both entries' LocalCubemap share (the WebGL one and three-local-cubemap/webgpu),
 * validated in one place so the two give the same errors for the same mistakes.
 */

/** The options every probe knows. */
export const PROBE_OPTION_KEYS = [ 'position', 'box', 'boxMatrix', 'resolution', 'type', 'texture', 'near', 'far' ] as const;
const CAPTURE_KEYS = [ 'layers', 'bounces' ] as const;
const PROGRESSIVE_CAPTURE_KEYS = [ ...CAPTURE_KEYS, 'onProgress', 'signal' ] as const;

export interface ProbeShape {
	position: Vector3;
	box: Box3;
	boxMatrix: Matrix4;
	near: number;
	far: number;
}

/**
 * The probe's geometry and clip planes from its options (copies, validated); the texture is the
 * caller's. `keys`: the options the caller's probe knows (an entry may know more than these).
 */
type ProbeShapeOptions = { position: Vector3; box: Box3; boxMatrix?: Matrix4; near?: number; far?: number };

export function resolveProbeShape( where: string, options: ProbeShapeOptions, keys: readonly string[] = PROBE_OPTION_KEYS ): ProbeShape {

	if ( ! options || typeof options !== 'object' ) fail( where, `options must be an object with position and box, got ${describeValue( options )}` );
	assertKnownKeys( where, 'options', options, keys );

	assertFiniteVector( where, 'position', options.position );
	assertValidBox( where, options.box );
	if ( options.boxMatrix !== undefined ) assertInvertibleMatrix( where, 'boxMatrix', options.boxMatrix );

	const near = options.near ?? 0.05;
	const far = options.far ?? 1000;
	if ( ! ( near > 0 ) || ! ( far > near ) || ! Number.isFinite( far ) ) {

		fail( where, `near and far must satisfy 0 < near < far < Infinity, got near ${near}, far ${far}` );

	}

	return {
		position: options.position.clone(),
		box: options.box.clone(),
		boxMatrix: options.boxMatrix ? options.boxMatrix.clone() : new Matrix4(),
		near,
		far,
	};

}

/** The face size of a probe that makes its own cubemap: a positive integer, 256 by default. */
export function resolveResolution( where: string, resolution: number | undefined ): number {

	const size = resolution ?? 256;
	if ( ! Number.isInteger( size ) || size < 1 ) fail( where, `resolution must be a positive integer, got ${size}` );
	return size;

}

/** Refuses (before anything is allocated) a capture too big for any GPU, warns about one too big for most. */
export function checkCaptureMemory( where: string, resolution: number, type: TextureDataType ): void {

	const bytes = estimateCaptureBytes( resolution, type );
	const what = `resolution ${resolution} needs about ${formatBytes( bytes )} of GPU memory to capture (radiance cube with mipmaps, PMREM, coverage copy)`;
	if ( bytes > CAPTURE_MEMORY_LIMIT ) fail( where, `${what}, above the limit of ${formatBytes( CAPTURE_MEMORY_LIMIT )}; use a smaller resolution (256–1024 is typical)` );
	if ( bytes > CAPTURE_MEMORY_WARNING ) console.warn( `three-local-cubemap: ${where}: ${what}, more than ${formatBytes( CAPTURE_MEMORY_WARNING )}: mobile GPUs and standalone headsets may run out` );

}

/** THREE.Layers has no `isLayers` flag: a mask number and the test method tell it (a bare number has neither). */
function isLayers( value: unknown ): value is Layers {

	const layers = value as Layers | null;
	return !! layers && typeof layers === 'object' && typeof layers.mask === 'number' && typeof layers.test === 'function';

}

/** capture()'s options: which layers the capture sees, and how many bounces. */
export function resolveCaptureOptions( where: string, options: CaptureOptions ): { layers: Layers | undefined; bounces: number } {

	if ( ! options || typeof options !== 'object' ) fail( where, `capture(): options must be an object { layers, bounces }, got ${describeValue( options )}` );
	assertKnownKeys( where, 'capture() options', options, CAPTURE_KEYS );
	return resolveCaptureSettings( where, options );

}

/** captureAsync()'s options: capture()'s, a progress callback and an AbortSignal. */
export function resolveProgressiveCaptureOptions( where: string, options: ProgressiveCaptureOptions ): {
	layers: Layers | undefined; bounces: number; onProgress: ( ( fraction: number, step: string ) => void ) | null;
	signal: AbortSignal | null; } {

	if ( ! options || typeof options !== 'object' ) {

		fail( where, `captureAsync(): options must be an object { layers, bounces, onProgress, signal }, got ${describeValue( options )}` );

	}

	assertKnownKeys( where, 'captureAsync() options', options, PROGRESSIVE_CAPTURE_KEYS );
	const { onProgress, signal } = options;
	if ( onProgress !== undefined && typeof onProgress !== 'function' ) {

		fail( where, `captureAsync(): onProgress must be a function ( fraction, step ) => void, got ${describeValue( onProgress )}` );

	}

	const isSignal = !! signal && typeof signal === 'object' && typeof ( signal as AbortSignal ).aborted === 'boolean';
	if ( signal !== undefined && ! isSignal ) fail( where, `captureAsync(): signal must be an AbortSignal, got ${describeValue( signal )}` );
	return { ...resolveCaptureSettings( where, options ), onProgress: onProgress ?? null, signal: signal ?? null };

}

function resolveCaptureSettings( where: string, options: CaptureOptions ): { layers: Layers | undefined; bounces: number } {

	const layers = options.layers;
	if ( layers !== undefined && ! isLayers( layers ) ) {

		fail( where, `capture(): layers must be a THREE.Layers (e.g. const layers = new THREE.Layers(); layers.set( 3 )), got ${describeValue( layers )}; a layer number is not a layer mask` );

	}

	const bounces = options.bounces ?? 1;
	if ( ! Number.isInteger( bounces ) || bounces < 1 || bounces > 8 ) fail( where, `capture(): bounces must be an integer from 1 to 8, got ${describeValue( bounces )}` );
	return { layers, bounces };

}

/**
 * A probe's update() for both entries: checks its shape (C, box, boxMatrix) and refreshes its
 * uniforms from it; C must lie inside the box.
 */
export function updateProbeShape( where: string,
	probe: { position: Vector3; box: Box3; boxMatrix: Matrix4; uniform: { value: LocalCubemapUniforms } } ): void {

	assertFiniteVector( where, 'position', probe.position );
	assertValidBox( where, probe.box );
	assertInvertibleMatrix( where, 'boxMatrix', probe.boxMatrix );
	const uniforms = probe.uniform.value.updateFrom( probe );
	if ( ! boxContains( uniforms, probe.position ) ) {

		const p = probe.position;
		fail( where, `position (${p.x}, ${p.y}, ${p.z}) lies outside the box: the cubemap must be baked inside it` );

	}

}

/** The options of a probe's place in a LocalCubemapGroup (both entries). */
export const GROUP_MEMBER_OPTION_KEYS = [ 'influence', 'blendDistance', 'priority' ] as const;

/** A probe's place in a group: where it applies, its fade, its blend order. */
export interface GroupMember {
	influence: Box3 | null;
	blendDistance: number;
	priority: number;
}

/** The group options of a probe (the influence copied), validated. */
export function resolveGroupMember( where: string, options: { influence?: Box3; blendDistance?: number; priority?: number } ): GroupMember {

	if ( options.influence !== undefined ) assertValidBox( where, options.influence, 'influence' );
	const member = { influence: options.influence ? options.influence.clone() : null, blendDistance: options.blendDistance ?? 0,
		priority: options.priority ?? 0 };
	checkGroupMember( where, member );
	return member;

}

/** Validates a probe's group state (at update(): the fields are the user's to change). */
export function checkGroupMember( where: string, member: GroupMember ): void {

	if ( member.influence !== null ) assertValidBox( where, member.influence, 'influence' );
	if ( typeof member.blendDistance !== 'number' || ! ( member.blendDistance >= 0 ) || ! Number.isFinite( member.blendDistance ) ) {

		fail( where, `blendDistance must be a finite number >= 0, got ${describeValue( member.blendDistance )}` );

	}

	if ( typeof member.priority !== 'number' || ! Number.isFinite( member.priority ) ) fail( where, `priority must be a finite number, got ${describeValue( member.priority )}` );

}
