import type { Box3, Matrix4 } from 'three';
import type { ParsedProbe } from '../files/probeFile.js';
import { describeValue, fail } from '../utils/validation.js';
import { nodeName, type GLTFProbeDescription } from './probeExtras.js';
import type { LoaderParser } from './gltfLocalCubemaps.js';
import type { GLTFParserLike } from './reflectionProbes.js';

/**
 * `EXT_local_cubemap_bake` (this package's vendor extension, docs/gltf.md): on a probe node of the
 * extras convention, `{ version: 1, probe, bufferView }`: `probe` is the probe file toFiles() writes
 * (format "three-local-cubemap/probe", imageFormat "ktx2", no `cube` URL) and `bufferView` holds the
 * KTX2 cube it names. The plugin loads such a probe as LocalCubemap.load does: no capture.
 */
export const LOCAL_CUBEMAP_BAKE = 'EXT_local_cubemap_bake';
export const LOCAL_CUBEMAP_BAKE_VERSION = 1;

/** A node's embedded bake, checked: the probe file's JSON and the buffer view of its KTX2 cube; or null. */
export function embeddedBakeOf( parser: GLTFParserLike, probe: GLTFProbeDescription ): { json: object; bufferView: number } | null {

	const node = parser.associations.get( probe.object )?.nodes;
	const def = node === undefined ? undefined : parser.json.nodes?.[ node ]?.extensions?.[ LOCAL_CUBEMAP_BAKE ];
	if ( def === undefined ) return null;
	const where = `${nodeName( probe.object )} ${LOCAL_CUBEMAP_BAKE}`;
	const { version, probe: json, bufferView } = ( def ?? {} ) as { version?: unknown; probe?: unknown; bufferView?: unknown };
	if ( version !== LOCAL_CUBEMAP_BAKE_VERSION ) fail( where, `version is ${describeValue( version )}; this release reads version 1` );
	if ( ! json || typeof json !== 'object' ) fail( where, `probe must be the probe file's JSON object, got ${describeValue( json )}` );
	if ( ! Number.isInteger( bufferView ) || ( bufferView as number ) < 0 ) fail( where, `bufferView must be a buffer view index, got ${describeValue( bufferView )}` );
	return { json, bufferView: bufferView as number };

}

const EPSILON = 1e-5;

function near( a: readonly number[], b: readonly number[] ): boolean {

	return a.length === b.length && a.every( ( x, i ) => Math.abs( x - b[ i ] ) <= EPSILON * ( 1 + Math.abs( x ) ) );

}

const boxArray = ( box: Box3 | null ): number[] => box ? [ ...box.min.toArray(), ...box.max.toArray() ] : [];
const matrixArray = ( matrix: Matrix4 ): number[] => [ ...matrix.elements ];

/**
 * A bake is of the node as the file has it now: a node edited after the bake (C moved, the box
 * scaled, the influence or a field changed) would show a cube captured elsewhere, so it is refused.
 */
export function assertBakeMatchesNode( where: string, parsed: ParsedProbe, probe: GLTFProbeDescription ): void {

	const checks: Array<[ string, number[], number[] ]> = [
		[ 'capture point C', parsed.position.toArray(), probe.position.toArray() ],
		[ 'box', boxArray( parsed.box ), boxArray( probe.box ) ],
		[ 'box orientation', matrixArray( parsed.boxMatrix ), matrixArray( probe.boxMatrix ) ],
		[ 'influence', boxArray( parsed.influence ?? parsed.box ), boxArray( probe.influence ?? probe.box ) ],
		[ 'blendDistance', [ parsed.blendDistance ], [ probe.blendDistance ]],
		[ 'priority', [ parsed.priority ], [ probe.priority ]],
		[ 'distanceRoughness', [ parsed.distanceRoughness ], [ probe.distanceRoughness ]],
	];
	const changed = checks.filter( ( [ , baked, now ] ) => ! near( baked, now ) );
	if ( changed.length === 0 ) return;
	const [ name, baked, now ] = changed[ 0 ];
	fail( where, `the embedded bake is stale: the node's ${changed.map( ( c ) => c[ 0 ] ).join( ', ' )} changed since (${name} baked ` +
		`${JSON.stringify( baked )}, now ${JSON.stringify( now )}); bake the file again (npx three-local-cubemap bake --embed)` );

}

/**
 * The probe of a node's embedded bake, or null when it has none: its JSON checked as a probe file
 * and against the node, its cube handed to the entry's KTX2 load (`fromParsed`, one decoder) as a
 * blob: URL of the buffer view's bytes.
 */
export async function loadEmbeddedBake<Probe>( where: string, parser: LoaderParser, description: GLTFProbeDescription,
	fromParsed: ( where: string, parsed: ParsedProbe ) => Promise<Probe> ): Promise<Probe | null> {

	const bake = embeddedBakeOf( parser, description );
	if ( ! bake ) return null;
	const at = `${where} ${nodeName( description.object )} (its embedded bake)`;
	const [ { parseProbeJSON }, bytes ] = await Promise.all( [ import( '../files/probeParse.js' ),
		parser.getDependency( 'bufferView', bake.bufferView ) as Promise<ArrayBuffer> ] );
	const cube = URL.createObjectURL( new Blob( [ bytes ], { type: 'image/ktx2' } ) );
	try {

		const parsed = parseProbeJSON( at, { ...bake.json, imageFormat: 'ktx2', cube } );
		assertBakeMatchesNode( at, parsed, description );
		return await fromParsed( at, parsed );

	} finally {

		URL.revokeObjectURL( cube );

	}

}
