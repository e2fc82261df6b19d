import {
	Color, Matrix4, ShaderMaterial, UniformsUtils, Vector3,
	type ColorRepresentation, type CubeTexture, type IUniform, type Object3D, type Texture, type WebGLRenderer,
} from 'three';
import type { LocalCubemap } from '../probe/LocalCubemap.js';
import type { LocalCubemapGroup } from '../probe/LocalCubemapGroup.js';
import { GroupSlots } from '../../core/probe/groupSlots.js';
import { describeValue, fail } from '../../core/utils/validation.js';
import { createSolidCubeTexture } from '../../core/utils/solidCubeTexture.js';
import { cubeFlipX } from '../../core/utils/cubeFlipX.js';
import { registerStereoReflectorChunks } from '../shaders/registry.js';
import { STEREO_REFLECTOR_SHADER } from '../shaders/programs.js';

/** How the reflection and `color` combine: `overlay` as three's Reflector does, or `multiply` (a tint). */
import type { StereoReflectorBlend } from '../../core/xr/reflectorOptions.js';
export type { StereoReflectorBlend };

/**
 * A shader in three's Reflector contract (`Reflector.ReflectorShader` is one): uniforms `color`,
 * `tDiffuse` and `textureMatrix` (mirror-local position → projective texture coordinates).
 */
export interface ReflectorShader {
	name?: string;
	uniforms: Record<string, IUniform>;
	vertexShader: string;
	fragmentShader: string;
}

export interface StereoReflectorMaterialParameters {
	/** Blended with the reflection. Default 0x7F7F7F (three's Reflector's). */
	color?: ColorRepresentation;
	/** Default `overlay` (three's Reflector's). */
	blend?: StereoReflectorBlend;
	/** A shader of your own in three's Reflector contract instead of the built-in one. */
	shader?: ReflectorShader;
}

/** The uniforms of the built-in shader; a custom `shader` has at least the first three. */
export interface StereoReflectorUniforms {
	[ name: string ]: IUniform;
	/** Blended with the reflection (three's Reflector's `color`). */
	color: IUniform<Color>;
	/** The reflection texture of the eye being drawn (three's Reflector's `tDiffuse`). */
	tDiffuse: IUniform<Texture | null>;
	/** Mirror-local position → projective coordinates into `tDiffuse` (three's Reflector's `textureMatrix`). */
	textureMatrix: IUniform<Matrix4>;
}

const WHERE = 'StereoReflectorMaterial';
const CONTRACT = [ 'color', 'tDiffuse', 'textureMatrix' ] as const;
const BLENDS: readonly StereoReflectorBlend[] = [ 'overlay', 'multiply' ];

function assertShader( shader: unknown ): asserts shader is ReflectorShader {

	const s = shader as Partial<ReflectorShader> | null;
	if ( s === null || typeof s !== 'object' ) fail( WHERE, `shader must be an object like three's Reflector.ReflectorShader, got ${describeValue( shader )}` );
	if ( typeof s.vertexShader !== 'string' || typeof s.fragmentShader !== 'string' ) fail( WHERE, 'shader needs vertexShader and fragmentShader strings (three\'s Reflector contract)' );
	if ( s.uniforms === null || typeof s.uniforms !== 'object' ) fail( WHERE, `shader.uniforms must be an object, got ${describeValue( s.uniforms )}` );
	for ( const name of CONTRACT ) {

		if ( ! ( name in s.uniforms ) ) fail( WHERE, `shader.uniforms lacks "${name}": a Reflector shader declares color, tDiffuse and textureMatrix (see three's Reflector.ReflectorShader)` );

	}

}

/**
 * The material of a StereoReflector: the eye's planar reflection, blended with `color` (overlay,
 * as three's Reflector, or multiply), over a probe's corrected cubemap in combined mode. Also runs
 * a shader of your own in three's Reflector contract (`color`, `tDiffuse`, `textureMatrix`): the
 * mirror sets `tDiffuse` and `textureMatrix` per eye before each draw either way.
 */
export class StereoReflectorMaterial extends ShaderMaterial {

	readonly isStereoReflectorMaterial = true;
	declare uniforms: StereoReflectorUniforms;

	/** false when running a shader of your own: blend and combined mode are then yours, not the material's. */
	builtIn: boolean;

	private probePlaceholder: CubeTexture | null = null;
	/** Combined mode with a group: the probes this mirror blends (selected from the objects drawn with this material). */
	private slots: GroupSlots | null = null;

	constructor( parameters: StereoReflectorMaterialParameters = {} ) {

		const { shader } = parameters;
		if ( shader !== undefined ) assertShader( shader );

		registerStereoReflectorChunks();

		super( shader ? {
			name: shader.name ?? 'unspecified',
			uniforms: UniformsUtils.clone( shader.uniforms ),
			vertexShader: shader.vertexShader,
			fragmentShader: shader.fragmentShader,
		} : {
			name: 'StereoReflector',
			defines: { USE_STEREO_REFLECTOR: '' },
			uniforms: {
				color: { value: null },
				tDiffuse: { value: null },
				textureMatrix: { value: null },
				reflectorProbeMap: { value: null },
				reflectorProbeFlip: { value: 1 },
				reflectorNormal: { value: new Vector3( 0, 0, 1 ) },
				localCubemap: { value: null },
			},
			...STEREO_REFLECTOR_SHADER,
		} );

		this.builtIn = shader === undefined;
		const uniforms = this.uniforms;
		uniforms.color.value = new Color( parameters.color ?? 0x7F7F7F );
		uniforms.tDiffuse.value = null;
		uniforms.textureMatrix.value = new Matrix4();

		if ( parameters.blend !== undefined ) this.blend = parameters.blend;

	}

	/** Blended with the reflection: `material.uniforms.color.value`. */
	get color(): Color {

		return this.uniforms.color.value;

	}

	/** The reflection texture of the eye being drawn (set by the mirror before each draw). */
	get map(): Texture | null {

		return this.uniforms.tDiffuse.value;

	}

	/** Mirror-local position → projective coordinates into `map`, for the eye being drawn. */
	get textureMatrix(): Matrix4 {

		return this.uniforms.textureMatrix.value;

	}

	/** `overlay` (three's Reflector's blend) or `multiply`; changing it recompiles once. */
	get blend(): StereoReflectorBlend {

		return this.defines.STEREO_REFLECTOR_MULTIPLY === undefined ? 'overlay' : 'multiply';

	}

	set blend( blend: StereoReflectorBlend ) {

		if ( ! BLENDS.includes( blend ) ) fail( WHERE, `blend must be 'overlay' or 'multiply', got ${describeValue( blend )}` );
		if ( ! this.builtIn ) fail( WHERE, 'blend is the business of your own shader: blend `color` in its fragment shader' );
		if ( blend === this.blend ) return;
		if ( blend === 'multiply' ) this.defines.STEREO_REFLECTOR_MULTIPLY = '';
		else delete this.defines.STEREO_REFLECTOR_MULTIPLY;
		this.needsUpdate = true;

	}

	/** Whether combined mode is compiled in (a probe's cubemap under the planar pass). */
	get combined(): boolean {

		return this.defines.STEREO_REFLECTOR_PROBE !== undefined;

	}

	/**
	 * Combined mode with `probe`'s cubemap, or with a group's cubemaps blended per pixel (as a
	 * material bound to the group blends them), or off (null). Recompiles once when the mode changes.
	 */
	setProbe( probe: LocalCubemap | LocalCubemapGroup | null ): void {

		if ( probe !== null && ! this.builtIn ) fail( WHERE, 'combined mode (probe) needs the built-in shader: leave out `shader`, or sample the probe in your own' );
		const group = probe && ( probe as LocalCubemapGroup ).isLocalCubemapGroup === true ? probe as LocalCubemapGroup : null;
		if ( group && group.probes.length === 0 ) fail( WHERE, 'the LocalCubemapGroup has no probes' );
		const wasKey = this.modeKey();
		const defines = this.defines;
		this.slots = group ? new GroupSlots( group, this, false ) : null;
		delete defines.LOCAL_CUBEMAP_GROUP;
		delete defines.LOCAL_CUBEMAP_REFLECTION;
		if ( probe ) {

			if ( this.slots ) {

				const slots = this.slots;
				defines.LOCAL_CUBEMAP_GROUP = String( slots.size );
				defines.LOCAL_CUBEMAP_REFLECTION = '';
				// The slot arrays are the slots' own for their whole life, refreshed in place.
				Object.assign( this.uniforms, {
					localCubemap: slots.group.probes[ 0 ].uniform,
					localCubemaps: { value: slots.projections },
					localCubemapInfluences: { value: slots.influences },
					localCubemapGroupCount: { get value() {

						return slots.count;

					} },
					localCubemapGroupMaps: { value: slots.maps },
					localCubemapGroupFlipX: { value: slots.flips },
				} );

			} else {

				this.uniforms.localCubemap = ( probe as LocalCubemap ).uniform; // shared: probe.update() moves the box without a recompile

			}

			defines.USE_LOCAL_CUBEMAP = '';
			defines.STEREO_REFLECTOR_PROBE = '';

		} else {

			if ( this.builtIn ) this.uniforms.localCubemap = { value: null };
			delete defines.USE_LOCAL_CUBEMAP;
			delete defines.STEREO_REFLECTOR_PROBE;

		}

		if ( wasKey !== this.modeKey() ) this.needsUpdate = true;

	}

	/** What the program depends on: off, one probe, or a group of so many slots. */
	private modeKey(): string {

		return `${this.defines.STEREO_REFLECTOR_PROBE !== undefined}:${this.defines.LOCAL_CUBEMAP_GROUP ?? ''}`;

	}

	/**
	 * Per draw in combined mode: the probe's cubemap (a black stand-in while it is the target being
	 * drawn into, a capture: sampling it would be a feedback loop), its x flip, the mirror's normal.
	 */
	updateProbe( renderer: WebGLRenderer, probe: LocalCubemap | LocalCubemapGroup, normal: Vector3, scene: Object3D ): void {

		const uniforms = this.uniforms;
		if ( this.slots ) {

			// A group: its slots select and fill (a stand-in for a cubemap being captured into).
			this.slots.beforeRender( renderer, scene );
			( uniforms.reflectorNormal.value as Vector3 ).copy( normal );
			return;

		}

		probe = probe as LocalCubemap;
		const target = renderer.getRenderTarget();
		const capturing = target !== null && target.texture === probe.texture;
		uniforms.reflectorProbeMap.value = capturing ? ( this.probePlaceholder ??= createSolidCubeTexture( 255 ) ) : probe.texture;
		uniforms.reflectorProbeFlip.value = cubeFlipX( probe.texture );
		( uniforms.reflectorNormal.value as Vector3 ).copy( normal );

	}

	override copy( source: StereoReflectorMaterial ): this {

		super.copy( source );
		this.builtIn = source.builtIn;
		return this;

	}

	override dispose(): void {

		this.probePlaceholder?.dispose();
		this.probePlaceholder = null;
		super.dispose();

	}

}
