// Reading a probe or group file (what toFiles() wrote) back: imported by the loads when called, so
// that an app that never loads does not carry the parser.
import { Box3, Matrix4, Vector3 } from 'three';
import { describeValue, fail } from '../utils/validation.js';
import type { LocalCubemapGroupJSON, LocalCubemapJSON, ParsedProbe } from './probeFile.js';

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
