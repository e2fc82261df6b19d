import { Box3, Matrix4, Vector3 } from 'three';
import { describeValue, fail } from '../utils/validation.js';

/**
 * A baked probe on disk: this JSON plus its cube beside it, in one of two image formats
 * (`imageFormat`). `png`: six PNG faces, 8 bits per channel, sRGB radiance, coverage in alpha;
 * small, but radiance above 1 clips. `ktx2`: one KTX2 file, an uncompressed RGBA16 SFLOAT cube
 * (linear radiance as captured, coverage in alpha) with the capture's mip chain, zlib-
 * supercompressed by default; what a scene with lamps, sun or sky brighter than 1 needs.
 * `radiance` records what the bake saw and what the file clipped.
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
	/** How the cube is stored: six PNG faces (`faces`) or one KTX2 cube (`cube`). Optional in files, default png. */
	imageFormat?: 'png' | 'ktx2';
	/** PNG: the six faces, +x -x +y -y +z -z, as URLs relative to the JSON (or absolute: data:, blob:, http:). */
	faces?: string[];
	/** KTX2: the cube file's URL, relative to the JSON (or absolute). */
	cube?: string;
	/** KTX2: the mip levels the cube file holds (the load checks it). */
	levels?: number;
	/** probe.distanceRoughness (0 to 1). Optional in files, default 0. */
	distanceRoughness?: number;
	/**
	 * How the file stores radiance (srgb8: PNG; rgba16f: KTX2), the largest linear value captured,
	 * the fraction of texels the file clipped at 1, and the fraction above 1 in the capture.
	 */
	radiance?: { encoding: 'srgb8' | 'rgba16f'; max: number; clipped: number; above?: number; mantissaBits?: number };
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
	imageFormat: 'png' | 'ktx2';
	/** The image files: six PNG faces, or the one KTX2 cube. */
	faces: string[];
	/** Mip levels in the KTX2 file (1 for PNG faces: the load builds the chain). */
	levels: number;
	distanceRoughness: number;
}

function triple( where: string, name: string, value: unknown ): Vector3 {

	if ( ! Array.isArray( value ) || value.length !== 3 || ! value.every( ( x ) => typeof x === 'number' && Number.isFinite( x ) ) ) {

		fail( where, `${name} must be three finite numbers, got ${JSON.stringify( value )}` );

	}

	return new Vector3( ...( value as [ number, number, number ] ) );

}

function finite( where: string, name: string, value: unknown ): number {

	if ( typeof value !== 'number' || ! Number.isFinite( value ) ) fail( where,
		`${name} must be a finite number, got ${describeValue( value )}` );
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
	if ( j.format !== 'three-local-cubemap/probe' ) fail( where,
		`not a probe file: format is ${JSON.stringify( j.format )}, expected "three-local-cubemap/probe"` );
	if ( j.version !== 1 ) fail( where, `probe file version ${JSON.stringify( j.version )} is not supported (this version reads 1)` );
	if ( ! Array.isArray( j.boxMatrix ) || j.boxMatrix.length !== 16
		|| ! j.boxMatrix.every( ( x ) => typeof x === 'number' && Number.isFinite( x ) ) ) {

		fail( where, 'boxMatrix must be 16 finite numbers' );

	}

	const resolution = finite( where, 'resolution', j.resolution );
	if ( ! Number.isInteger( resolution ) || resolution < 1 ) fail( where, `resolution must be a positive integer, got ${resolution}` );
	const imageFormat = j.imageFormat ?? 'png';
	let faces: string[], levels = 1;
	if ( imageFormat === 'png' ) {

		if ( ! Array.isArray( j.faces ) || j.faces.length !== 6 || ! j.faces.every( ( f ) => typeof f === 'string' && f.length > 0 ) ) {

			fail( where, 'faces must be six URLs (+x, -x, +y, -y, +z, -z)' );

		}

		faces = j.faces;

	} else if ( imageFormat === 'ktx2' ) {

		if ( typeof j.cube !== 'string' || j.cube.length === 0 ) fail( where,
			`imageFormat "ktx2" needs cube, the KTX2 file's URL, got ${describeValue( j.cube )}` );
		faces = [ j.cube ];
		levels = finite( where, 'levels', j.levels );
		const chain = Math.floor( Math.log2( resolution ) ) + 1;
		if ( ! Number.isInteger( levels ) || levels < 1 || levels > chain ) fail( where,
			`levels must be an integer from 1 to ${chain} (a ${resolution}² cube's mip chain), got ${levels}` );

	} else {

		fail( where, `imageFormat ${JSON.stringify( imageFormat )} is not supported (this version reads "png": six 8-bit sRGB faces, and ` +
			'"ktx2": one RGBA16 SFLOAT cube)' );

	}

	const distanceRoughness = j.distanceRoughness === undefined ? 0 : finite( where, 'distanceRoughness', j.distanceRoughness );
	if ( distanceRoughness < 0 || distanceRoughness > 1 ) fail( where, `distanceRoughness must be from 0 to 1, got ${distanceRoughness}` );
	const encoding = imageFormat === 'png' ? 'srgb8' : 'rgba16f';
	if ( j.radiance !== undefined && j.radiance.encoding !== encoding ) {

		fail( where, `radiance.encoding ${JSON.stringify( j.radiance.encoding )} is not supported with imageFormat "${imageFormat}" (it ` +
			`stores "${encoding}")` );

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
		imageFormat,
		faces,
		levels,
		distanceRoughness,
	};

}

/** Reads and checks a group file's JSON. */
export function parseGroupJSON( where: string, json: unknown ): { maxProbesPerMaterial: number; probes: ParsedProbe[] } {

	const j = json as Partial<LocalCubemapGroupJSON> | null;
	if ( ! j || typeof j !== 'object' ) fail( where, `a group file must hold a JSON object, got ${describeValue( json )}` );
	if ( j.format !== 'three-local-cubemap/group' ) fail( where,
		`not a group file: format is ${JSON.stringify( j.format )}, expected "three-local-cubemap/group"` );
	if ( j.version !== 1 ) fail( where, `group file version ${JSON.stringify( j.version )} is not supported (this version reads 1)` );
	if ( ! Array.isArray( j.probes ) || j.probes.length === 0 ) fail( where, 'probes must be a non-empty array of probe entries' );
	return {
		maxProbesPerMaterial: finite( where, 'maxProbesPerMaterial', j.maxProbesPerMaterial ),
		probes: j.probes.map( ( p, i ) => parseProbeJSON( `${where} probes[${i}]`, p ) ),
	};

}

const v3 = ( v: Vector3 ): [ number, number, number ] => [ v.x, v.y, v.z ];

/** The PNG face file names a bake writes: px.png … nz.png, after a prefix (a group's probes: probe0-px.png …). */
export function faceFileNames( prefix = '' ): string[] {

	return bakedFileNames( 'png', prefix );

}

/** The image files of a bake: six PNG faces (px.png … nz.png) or one KTX2 cube (cube.ktx2), after a prefix. */
export function bakedFileNames( format: 'png' | 'ktx2', prefix = '' ): string[] {

	return format === 'ktx2' ? [ `${prefix}cube.ktx2` ] : [ 'px', 'nx', 'py', 'ny', 'pz', 'nz' ].map( ( face ) => `${prefix}${face}.png` );

}

/** The parts of a probe's file that its bake, not the probe, knows. */
type ProbeFileExtra = Pick<LocalCubemapJSON, 'radiance' | 'captured'> & { imageFormat?: 'png' | 'ktx2'; levels?: number };

/** What toJSON() writes for a probe, given its image files (six PNG faces, or a KTX2 cube of `levels` mip levels). */
export function probeJSON( probe: {
	position: Vector3; box: Box3; boxMatrix: Matrix4; influence: Box3 | null; blendDistance: number; priority: number;
	near: number; far: number; distanceRoughness?: number;
}, resolution: number, files: string[], extra: ProbeFileExtra = {} ): LocalCubemapJSON {

	const { imageFormat = 'png', levels, ...rest } = extra;
	const image = imageFormat === 'ktx2' ? { imageFormat, cube: files[ 0 ], levels } : { imageFormat, faces: [ ...files ] };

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
		...image,
		distanceRoughness: probe.distanceRoughness ?? 0,
		...rest,
	};

}
