import type { Box3, Matrix4, Vector3 } from 'three';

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
