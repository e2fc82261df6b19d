import type { Box3, Material, Matrix4, Object3D, Texture, Vector3 } from 'three';
import { reasonOf } from '../errors.js';
import type { ProgressiveCaptureOptions } from '../probe/probeOptions.js';
import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';
import type { GLTFProbeDescription } from './probeExtras.js';
import { bindableMaterials, equirectFaceSize, readGLTFProbes, uprightEquirect, type GLTFParserLike } from './reflectionProbes.js';

/** What the plugins put at `gltf.userData.localCubemaps` (either entry's probes and group). */
export interface GLTFLocalCubemaps<Probe, Group, Renderer> {
	/** Every probe of the file, in scene order. */
	probes: Probe[];
	/** The probe a node of the file made (`probeOf( gltf.scene.getObjectByName( 'Kitchen' ) )`), or null. */
	probeOf( object: Object3D ): Probe | null;
	/** The probes blended, when the file has two or more (and the plugin's `group` is not false), else null. */
	group: Group | null;
	/** What to bind: the group, the one probe, or null for a file without probes. */
	source: Probe | Group | null;
	/** The probes whose cube is still to be baked (those of the extras convention without an embedded bake): `capture()` bakes them. */
	uncaptured: Probe[];
	/** The scene's MX_reflection_probes environment as a cube (the group's fallback), or null. */
	environment: Texture | null;
	/** Bakes the uncaptured probes from `scene` (by the group's capture() when they are the whole group). */
	capture( renderer: Renderer, scene: Object3D ): void;
	/** capture() spread over the page's tasks (each probe's or the group's captureAsync()), `onProgress` over them all. */
	captureAsync( renderer: Renderer, scene: Object3D, options?: ProgressiveCaptureOptions ): Promise<void>;
	/** Frees the probes, the group, the environment. */
	dispose(): void;
}

/** The probe options the file gives, as both entries' LocalCubemap take them. */
export interface GLTFProbeOptions<Target> {
	position: Vector3; box: Box3; boxMatrix: Matrix4; influence?: Box3; blendDistance: number; priority: number;
	resolution?: number; near?: number; far?: number; texture?: Target;
}

interface Capturing<Renderer> {
	capture( renderer: Renderer, scene: Object3D ): unknown;
	captureAsync( renderer: Renderer, scene: Object3D, options?: ProgressiveCaptureOptions ): Promise<unknown>;
	dispose(): void;
}
interface CapturingProbe<Renderer> extends Capturing<Renderer> { distanceRoughness: number }
interface CubeTarget { texture: Texture; dispose(): void }

/** What a front-end gives: its probe, group and cube render target classes. */
export interface GLTFProbeClasses<Probe extends CapturingProbe<Renderer>, Group extends Capturing<Renderer>, Target extends CubeTarget,
	Renderer> {
	where: string;
	renderer: Renderer | undefined;
	/** Overrides every extras probe's resolution (the bake command's --resolution), or undefined. */
	resolution?: number;
	makeProbe( options: GLTFProbeOptions<Target> ): Probe;
	makeGroup( probes: Probe[], fallback: Texture | null ): Group;
	/** A cube render target of `size`² filled from the equirectangular texture. */
	fromEquirect( renderer: Renderer, equirect: Texture, size: number ): Target;
	/**
	 * The probe of a node's embedded bake (EXT_local_cubemap_bake, see loadEmbeddedBake), or null when the
	 * node has none; absent where the entry cannot load one (those probes are captured).
	 */
	loadBaked?( parser: LoaderParser, probe: GLTFProbeDescription ): Promise<Probe | null>;
}

/** Checks a plugin's options (both entries' plugins take the same keys): refused before any file is read. */
export function checkGLTFPluginOptions( where: string, options: unknown ): void {

	if ( ! options || typeof options !== 'object' ) fail( where, `options must be an object { renderer, resolution, group, groupOptions }, got ${describeValue( options )}` );
	assertKnownKeys( where, 'options', options as object, [ 'renderer', 'resolution', 'group', 'groupOptions' ] );
	const resolution = ( options as { resolution?: unknown } ).resolution;
	if ( resolution !== undefined && ! ( Number.isInteger( resolution ) && ( resolution as number ) >= 1 ) ) {

		fail( where, `options.resolution must be a positive integer (a face size), got ${describeValue( resolution )}` );

	}

}

export interface LoaderParser extends GLTFParserLike { getDependency( type: string, index: number ): Promise<unknown> }

/** Reads the probes of a loaded file and makes them (see the plugins); frees what it made if anything fails. */
export async function makeGLTFLocalCubemaps<Probe extends CapturingProbe<Renderer>, Group extends Capturing<Renderer>,
	Target extends CubeTarget,
	Renderer>(
	parser: LoaderParser, scene: Object3D, classes: GLTFProbeClasses<Probe, Group, Target, Renderer>, grouped: boolean,
): Promise<GLTFLocalCubemaps<Probe, Group, Renderer>> {

	const { where } = classes;
	const found = readGLTFProbes( parser, scene, ( parser.json as { scene?: number } ).scene ?? 0 );
	const baked = new Set<number>();
	const loadBaked = async ( i: number ): Promise<Probe | null> => {

		const description = found.probes[ i ];
		const probe = description.equirectTexture === null ? await classes.loadBaked?.( parser, description ) ?? null : null;
		if ( probe ) baked.add( i );
		return probe;

	};

	const made: Array<{ dispose(): void }> = [];
	const targets: Array<{ dispose(): void }> = [];
	const cubeOf = async ( textureIndex: number ) => {

		const renderer = classes.renderer;
		if ( ! renderer ) fail( where, 'the file has MX_reflection_probes: give the plugin the renderer ( { renderer } ) to turn their images into cubes' );
		const equirect = await uprightEquirect( await parser.getDependency( 'texture', textureIndex ) as Texture );
		const target = classes.fromEquirect( renderer, equirect, equirectFaceSize( ( equirect.image as { height: number } ).height ) );
		equirect.dispose();
		targets.push( target );
		return target;

	};

	try {

		const environment = found.environmentTexture === null ? null : ( await cubeOf( found.environmentTexture ) ).texture;
		const probes: Probe[] = [];
		for ( const [ i, description ] of found.probes.entries() ) {

			const loaded = await loadBaked( i );
			if ( loaded ) {

				made.push( loaded );
				probes.push( loaded );
				continue;

			}

			const texture = description.equirectTexture === null ? undefined : await cubeOf( description.equirectTexture );
			const { position, box, boxMatrix, influence, blendDistance, priority, near, far } = description;
			const resolution = texture ? undefined : classes.resolution ?? description.resolution;
			let probe: Probe;
			try {

				probe = classes.makeProbe( { position, box, boxMatrix, influence: influence ?? undefined, blendDistance, priority, resolution,
					near, far, texture } );

			} catch ( error ) {

				fail( `${where} node "${description.name}"`, reasonOf( error ) );

			}

			made.push( probe );
			probe.distanceRoughness = description.distanceRoughness;
			probes.push( probe );

		}

		const group = probes.length > 1 && grouped ? classes.makeGroup( probes, environment ) : null;
		const uncaptured = probes.filter( ( _, i ) => found.probes[ i ].equirectTexture === null && ! baked.has( i ) );
		const objects = found.probes.map( ( description ) => description.object );
		return {
			probes, group, source: group ?? probes[ 0 ] ?? null, uncaptured, environment,
			probeOf: ( object ) => probes[ objects.indexOf( object ) ] ?? null,
			capture( renderer, from ) {

				if ( group && uncaptured.length === probes.length ) group.capture( renderer, from );
				else for ( const probe of uncaptured ) probe.capture( renderer, from );

			},
			async captureAsync( renderer, from, options = {} ) {

				if ( group && uncaptured.length === probes.length ) {

					await group.captureAsync( renderer, from, options );
					return;

				}

				const { onProgress, ...rest } = options;
				for ( const [ i, probe ] of uncaptured.entries() ) {

					await probe.captureAsync( renderer, from, { ...rest,
						onProgress: ( fraction, step ) => onProgress?.( ( i + fraction ) / uncaptured.length, step ) } );

				}

			},
			dispose() {

				if ( group ) group.dispose();
				else for ( const probe of probes ) probe.dispose();
				for ( const target of targets ) target.dispose(); // the MX cubes: given to the probes, not theirs

			},
		};

	} catch ( error ) {

		for ( const m of [ ...made, ...targets ] ) m.dispose();
		throw error;

	}

}

/** The materials `applyGLTFLocalCubemaps` binds, after checking its arguments. */
export function gltfBindTargets<Source>( where: string, root: Object3D, localCubemaps: { probes?: unknown; source?: Source | null },
	filter?: ( material: Material, mesh: Object3D ) => boolean ): { source: Source | null; materials: Material[] } {

	if ( ! root || ( root as { isObject3D?: boolean } ).isObject3D !== true ) fail( where, `root must be an Object3D (gltf.scene), got ${describeValue( root )}` );
	if ( ! localCubemaps || ! Array.isArray( localCubemaps.probes ) ) {

		fail( where, `needs gltf.userData.localCubemaps (load the file with LocalCubemapGLTFPlugin), got ${describeValue( localCubemaps )}` );

	}

	if ( filter !== undefined && typeof filter !== 'function' ) fail( where, `filter must be a function ( material, mesh ) => boolean, got ${describeValue( filter )}` );
	const source = localCubemaps.source ?? null;
	return { source, materials: source ? bindableMaterials( root, filter ) : [] };

}
