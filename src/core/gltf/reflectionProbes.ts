import { EquirectangularReflectionMapping, Vector3, type Material, type Object3D, type Texture } from 'three';
import { materialKindOf } from '../material/bindingSource.js';
import { describeValue, fail } from '../utils/validation.js';
import { LOCAL_CUBEMAP_EXTRAS, boxFromFrame, nodeName, readProbeExtras, type GLTFProbeDescription } from './probeExtras.js';

/**
 * `MX_reflection_probes` (Third Room's glTF extension): the root lists `reflectionProbes`, each a
 * `reflectionProbeTexture` (an equirectangular image) and an optional `size` (the box, metres);
 * a node's `reflectionProbe` places one there (C at the node, the box of `size` centred on it in
 * the node's frame), the scene's is the environment outside every box.
 */
export const MX_REFLECTION_PROBES = 'MX_reflection_probes';

/** What GLTFLoader's parser gives a plugin, as far as the probes need it. */
export interface GLTFParserLike {
	json: {
		extensions?: Record<string, unknown>;
		nodes?: Array<{ extensions?: Record<string, unknown> }>;
		scenes?: Array<{ extensions?: Record<string, unknown> }>;
	};
	associations: Map<unknown, { nodes?: number } | undefined>;
}

/** A probe of the file: its description and where its cube comes from (null: capture it). */
export interface GLTFProbe extends GLTFProbeDescription {
	/** The glTF texture index of an MX_reflection_probes probe's equirectangular image, or null. */
	equirectTexture: number | null;
}

export interface GLTFProbes {
	probes: GLTFProbe[];
	/** The scene's MX_reflection_probes texture (an equirectangular environment), or null. */
	environmentTexture: number | null;
}

interface ProbeDef { reflectionProbeTexture?: { index?: unknown }; size?: unknown }

function probeDefs( json: GLTFParserLike[ 'json' ] ): ProbeDef[] {

	const where = `${MX_REFLECTION_PROBES} (the root extension)`;
	const root = json.extensions?.[ MX_REFLECTION_PROBES ] as { reflectionProbes?: unknown } | undefined;
	if ( root === undefined ) return [];
	if ( ! Array.isArray( root.reflectionProbes ) ) fail( where, `reflectionProbes must be an array, got ${describeValue( root.reflectionProbes )}` );
	return root.reflectionProbes.map( ( def: ProbeDef, i: number ) => {

		const at = `${MX_REFLECTION_PROBES} reflectionProbes[${i}]`;
		if ( ! def || typeof def !== 'object' ) fail( at, `must be an object { reflectionProbeTexture, size? }, got ${describeValue( def )}` );
		const index = def.reflectionProbeTexture?.index;
		if ( ! Number.isInteger( index ) || ( index as number ) < 0 ) fail( at,
			`reflectionProbeTexture.index must be a texture index, got ${describeValue( index )}` );
		if ( def.size !== undefined && ( ! Array.isArray( def.size ) || def.size.length !== 3
			|| ! def.size.every( ( x ) => typeof x === 'number' && x > 0 && Number.isFinite( x ) ) ) ) {

			fail( at, `size must be three positive numbers (the box in metres), got ${JSON.stringify( def.size )}` );

		}

		return def;

	} );

}

function probeIndexOf( where: string, extensions: Record<string, unknown> | undefined, count: number ): number | null {

	const ext = extensions?.[ MX_REFLECTION_PROBES ] as { reflectionProbe?: unknown } | undefined;
	if ( ext === undefined ) return null;
	const index = ext.reflectionProbe;
	if ( ! Number.isInteger( index ) || ( index as number ) < 0 || ( index as number ) >= count ) {

		fail( where, `${MX_REFLECTION_PROBES}.reflectionProbe is ${describeValue( index )}; the file has ${count} reflection probes` +
			`${count > 0 ? ` (0 to ${count - 1})` : ''}` );

	}

	return index as number;

}

function describeMX( object: Object3D, def: ProbeDef, index: number ): GLTFProbe {

	const where = `${nodeName( object )} (${MX_REFLECTION_PROBES} reflectionProbes[${index}])`;
	if ( def.size === undefined ) fail( where, 'a node\'s reflection probe needs size (its box); a probe without size is the scene\'s environment' );
	const half = new Vector3( ...( def.size as [ number, number, number ] ) ).multiplyScalar( 0.5 );
	const { box, boxMatrix } = boxFromFrame( where, object.matrixWorld, half );
	const name = ( object.userData as { name?: string } ).name ?? object.name;
	return {
		name, object, position: new Vector3().setFromMatrixPosition( object.matrixWorld ), box, boxMatrix, influence: null,
		blendDistance: 0, priority: 0, resolution: undefined, near: undefined, far: undefined, distanceRoughness: 0,
		equirectTexture: def.reflectionProbeTexture!.index as number,
	};

}

/**
 * A node scaled to 0 on an axis loads as an identity transform (three cannot decompose it), so a
 * flat probe or influence box is told from the file's node, before the objects are read.
 */
function assertNoFlatNodes( parser: GLTFParserLike, scene: Object3D ): void {

	scene.traverse( ( object ) => {

		if ( ( object.userData as Record<string, unknown> )[ LOCAL_CUBEMAP_EXTRAS ] === undefined ) return;
		const node = parser.associations.get( object )?.nodes;
		const def = ( node === undefined ? undefined : parser.json.nodes?.[ node ] ) as { scale?: number[]; matrix?: number[] } | undefined;
		const scale = def?.matrix ? [ 0, 4, 8 ].map( ( i ) => Math.hypot( ...def.matrix!.slice( i, i + 3 ) ) ) : def?.scale;
		const flat = [ 'x', 'y', 'z' ].filter( ( _, i ) => scale !== undefined && ! ( Math.abs( scale[ i ] ) > 1e-9 ) );
		if ( flat.length > 0 ) fail( nodeName( object ), `its box is flat: scale ${flat.join( ' and ' )} is 0; a proxy box needs volume on every axis` );

	} );

}

/**
 * Every probe of a loaded glTF scene: the extras convention's (cubes to capture) and
 * MX_reflection_probes' (cubes from their textures), in scene order, and the scene's environment.
 */
export function readGLTFProbes( parser: GLTFParserLike, scene: Object3D, sceneIndex: number ): GLTFProbes {

	const defs = probeDefs( parser.json );
	assertNoFlatNodes( parser, scene );
	const extras = readProbeExtras( scene );
	const fromExtras = new Set( extras.map( ( probe ) => probe.object ) );
	const probes: GLTFProbe[] = [];
	scene.traverse( ( object ) => {

		const node = parser.associations.get( object )?.nodes;
		const nodeDef = node === undefined ? undefined : parser.json.nodes?.[ node ];
		const index = probeIndexOf( nodeName( object ), nodeDef?.extensions, defs.length );
		if ( index !== null && fromExtras.has( object ) ) fail( nodeName( object ), 'is a probe twice: by extras.localCubemap and by ' +
			`${MX_REFLECTION_PROBES}; keep one` );
		if ( index !== null ) probes.push( describeMX( object, defs[ index ], index ) );
		else if ( fromExtras.has( object ) ) probes.push( { ...extras.find( ( probe ) => probe.object === object )!, equirectTexture: null } );

	} );
	const sceneDef = parser.json.scenes?.[ sceneIndex ];
	const environment = probeIndexOf( `scenes[${sceneIndex}]`, sceneDef?.extensions, defs.length );
	return { probes, environmentTexture: environment === null ? null : defs[ environment ].reflectionProbeTexture!.index as number };

}

/** The materials under `root` a binding can extend (the five built-in kinds), each once, that `filter` keeps. */
export function bindableMaterials( root: Object3D, filter: ( material: Material, mesh: Object3D ) => boolean = () => true ): Material[] {

	const found = new Set<Material>();
	root.traverse( ( object ) => {

		const material = ( object as { material?: Material | Material[] } ).material;
		if ( ! material || ( object as { isMesh?: boolean } ).isMesh !== true ) return;
		for ( const m of Array.isArray( material ) ? material : [ material ] ) {

			if ( materialKindOf( m ) !== null && filter( m, object ) ) found.add( m );

		}

	} );
	return [ ...found ];

}

/**
 * An equirectangular glTF texture turned upright for three's equirectangular lookup (v = 1 up):
 * glTF images are uploaded top row first (flipY false), so an ImageBitmap is flipped once here
 * (the upload ignores flipY for bitmaps) and any other image is uploaded with flipY.
 */
export async function uprightEquirect<T extends Texture>( texture: T ): Promise<T> {

	const image = texture.image as unknown;
	if ( typeof ImageBitmap !== 'undefined' && image instanceof ImageBitmap ) {

		texture.image = await createImageBitmap( image, { imageOrientation: 'flipY', premultiplyAlpha: 'none', colorSpaceConversion: 'none' } );
		image.close();

	} else texture.flipY = true;

	texture.mapping = EquirectangularReflectionMapping;
	texture.needsUpdate = true;
	return texture;

}

/** The face size a cube made from an equirectangular image of `height` texels gets: a power of two near height / 2. */
export function equirectFaceSize( height: number ): number {

	return 2 ** Math.max( 4, Math.round( Math.log2( Math.max( 1, height / 2 ) ) ) );

}
