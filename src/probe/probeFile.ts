import { Box3, Matrix4, Vector3 } from 'three';
import { describeValue, fail } from '../utils/validation.js';

/**
 * A baked probe on disk: this JSON plus six PNG faces beside it. PNG, 8 bits per channel, sRGB
 * encoded, with the coverage in alpha: what the examples' rooms need (radiance within 0..1, and
 * an alpha that shadows read). Radiance above 1 (bright emitters, HDR skies) would need an HDR
 * format (KTX2 or RGBE), which the bake does not write yet; it warns when it clips, and
 * `radiance` records how much did.
 */
export interface LocalCubemapJSON {
	format: 'three-local-cubemap/probe';
	version: 1;
	position: [ number, number, number ];
	box: { min: [ number, number, number ]; max: [ number, number, number ] };
	/** Box space → world, column-major as Matrix4.elements. */
	boxMatrix: number[];
	influence: { min: [ number, number, number ]; max: [ number, number, number ] } | null;
	blendDistance: number;
	priority: number;
	near: number;
	far: number;
	/** Face size of the capture. */
	resolution: number;
	/** The six faces, +x -x +y -y +z -z, as URLs relative to the JSON (or absolute: data:, blob:, http:). */
	faces: string[];
	/** probe.distanceRoughness (0 to 1). Optional in files, default 0. */
	distanceRoughness?: number;
	/** How the faces store radiance: 8-bit sRGB, the largest linear value captured, the fraction of texels clipped at 1. */
	radiance?: { encoding: 'srgb8'; max: number; clipped: number };
	/** The capture settings of the last capture() (layer mask, bounces), for re-baking; null if never captured. */
	captured?: { layers: number; bounces: number } | null;
}

export interface LocalCubemapGroupJSON {
	format: 'three-local-cubemap/group';
	version: 1;
	maxProbesPerMaterial: number;
	probes: LocalCubemapJSON[];
}

/** What a probe file gives back, ready for `new LocalCubemap( ... )` (with the loaded texture). */
export interface ParsedProbe {
	position: Vector3;
	box: Box3;
	boxMatrix: Matrix4;
	influence: Box3 | null;
	blendDistance: number;
	priority: number;
	near: number;
	far: number;
	resolution: number;
	faces: string[];
	distanceRoughness: number;
}

function triple( where: string, name: string, value: unknown ): Vector3 {

	if ( ! Array.isArray( value ) || value.length !== 3 || ! value.every( ( x ) => typeof x === 'number' && Number.isFinite( x ) ) ) {

		fail( where, `${name} must be three finite numbers, got ${JSON.stringify( value )}` );

	}

	return new Vector3( ...( value as [ number, number, number ] ) );

}

function finite( where: string, name: string, value: unknown ): number {

	if ( typeof value !== 'number' || ! Number.isFinite( value ) ) fail( where, `${name} must be a finite number, got ${describeValue( value )}` );
	return value;

}

function boxOf( where: string, name: string, value: unknown ): Box3 {

	const b = value as { min?: unknown; max?: unknown } | null;
	if ( ! b || typeof b !== 'object' ) fail( where, `${name} must be { min, max }, got ${describeValue( value )}` );
	return new Box3( triple( where, `${name}.min`, b.min ), triple( where, `${name}.max`, b.max ) );

}

/** Reads and checks a probe file's JSON (the probe's own checks follow when it is made). */
export function parseProbeJSON( where: string, json: unknown ): ParsedProbe {

	const j = json as Partial<LocalCubemapJSON> | null;
	if ( ! j || typeof j !== 'object' ) fail( where, `a probe file must hold a JSON object, got ${describeValue( json )}` );
	if ( j.format !== 'three-local-cubemap/probe' ) fail( where, `not a probe file: format is ${JSON.stringify( j.format )}, expected "three-local-cubemap/probe"` );
	if ( j.version !== 1 ) fail( where, `probe file version ${JSON.stringify( j.version )} is not supported (this version reads 1)` );
	if ( ! Array.isArray( j.boxMatrix ) || j.boxMatrix.length !== 16 || ! j.boxMatrix.every( ( x ) => typeof x === 'number' && Number.isFinite( x ) ) ) {

		fail( where, 'boxMatrix must be 16 finite numbers' );

	}

	if ( ! Array.isArray( j.faces ) || j.faces.length !== 6 || ! j.faces.every( ( f ) => typeof f === 'string' && f.length > 0 ) ) {

		fail( where, 'faces must be six URLs (+x, -x, +y, -y, +z, -z)' );

	}

	const resolution = finite( where, 'resolution', j.resolution );
	if ( ! Number.isInteger( resolution ) || resolution < 1 ) fail( where, `resolution must be a positive integer, got ${resolution}` );
	const distanceRoughness = j.distanceRoughness === undefined ? 0 : finite( where, 'distanceRoughness', j.distanceRoughness );
	if ( distanceRoughness < 0 || distanceRoughness > 1 ) fail( where, `distanceRoughness must be from 0 to 1, got ${distanceRoughness}` );
	if ( j.radiance !== undefined && j.radiance.encoding !== 'srgb8' ) {

		fail( where, `radiance.encoding ${JSON.stringify( j.radiance.encoding )} is not supported (this version reads "srgb8": 8-bit sRGB PNG faces)` );

	}

	return {
		position: triple( where, 'position', j.position ),
		box: boxOf( where, 'box', j.box ),
		boxMatrix: new Matrix4().fromArray( j.boxMatrix ),
		influence: j.influence === null || j.influence === undefined ? null : boxOf( where, 'influence', j.influence ),
		blendDistance: finite( where, 'blendDistance', j.blendDistance ),
		priority: finite( where, 'priority', j.priority ),
		near: finite( where, 'near', j.near ),
		far: finite( where, 'far', j.far ),
		resolution,
		faces: j.faces,
		distanceRoughness,
	};

}

/** Reads and checks a group file's JSON. */
export function parseGroupJSON( where: string, json: unknown ): { maxProbesPerMaterial: number; probes: ParsedProbe[] } {

	const j = json as Partial<LocalCubemapGroupJSON> | null;
	if ( ! j || typeof j !== 'object' ) fail( where, `a group file must hold a JSON object, got ${describeValue( json )}` );
	if ( j.format !== 'three-local-cubemap/group' ) fail( where, `not a group file: format is ${JSON.stringify( j.format )}, expected "three-local-cubemap/group"` );
	if ( j.version !== 1 ) fail( where, `group file version ${JSON.stringify( j.version )} is not supported (this version reads 1)` );
	if ( ! Array.isArray( j.probes ) || j.probes.length === 0 ) fail( where, 'probes must be a non-empty array of probe entries' );
	return {
		maxProbesPerMaterial: finite( where, 'maxProbesPerMaterial', j.maxProbesPerMaterial ),
		probes: j.probes.map( ( p, i ) => parseProbeJSON( `${where} probes[${i}]`, p ) ),
	};

}

const v3 = ( v: Vector3 ): [ number, number, number ] => [ v.x, v.y, v.z ];

/** The face file names a bake writes: px.png … nz.png, after a prefix (a group's probes: probe0-px.png …). */
export function faceFileNames( prefix = '' ): string[] {

	return [ 'px', 'nx', 'py', 'ny', 'pz', 'nz' ].map( ( face ) => `${prefix}${face}.png` );

}

/** What toJSON() writes for a probe, given where its faces are. */
export function probeJSON( probe: {
	position: Vector3; box: Box3; boxMatrix: Matrix4; influence: Box3 | null; blendDistance: number; priority: number;
	near: number; far: number; distanceRoughness?: number;
}, resolution: number, faces: string[], extra: Pick<LocalCubemapJSON, 'radiance' | 'captured'> = {} ): LocalCubemapJSON {

	return {
		format: 'three-local-cubemap/probe', version: 1,
		position: v3( probe.position ),
		box: { min: v3( probe.box.min ), max: v3( probe.box.max ) },
		boxMatrix: [ ...probe.boxMatrix.elements ],
		influence: probe.influence ? { min: v3( probe.influence.min ), max: v3( probe.influence.max ) } : null,
		blendDistance: probe.blendDistance,
		priority: probe.priority,
		near: probe.near,
		far: probe.far,
		resolution,
		faces: [ ...faces ],
		distanceRoughness: probe.distanceRoughness ?? 0,
		...extra,
	};

}
