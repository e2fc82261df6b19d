import {
	Box3, Layers, Matrix3, Mesh, Plane, PlaneGeometry, Sphere, Vector2, Vector3,
	type BufferGeometry, type Camera, type ColorRepresentation, type Color, type Vector4, type Object3D, type Scene, type Texture,
	type WebGLRenderer, type WebGLRenderTarget, type Matrix4,
} from 'three';
import type { LocalCubemap } from '../probe/LocalCubemap.js';
import type { LocalCubemapGroup } from '../probe/LocalCubemapGroup.js';
import { assertKnownKeys, describeValue, fail } from '../../core/utils/validation.js';
import { createRendererState, restoreRendererState, saveRendererState } from '../utils/rendererState.js';
import { eyeSeesMirror, mirrorCamera } from '../../core/math/mirrorCamera.js';
import { getEyeCamerasGeneration, getEyeIndex } from '../../core/xr/eyeCameras.js';
import { onEyeCameras } from './eyeCameras.js';
import { EyeReflections, type EyeReflection } from './eyeReflections.js';
import { StereoReflectorMaterial, type ReflectorShader, type StereoReflectorBlend } from './StereoReflectorMaterial.js';
import type { ReflectorOptions } from '../../core/xr/reflectorOptions.js';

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
const KNOWN_OPTIONS = [ 'color', 'tint', 'blend', 'textureWidth', 'textureHeight', 'resolutionScale', 'clipBias', 'multisample', 'samples', 'shader', 'layers', 'probe' ] as const;
/** three's Reflector's texture size when none is given. */
const DEFAULT_TEXTURE_SIZE = 512;
/** three's Reflector's MSAA samples when none are given. */
const DEFAULT_MULTISAMPLE = 4;

const _normalMatrix = new Matrix3();
const _normal = new Vector3();
const _point = new Vector3();

/** A texture side: a positive number, floored (WebGL truncates three's fractional sizes the same way). */
function textureSide( name: string, value: unknown ): number {

	if ( typeof value !== 'number' || ! Number.isFinite( value ) || Math.floor( value ) < 1 ) fail( WHERE, `${name} must be a number of pixels, at least 1, got ${describeValue( value )}` );
	return Math.floor( value );

}

function textureSize( options: StereoReflectorOptions ): { fixed: Vector2 | null; scale: number } {

	const { textureWidth, textureHeight, resolutionScale } = options;
	const fixed = textureWidth !== undefined || textureHeight !== undefined;
	if ( resolutionScale !== undefined ) {

		if ( fixed ) fail( WHERE, 'give resolutionScale or textureWidth/textureHeight, not both' );
		if ( typeof resolutionScale !== 'number' || ! ( resolutionScale > 0 ) || ! Number.isFinite( resolutionScale ) ) fail( WHERE, `resolutionScale must be a positive number, got ${describeValue( resolutionScale )}` );
		return { fixed: null, scale: resolutionScale };

	}

	// As three's Reflector: a side not given is 512.
	return { fixed: new Vector2( textureSide( 'textureWidth', textureWidth ?? DEFAULT_TEXTURE_SIZE ), textureSide( 'textureHeight', textureHeight ?? DEFAULT_TEXTURE_SIZE ) ), scale: 1 };

}

function multisample( options: StereoReflectorOptions ): number {

	const { multisample: value, samples } = options;
	if ( value !== undefined && samples !== undefined && value !== samples ) fail( WHERE, `multisample (${describeValue( value )}) and its alias samples (${describeValue( samples )}) disagree: give one` );
	const chosen = value ?? samples ?? DEFAULT_MULTISAMPLE;
	if ( typeof chosen !== 'number' || ! Number.isInteger( chosen ) || chosen < 0 ) fail( WHERE, `${value !== undefined ? 'multisample' : 'samples'} must be a non-negative integer, got ${describeValue( chosen )}` );
	return chosen;

}

/** The material's colour and blend from `color`, `tint` and `blend`. */
function colorAndBlend( options: StereoReflectorOptions ): { color: ColorRepresentation | undefined; blend: StereoReflectorBlend | undefined } {

	const { color, tint, blend } = options;
	if ( tint === undefined ) return { color, blend };
	if ( color !== undefined ) fail( WHERE, 'give color (blended by overlay, as three\'s Reflector) or tint (multiplied), not both' );
	if ( blend !== undefined && blend !== 'multiply' ) fail( WHERE, `tint multiplies the reflection; with blend '${String( blend )}' give color instead` );
	return { color: tint, blend: 'multiply' };

}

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
	private hookedScene: Scene | null = null;
	private removeHook: ( () => void ) | null = null;
	/** The top of the mirror's tree while that is not a scene: its `added` event says when it joins one. */
	private watchedRoot: Object3D | null = null;
	private currentProbe: LocalCubemap | LocalCubemapGroup | null = null;
	private readonly savedState = createRendererState();
	private readonly plane = new Plane();
	private readonly sphere = new Sphere();
	private readonly box = new Box3();
	private readonly prepare = ( renderer: WebGLRenderer, scene: Scene, eyes: readonly Camera[] ) => this.renderEyes( renderer, scene, eyes );
	private readonly followScene = () => this.joinSceneHook();
	/** Combined mode must not sample freed cubemaps: a disposed probe or group turns it off, with a warning. */
	private readonly onProbeDispose = () => {

		const probe = this.currentProbe!;
		console.warn( `three-local-cubemap: ${WHERE}: its ${( probe as LocalCubemapGroup ).isLocalCubemapGroup === true ? 'group' : 'probe'} was disposed while the mirror used it; combined mode is off (probe = null), the mirror reflects the planar pass alone` );
		this.probe = null;

	};

	constructor( geometry?: BufferGeometry, options: StereoReflectorOptions = {} ) {

		if ( geometry !== undefined && ( ! geometry || ( geometry as BufferGeometry ).isBufferGeometry !== true ) ) fail( WHERE, `geometry must be a THREE.BufferGeometry, got ${describeValue( geometry )}` );
		if ( options === null || typeof options !== 'object' ) fail( WHERE, `options must be an object, got ${describeValue( options )}` );
		assertKnownKeys( WHERE, 'options', options, KNOWN_OPTIONS );

		const size = textureSize( options );
		const samples = multisample( options );
		const { color, blend } = colorAndBlend( options );
		const { shader } = options;
		if ( shader !== undefined && blend !== undefined ) fail( WHERE, 'with a shader of your own, give color and blend it in the shader: tint and blend need the built-in one' );
		if ( shader !== undefined && options.probe ) fail( WHERE, 'combined mode (probe) needs the built-in shader: leave out shader, or sample the probe in your own' );

		super( geometry ?? new PlaneGeometry( 1, 1 ), new StereoReflectorMaterial( { color, blend, shader: shader as ReflectorShader | undefined } ) );
		( this as { type: string } ).type = 'StereoReflector';
		this.ownsGeometry = geometry === undefined;
		this.reflections = new EyeReflections( { ...size, samples } );

		this.clipBias = options.clipBias ?? 0;
		if ( typeof this.clipBias !== 'number' || ! Number.isFinite( this.clipBias ) ) fail( WHERE, `clipBias must be a finite number, got ${describeValue( options.clipBias )}` );

		if ( options.layers !== undefined && ( ! options.layers || ( options.layers as Layers ).mask === undefined ) ) fail( WHERE, `layers must be a THREE.Layers, got ${describeValue( options.layers )}` );
		this.reflectionLayers = options.layers ?? null;

		this.probe = options.probe ?? null;

		// Joining and leaving a scene's hook: when the mirror (or the top of its tree) is added or removed,
		// not by a walk to the root every frame.
		this.addEventListener( 'added', this.followScene );
		this.addEventListener( 'removed', this.followScene );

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

		return this.currentProbe;

	}

	set probe( probe: LocalCubemap | LocalCubemapGroup | null ) {

		if ( probe !== null && ( ! probe || ( ( probe as LocalCubemap ).isLocalCubemap !== true && ( probe as LocalCubemapGroup ).isLocalCubemapGroup !== true ) ) ) {

			fail( WHERE, `probe must be a LocalCubemap, a LocalCubemapGroup or null, got ${describeValue( probe )}` );

		}

		this.material.setProbe( probe );
		this.currentProbe?.removeEventListener( 'dispose', this.onProbeDispose );
		this.currentProbe = probe;
		probe?.addEventListener( 'dispose', this.onProbeDispose );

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
		const index = scene === this.hookedScene ? getEyeIndex( scene, renderer, camera ) : - 1;
		if ( index >= 0 ) {

			reflection = this.reflections.peek( index );

		} else {

			// No pass was made for this camera before the draw (another mirror's pass, a render of a
			// non-Scene root, a scene the mirror moved into as part of a group): make one now, the way
			// three's Reflector does, and join that scene's hook for the next frames.
			if ( ( scene as Scene ).isScene === true && scene !== this.hookedScene ) this.hookOnto( scene as Scene );
			reflection = this.reflections.fallback( camera );
			this.updatePlane();
			if ( this.eyeMaySee( camera ) && eyeSeesMirror( camera, this.plane, this.sphere, this.box ) ) {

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

		if ( this.currentProbe ) material.updateProbe( renderer, this.currentProbe, this.plane.normal, scene );

		// Same material in both eyes: make three upload the uniforms for each eye's draw.
		material.uniformsNeedUpdate = true;

	}

	/** Frees the reflection textures, the material, the default geometry, and leaves the scene's hook. */
	dispose(): void {

		this.leaveHook();
		this.watch( null );
		this.currentProbe?.removeEventListener( 'dispose', this.onProbeDispose );
		this.currentProbe = null;
		this.reflections.dispose();
		this.material.dispose();
		if ( this.ownsGeometry ) this.geometry.dispose();

	}

	/** Joins the hook of the scene at the top of the mirror's tree, or leaves any and waits for the tree to join one. */
	private joinSceneHook(): void {

		let root: Object3D = this;
		while ( root.parent !== null ) root = root.parent;
		const inScene = ( root as Scene ).isScene === true;
		// The mirror's own `added` covers a mirror with no parent.
		this.watch( inScene || root === this ? null : root );
		if ( ! inScene ) this.leaveHook();
		else if ( root !== this.hookedScene ) this.hookOnto( root as Scene );

	}

	private watch( root: Object3D | null ): void {

		if ( root === this.watchedRoot ) return;
		this.watchedRoot?.removeEventListener( 'added', this.followScene );
		this.watchedRoot = root;
		root?.addEventListener( 'added', this.followScene );

	}

	private hookOnto( scene: Scene ): void {

		this.removeHook?.();
		this.hookedScene = scene;
		this.removeHook = onEyeCameras( scene, this.prepare );

	}

	/** The scene should not keep a mirror taken out of it alive. */
	private leaveHook(): void {

		this.removeHook?.();
		this.removeHook = null;
		this.hookedScene = null;

	}

	/** The per-eye hook: one pass per eye that sees the mirror, before the main pass. */
	private renderEyes( renderer: WebGLRenderer, scene: Scene, eyes: readonly Camera[] ): void {

		this.countFor( scene );
		this.reflections.begin( eyes.length );

		const shown = this.shownIn( scene );
		if ( shown === undefined ) {

			// A tree above the mirror left this scene: follow it to wherever it is now.
			this.joinSceneHook();
			return;

		}

		if ( ! shown ) return;
		this.updatePlane();

		for ( let i = 0; i < eyes.length; i ++ ) {

			const eye = eyes[ i ];
			if ( ! this.eyeMaySee( eye ) || ! eyeSeesMirror( eye, this.plane, this.sphere, this.box ) ) {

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

	/** Whether the mirror and its ancestors up to `scene` are visible; undefined when `scene` is not among them. */
	private shownIn( scene: Scene ): boolean | undefined {

		let visible = true;
		for ( let object: Object3D | null = this; object !== null; object = object.parent ) {

			visible &&= object.visible;
			if ( object === scene ) return visible;

		}

		return undefined;

	}

	/** three draws the mirror for this eye at all. */
	private eyeMaySee( eye: Camera ): boolean {

		return this.layers.test( eye.layers );

	}

	private updatePlane(): void {

		_normal.set( 0, 0, 1 ).applyMatrix3( _normalMatrix.getNormalMatrix( this.matrixWorld ) ).normalize();
		_point.setFromMatrixPosition( this.matrixWorld );
		this.plane.setFromNormalAndCoplanarPoint( _normal, _point );

		const geometry = this.geometry;
		if ( geometry.boundingSphere === null ) geometry.computeBoundingSphere();
		this.sphere.copy( geometry.boundingSphere as Sphere ).applyMatrix4( this.matrixWorld );
		if ( geometry.boundingBox === null ) geometry.computeBoundingBox();
		this.box.copy( geometry.boundingBox as Box3 ).applyMatrix4( this.matrixWorld );

	}

	/** Renders the mirror image for `eye` into `reflection`, and leaves the renderer as it found it. */
	private renderPass( renderer: WebGLRenderer, scene: Object3D, eye: Camera, reflection: EyeReflection ): void {

		const { camera, target } = reflection;
		mirrorCamera( eye, this.plane, this.clipBias, reflection.matrices );
		camera.matrixWorld.decompose( camera.position, camera.quaternion, camera.scale );
		const eyeRange = eye as { near?: number; far?: number };
		if ( eyeRange.near !== undefined ) camera.near = eyeRange.near;
		if ( eyeRange.far !== undefined ) camera.far = eyeRange.far; // WebGLBackground reads far
		camera.layers.mask = ( this.reflectionLayers ?? eye.layers ).mask;

		this.reflections.resize( renderer, eye, reflection );

		const state = saveRendererState( renderer, this.savedState );
		const combined = this.currentProbe !== null;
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
