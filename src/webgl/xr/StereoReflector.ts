import {
	Box3, Mesh, Plane, PlaneGeometry, Sphere,
	type BufferGeometry, type Camera, type Color, type Layers, type Vector4, type Object3D, type Scene, type Texture,
	type WebGLRenderer, type WebGLRenderTarget, type Matrix4,
} from 'three';
import type { LocalCubemap } from '../probe/LocalCubemap.js';
import type { LocalCubemapGroup } from '../probe/LocalCubemapGroup.js';
import { describeValue, fail } from '../../core/utils/validation.js';
import { createRendererState, restoreRendererState, saveRendererState } from '../utils/rendererState.js';
import { eyeSeesMirror, mirrorCamera } from '../../core/math/mirrorCamera.js';
import { getEyeCamerasGeneration, getEyeIndex } from '../../core/xr/eyeCameras.js';
import { onEyeCameras } from './eyeCameras.js';
import { EyeReflections, type EyeReflection } from './eyeReflections.js';
import { StereoReflectorMaterial, type ReflectorShader } from './StereoReflectorMaterial.js';
import {
	REFLECTOR_OPTION_KEYS, resolveReflectorOptions, type ReflectorEntry, type ReflectorOptions,
} from '../../core/xr/reflectorOptions.js';
import { SceneHookJoin } from '../../core/xr/sceneHook.js';
import { ReflectorProbe } from '../../core/xr/reflectorProbe.js';
import { takeEyeRange, updateMirrorBounds, type MirrorBounds } from '../../core/xr/mirrorPose.js';

/**
 * The options of three's `Reflector` (same names, meanings and defaults), and the stereo ones.
 * `new StereoReflector( geometry, options )` takes what `new Reflector( geometry, options )` takes.
 */
export interface StereoReflectorOptions extends ReflectorOptions {
	/** MSAA samples of the reflection textures. Default 4 (three's); 0 turns MSAA off. */
	multisample?: number;
	/** The package's earlier name of `multisample`. */
	samples?: number;
	/**
	 * A shader in three's Reflector contract (a `ReflectorShader`: uniforms `color`, `tDiffuse`,
	 * `textureMatrix`), e.g. `Reflector.ReflectorShader`. Typed `object` as in three's `ReflectorOptions`.
	 */
	shader?: ReflectorShader | object;
	/**
	 * Combined mode: static surroundings from this probe's parallax-corrected cubemap (or a group's
	 * cubemaps, blended per pixel as for a material bound to the group), the planar pass over them.
	 */
	probe?: LocalCubemap | LocalCubemapGroup | null;
}

/** What the last render of the scene did. */
export interface StereoReflectorInfo {
	/** Reflection passes rendered (one per eye that sees the mirror). */
	passes: number;
	/** Eyes that did not see the mirror's front, so got no pass. */
	skipped: number;
	/** Passes rendered inside a draw because the per-eye hook had not run for that camera (first frame, mirror in a mirror). */
	nested: number;
}

const WHERE = 'StereoReflector';
/** The shared options, with this entry's `samples` and `shader` after `multisample` (the order the messages list them in). */
const KEYS = REFLECTOR_OPTION_KEYS.flatMap( ( key ) => key === 'multisample' ? [ key, 'samples', 'shader' ] : [ key ] );
/** MSAA samples as three's Reflector's. */
const ENTRY: ReflectorEntry = { where: WHERE, keys: KEYS, multisample: 4 };

/**
 * A planar mirror (ice, water, a mirror on a wall) that reflects per eye in WebXR, and takes three's
 * `Reflector`'s options: `new StereoReflector( geometry, options )` is a drop-in for
 * `new Reflector( geometry, options )`.
 *
 * The geometry lies in its local z = 0 plane and reflects towards +z (like PlaneGeometry). Before
 * every render of the scene it is in, from the per-eye hook (onEyeCameras), it renders one
 * mirrored camera per eye into that eye's own texture — all before the main pass, which then
 * draws both eyes without a framebuffer switch — and each eye's draw samples its own texture.
 * Eyes that do not see its front get no pass.
 */
export class StereoReflector extends Mesh<BufferGeometry, StereoReflectorMaterial> {

	readonly isStereoReflector = true;

	/** Offset of the oblique near plane from the mirror. */
	clipBias: number;
	/** What the passes render; null: each eye's own layers. */
	reflectionLayers: Layers | null;
	readonly info: StereoReflectorInfo = { passes: 0, skipped: 0, nested: 0 };

	private readonly reflections: EyeReflections;
	private readonly ownsGeometry: boolean;
	/** The scene render `info` describes. */
	private infoGeneration = - 1;
	private readonly sceneHook: SceneHookJoin;
	/** Combined mode's probe or group: a disposed one turns combined mode off, with a warning. */
	private readonly followedProbe = new ReflectorProbe<LocalCubemap | LocalCubemapGroup>(
		WHERE, ( probe ) => ( probe as LocalCubemapGroup ).isLocalCubemapGroup === true, () => {

			this.probe = null;

		},
	);
	private readonly savedState = createRendererState();
	/** The mirror's plane and bounds, updated before each frame's passes. */
	private readonly bounds: MirrorBounds = { plane: new Plane(), sphere: new Sphere(), box: new Box3() };
	private readonly prepare = ( renderer: WebGLRenderer, scene: Scene, eyes: readonly Camera[] ) => this.renderEyes( renderer, scene, eyes );
	constructor( geometry?: BufferGeometry, options: StereoReflectorOptions = {} ) {

		const resolved = resolveReflectorOptions( ENTRY, geometry, options );
		const { fixedSize, resolutionScale, samples, color, blend } = resolved;
		const { shader } = options;
		if ( shader !== undefined && blend !== undefined ) {

			fail( WHERE, 'with a shader of your own, give color and blend it in the shader: tint and blend need the built-in one' );

		}

		if ( shader !== undefined && options.probe ) {

			fail( WHERE, 'combined mode (probe) needs the built-in shader: leave out shader, or sample the probe in your own' );

		}

		const material = new StereoReflectorMaterial( { color, blend, shader: shader as ReflectorShader | undefined } );
		super( geometry ?? new PlaneGeometry( 1, 1 ), material );
		( this as { type: string } ).type = 'StereoReflector';
		this.ownsGeometry = geometry === undefined;
		this.reflections = new EyeReflections( { fixed: fixedSize, scale: resolutionScale, samples } );
		this.clipBias = resolved.clipBias;
		this.reflectionLayers = resolved.layers;
		this.probe = options.probe ?? null;
		this.sceneHook = new SceneHookJoin( this, ( scene ) => onEyeCameras( scene, this.prepare ) );

	}

	/** The colour the reflection is blended with (`material.uniforms.color.value`); in multiply mode, the tint. */
	get color(): Color {

		return this.material.color;

	}

	/** The same `Color` as `color`: the package's earlier name, from when the reflection was only multiplied. */
	get tint(): Color {

		return this.material.color;

	}

	/** Combined mode's probe or group, or null for a plain mirror. Setting it recompiles once. */
	get probe(): LocalCubemap | LocalCubemapGroup | null {

		return this.followedProbe.current;

	}

	set probe( probe: LocalCubemap | LocalCubemapGroup | null ) {

		const kind = probe as { isLocalCubemap?: boolean; isLocalCubemapGroup?: boolean } | null;
		const known = !! kind && ( kind.isLocalCubemap === true || kind.isLocalCubemapGroup === true );
		if ( probe !== null && ! known ) {

			fail( WHERE, `probe must be a LocalCubemap, a LocalCubemapGroup or null, got ${describeValue( probe )}` );

		}

		this.material.setProbe( probe );
		this.followedProbe.follow( probe );

	}

	/**
	 * As three's Reflector's: the render target the mirror samples — the one of the eye being drawn
	 * (during its draw), else of the eye drawn last; eye 0's before the first draw.
	 */
	getRenderTarget(): WebGLRenderTarget {

		return ( this.reflections.current ?? this.reflections.eye( 0, null ) ).target;

	}

	/** The reflection texture of eye `index` (0 left or the only camera, 1 right), or null before its first pass. */
	getEyeTexture( index: number ): Texture | null {

		return this.reflections.peek( index )?.target.texture ?? null;

	}

	/** World position → projective coordinates into eye `index`'s texture, or null before its first pass. */
	getEyeTextureMatrix( index: number ): Matrix4 | null {

		return this.reflections.peek( index )?.matrices.textureMatrix ?? null;

	}

	/** Per eye: picks that eye's texture for this draw; renders one first when the hook has not. */
	override onBeforeRender( renderer: WebGLRenderer, scene: Object3D, camera: Camera ): void {

		let reflection: EyeReflection | undefined;
		const index = scene === this.sceneHook.scene ? getEyeIndex( scene, renderer, camera ) : - 1;
		if ( index >= 0 ) {

			reflection = this.reflections.peek( index );

		} else {

			// No pass was made for this camera before the draw (another mirror's pass, a render of a
			// non-Scene root, a scene the mirror moved into as part of a group): make one now, the way
			// three's Reflector does, and join that scene's hook for the next frames.
			this.sceneHook.drawnIn( scene );
			reflection = this.reflections.fallback( camera );
			updateMirrorBounds( this.geometry, this.matrixWorld, this.bounds );
			if ( this.eyeMaySee( camera ) && eyeSeesMirror( camera, this.bounds.plane, this.bounds.sphere, this.bounds.box ) ) {

				this.renderPass( renderer, scene, camera, reflection );
				this.countFor( scene ).nested ++;
				// Back to the eye's viewport: restoring the render target reset it to the whole target.
				const viewport = ( camera as { viewport?: Vector4 } ).viewport;
				if ( viewport !== undefined ) renderer.state.viewport( viewport );

			}

		}

		const material = this.material;
		if ( reflection ) {

			this.reflections.current = reflection;
			material.uniforms.tDiffuse.value = reflection.target.texture;
			// Reflector's contract: from the mirror's local position (its vertex shader has no modelMatrix).
			material.textureMatrix.multiplyMatrices( reflection.matrices.textureMatrix, this.matrixWorld );

		}

		if ( this.followedProbe.current ) material.updateProbe( renderer, this.followedProbe.current, this.bounds.plane.normal, scene );

		// Same material in both eyes: make three upload the uniforms for each eye's draw.
		material.uniformsNeedUpdate = true;

	}

	/** Frees the reflection textures, the material, the default geometry, and leaves the scene's hook. */
	dispose(): void {

		this.sceneHook.release();
		this.followedProbe.follow( null );
		this.reflections.dispose();
		this.material.dispose();
		if ( this.ownsGeometry ) this.geometry.dispose();

	}

	/** The per-eye hook: one pass per eye that sees the mirror, before the main pass. */
	private renderEyes( renderer: WebGLRenderer, scene: Scene, eyes: readonly Camera[] ): void {

		this.countFor( scene );
		this.reflections.begin( eyes.length );

		if ( ! this.sceneHook.shownIn( scene ) ) return;
		updateMirrorBounds( this.geometry, this.matrixWorld, this.bounds );

		for ( let i = 0; i < eyes.length; i ++ ) {

			const eye = eyes[ i ];
			if ( ! this.eyeMaySee( eye ) || ! eyeSeesMirror( eye, this.bounds.plane, this.bounds.sphere, this.bounds.box ) ) {

				this.info.skipped ++;
				continue;

			}

			this.renderPass( renderer, scene, eye, this.reflections.eye( i, eye ) );
			this.info.passes ++;

		}

	}

	/** `info`, reset when a new render of the scene began (passes nested in other mirrors' passes count in the same render). */
	private countFor( scene: Object3D ): StereoReflectorInfo {

		const generation = getEyeCamerasGeneration( scene );
		if ( generation !== this.infoGeneration ) {

			this.infoGeneration = generation;
			this.info.passes = this.info.skipped = this.info.nested = 0;

		}

		return this.info;

	}

	/** three draws the mirror for this eye at all. */
	private eyeMaySee( eye: Camera ): boolean {

		return this.layers.test( eye.layers );

	}

	/** Renders the mirror image for `eye` into `reflection`, and leaves the renderer as it found it. */
	private renderPass( renderer: WebGLRenderer, scene: Object3D, eye: Camera, reflection: EyeReflection ): void {

		const { camera, target } = reflection;
		mirrorCamera( eye, this.bounds.plane, this.clipBias, reflection.matrices );
		camera.matrixWorld.decompose( camera.position, camera.quaternion, camera.scale );
		takeEyeRange( camera, eye, this.reflectionLayers );

		this.reflections.resize( renderer, eye, reflection );

		const state = saveRendererState( renderer, this.savedState );
		const combined = this.followedProbe.current !== null;
		const sceneWithBackground = scene as Partial<Scene>;
		const background = sceneWithBackground.background;

		// The frame's render() has just updated every matrix: the passes need not walk the scene again.
		const matrixAutoUpdate = scene.matrixWorldAutoUpdate;
		scene.matrixWorldAutoUpdate = false;
		this.visible = false; // not in its own reflection
		renderer.xr.enabled = false; // the reflection camera as it is, not the headset's
		renderer.shadowMap.autoUpdate = false; // the shadow maps of the frame are the main pass's

		try {

			if ( combined ) {

				// Only the dynamic layer, over alpha 0: where it is 0 the probe shows through.
				if ( background !== undefined ) sceneWithBackground.background = null;
				renderer.setClearColor( 0x000000, 0 );

			}

			renderer.setRenderTarget( target );
			renderer.state.buffers.depth.setMask( true ); // a depth mask left off would keep the clear from clearing depth
			if ( renderer.autoClear === false ) renderer.clear();
			renderer.render( scene, camera );

		} finally {

			if ( combined && background !== undefined ) sceneWithBackground.background = background;
			restoreRendererState( renderer, state );
			scene.matrixWorldAutoUpdate = matrixAutoUpdate;
			this.visible = true;

		}

	}

}
