import {
	Box3, BufferGeometry, Color, CubeTexture, HalfFloatType, Layers, Matrix3, Matrix4, Mesh, OrthographicCamera,
	PerspectiveCamera, Plane, PlaneGeometry, ShaderMaterial, Sphere, Vector2, Vector3,
	type Camera, type ColorRepresentation, type Vector4, type Object3D, type Scene, type Texture, type WebGLRenderer,
	WebGLRenderTarget,
} from 'three';
import type { LocalCubemap } from '../probe/LocalCubemap.js';
import { describeValue, fail } from '../utils/validation.js';
import { createSolidCubeTexture } from '../utils/solidCubeTexture.js';
import { CHUNK_PREFIX, registerLocalCubemapChunks } from '../shaders/registry.js';
import { eyeSeesMirror, mirrorCamera, type MirrorCameraMatrices } from './mirrorCamera.js';
import { getEyeCamerasGeneration, getEyeIndex, onEyeCameras } from './eyeCameras.js';

export interface StereoReflectorOptions {
	/** Reflection texture size as a share of the eye's viewport (each eye's own in XR). Default 0.5. */
	resolutionScale?: number;
	/** A fixed texture size instead, in pixels; give both. */
	textureWidth?: number;
	textureHeight?: number;
	/** Moves the oblique near plane off the mirror, against seams where objects touch it. Default 0. */
	clipBias?: number;
	/** Multiplies the reflection (the colour of the ice, the water). Default white. */
	tint?: ColorRepresentation;
	/**
	 * The layers the reflection passes render. Default: each eye's own layers. With a probe, give the
	 * dynamic objects' layer here (and enable it on the lights that should light them).
	 */
	layers?: Layers;
	/** Combined mode: static surroundings from this probe's parallax-corrected cubemap, the planar pass over them. */
	probe?: LocalCubemap | null;
	/** MSAA samples of the reflection textures. Default 0. */
	samples?: number;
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

/** One eye's reflection: its camera, target and texture matrix. */
interface EyeReflection {
	camera: PerspectiveCamera | OrthographicCamera;
	target: WebGLRenderTarget;
	matrices: MirrorCameraMatrices;
}

const WHERE = 'StereoReflector';
const KNOWN_OPTIONS = new Set( [ 'resolutionScale', 'textureWidth', 'textureHeight', 'clipBias', 'tint', 'layers', 'probe', 'samples' ] );

const VERTEX = /* glsl */`
#include <common>
#include <${CHUNK_PREFIX}pars_vertex>
#include <${CHUNK_PREFIX}reflector_pars_vertex>
#include <logdepthbuf_pars_vertex>
void main() {
	vec3 transformed = vec3( position );
	#include <${CHUNK_PREFIX}vertex>
	#include <${CHUNK_PREFIX}reflector_vertex>
	gl_Position = projectionMatrix * modelViewMatrix * vec4( transformed, 1.0 );
	#include <logdepthbuf_vertex>
}`;

const FRAGMENT = /* glsl */`
#include <common>
#include <${CHUNK_PREFIX}pars_fragment>
#include <${CHUNK_PREFIX}reflector_pars_fragment>
#include <logdepthbuf_pars_fragment>
void main() {
	#include <logdepthbuf_fragment>
	#include <${CHUNK_PREFIX}reflector_fragment>
	gl_FragColor = vec4( reflectorColor, 1.0 );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`;

const _normalMatrix = new Matrix3();
const _normal = new Vector3();
const _point = new Vector3();
const _size = new Vector2();
const _savedClearColor = new Color();
const _black = new Color( 0, 0, 0 );

function isOrthographic( camera: Camera ): boolean {

	return ( camera as { isOrthographicCamera?: boolean } ).isOrthographicCamera === true;

}

function positiveInteger( name: string, value: unknown ): number {

	if ( typeof value !== 'number' || ! Number.isInteger( value ) || value < 1 ) fail( WHERE, `${name} must be a positive integer, got ${describeValue( value )}` );
	return value;

}

/**
 * A planar mirror (ice, water, a mirror on a wall) that reflects per eye in WebXR.
 *
 * The geometry lies in its local z = 0 plane and reflects towards +z (like PlaneGeometry). Before
 * every render of the scene it is in, from the per-eye hook (onEyeCameras), it renders one
 * mirrored camera per eye into that eye's own texture — all before the main pass, which then
 * draws both eyes without a framebuffer switch — and each eye's draw samples its own texture.
 * Eyes that do not see its front get no pass.
 */
export class StereoReflector extends Mesh<BufferGeometry, ShaderMaterial> {

	readonly isStereoReflector = true;

	/** Offset of the oblique near plane from the mirror. */
	clipBias: number;
	/** What the passes render; null: each eye's own layers. */
	reflectionLayers: Layers | null;
	readonly info: StereoReflectorInfo = { passes: 0, skipped: 0, nested: 0 };

	private readonly resolutionScale: number;
	private readonly fixedSize: Vector2 | null;
	private readonly samples: number;
	private readonly ownsGeometry: boolean;
	/** Per eye index; an eye that never saw the mirror has none yet. */
	private readonly eyes: Array<EyeReflection | undefined> = [];
	/** For a camera the hook has not seen; freed when unused for a while. */
	private fallback: EyeReflection | null = null;
	private fallbackUsedAt = 0;
	private hookRuns = 0;
	/** The scene render `info` describes. */
	private infoGeneration = - 1;
	private hookedScene: Scene | null = null;
	private removeHook: ( () => void ) | null = null;
	private currentProbe: LocalCubemap | null = null;
	private probePlaceholder: CubeTexture | null = null;
	private readonly plane = new Plane();
	private readonly sphere = new Sphere();
	private readonly box = new Box3();
	private readonly prepare = ( renderer: WebGLRenderer, scene: Scene, eyes: readonly Camera[] ) => this.renderEyes( renderer, scene, eyes );

	constructor( geometry?: BufferGeometry, options: StereoReflectorOptions = {} ) {

		if ( geometry !== undefined && ( ! geometry || ( geometry as BufferGeometry ).isBufferGeometry !== true ) ) fail( WHERE, `geometry must be a THREE.BufferGeometry, got ${describeValue( geometry )}` );
		if ( options === null || typeof options !== 'object' ) fail( WHERE, `options must be an object, got ${describeValue( options )}` );
		for ( const key of Object.keys( options ) ) {

			if ( ! KNOWN_OPTIONS.has( key ) ) fail( WHERE, `unknown option "${key}" (known: ${[ ...KNOWN_OPTIONS ].join( ', ' )})` );

		}

		registerLocalCubemapChunks();

		const material = new ShaderMaterial( {
			name: 'StereoReflector',
			defines: { USE_STEREO_REFLECTOR: '' },
			uniforms: {
				reflectorMap: { value: null },
				reflectorTextureMatrix: { value: new Matrix4() },
				reflectorTint: { value: new Color( 0xffffff ) },
				reflectorProbeMap: { value: null },
				reflectorProbeFlip: { value: 1 },
				reflectorNormal: { value: new Vector3( 0, 0, 1 ) },
				localCubemap: { value: null },
			},
			vertexShader: VERTEX,
			fragmentShader: FRAGMENT,
		} );

		super( geometry ?? new PlaneGeometry( 1, 1 ), material );
		( this as { type: string } ).type = 'StereoReflector';
		this.ownsGeometry = geometry === undefined;

		const scale = options.resolutionScale ?? 0.5;
		if ( typeof scale !== 'number' || ! ( scale > 0 ) || ! Number.isFinite( scale ) ) fail( WHERE, `resolutionScale must be a positive number, got ${describeValue( scale )}` );
		this.resolutionScale = scale;

		if ( ( options.textureWidth === undefined ) !== ( options.textureHeight === undefined ) ) fail( WHERE, 'give both textureWidth and textureHeight, or neither' );
		this.fixedSize = options.textureWidth === undefined ? null
			: new Vector2( positiveInteger( 'textureWidth', options.textureWidth ), positiveInteger( 'textureHeight', options.textureHeight ) );

		const samples = options.samples ?? 0;
		if ( ! Number.isInteger( samples ) || samples < 0 ) fail( WHERE, `samples must be a non-negative integer, got ${describeValue( samples )}` );
		this.samples = samples;

		this.clipBias = options.clipBias ?? 0;
		if ( typeof this.clipBias !== 'number' || ! Number.isFinite( this.clipBias ) ) fail( WHERE, `clipBias must be a finite number, got ${describeValue( options.clipBias )}` );

		if ( options.layers !== undefined && ( ! options.layers || ( options.layers as Layers ).mask === undefined ) ) fail( WHERE, `layers must be a THREE.Layers, got ${describeValue( options.layers )}` );
		this.reflectionLayers = options.layers ?? null;

		if ( options.tint !== undefined ) this.tint.set( options.tint );
		this.probe = options.probe ?? null;

	}

	/** Multiplies the reflection. */
	get tint(): Color {

		return this.material.uniforms.reflectorTint.value as Color;

	}

	/** Combined mode's probe, or null for a plain mirror. Setting it recompiles once. */
	get probe(): LocalCubemap | null {

		return this.currentProbe;

	}

	set probe( probe: LocalCubemap | null ) {

		if ( probe !== null && ( ! probe || ( probe as LocalCubemap ).isLocalCubemap !== true ) ) fail( WHERE, `probe must be a LocalCubemap or null, got ${describeValue( probe )}` );
		const material = this.material;
		const uniforms = material.uniforms;
		const defines = material.defines as Record<string, string>;
		const wasCombined = this.currentProbe !== null;
		this.currentProbe = probe;
		if ( probe ) {

			uniforms.localCubemap = probe.uniform; // shared: probe.update() moves the box without a recompile
			defines.USE_LOCAL_CUBEMAP = '';
			defines.STEREO_REFLECTOR_PROBE = '';

		} else {

			uniforms.localCubemap = { value: null };
			delete defines.USE_LOCAL_CUBEMAP;
			delete defines.STEREO_REFLECTOR_PROBE;

		}

		if ( wasCombined !== ( probe !== null ) ) material.needsUpdate = true;

	}

	/** The reflection texture of eye `index` (0 left or the only camera, 1 right), or null before its first pass. */
	getEyeTexture( index: number ): Texture | null {

		return this.eyes[ index ]?.target.texture ?? null;

	}

	/** World position → projective coordinates into eye `index`'s texture, or null before its first pass. */
	getEyeTextureMatrix( index: number ): Matrix4 | null {

		return this.eyes[ index ]?.matrices.textureMatrix ?? null;

	}

	/**
	 * render() updates the scene's matrices before it calls the per-eye hook, culled objects too:
	 * the place to join the hook of the scene this mirror is in, so even its first visible frame
	 * is prepared before the main pass.
	 */
	override updateMatrixWorld( force?: boolean ): void {

		super.updateMatrixWorld( force );
		let root: Object3D = this;
		while ( root.parent !== null ) root = root.parent;
		if ( root !== this.hookedScene && ( root as Scene ).isScene === true ) this.hookOnto( root as Scene );

	}

	/** Per eye: picks that eye's texture for this draw; renders one first when the hook has not. */
	override onBeforeRender( renderer: WebGLRenderer, scene: Object3D, camera: Camera ): void {

		if ( ( scene as Scene ).isScene === true && scene !== this.hookedScene ) this.hookOnto( scene as Scene );

		let reflection: EyeReflection | undefined;
		const index = getEyeIndex( scene, renderer, camera );
		if ( index >= 0 ) {

			reflection = this.eyes[ index ];

		} else {

			// No pass was made for this camera before the draw (the first frame, another mirror's
			// pass, a render of a non-Scene root): make one now, the way three's Reflector does.
			reflection = this.fallback ??= this.createEye( camera );
			this.fallbackUsedAt = this.hookRuns;
			this.updatePlane();
			if ( this.eyeMaySee( camera ) && eyeSeesMirror( camera, this.plane, this.sphere, this.box ) ) {

				this.renderPass( renderer, scene, camera, reflection );
				this.countFor( scene ).nested ++;
				// Back to the eye's viewport: restoring the render target reset it to the whole target.
				const viewport = ( camera as { viewport?: Vector4 } ).viewport;
				if ( viewport !== undefined ) renderer.state.viewport( viewport );

			}

		}

		const uniforms = this.material.uniforms;
		if ( reflection ) {

			uniforms.reflectorMap.value = reflection.target.texture;
			uniforms.reflectorTextureMatrix.value = reflection.matrices.textureMatrix;

		}

		const probe = this.currentProbe;
		if ( probe ) {

			// Drawn into the probe's own cubemap (a capture): sampling it would be a feedback loop.
			const target = renderer.getRenderTarget();
			const capturing = target !== null && target.texture === probe.texture;
			uniforms.reflectorProbeMap.value = capturing ? ( this.probePlaceholder ??= createSolidCubeTexture( 255 ) ) : probe.texture;
			uniforms.reflectorProbeFlip.value = probe.texture.isRenderTargetTexture ? 1 : - 1;
			uniforms.reflectorNormal.value.copy( this.plane.normal );

		}

		// Same material in both eyes: make three upload the uniforms for each eye's draw.
		this.material.uniformsNeedUpdate = true;

	}

	/** Frees the reflection textures, the material, the default geometry, and leaves the scene's hook. */
	dispose(): void {

		this.removeHook?.();
		this.removeHook = null;
		this.hookedScene = null;
		for ( const eye of this.eyes ) eye?.target.dispose(); // an eye never seen leaves a hole
		this.eyes.length = 0;
		this.fallback?.target.dispose();
		this.fallback = null;
		this.probePlaceholder?.dispose();
		this.probePlaceholder = null;
		this.material.dispose();
		if ( this.ownsGeometry ) this.geometry.dispose();

	}

	private hookOnto( scene: Scene ): void {

		this.removeHook?.();
		this.hookedScene = scene;
		this.removeHook = onEyeCameras( scene, this.prepare );

	}

	/** The per-eye hook: one pass per eye that sees the mirror, before the main pass. */
	private renderEyes( renderer: WebGLRenderer, scene: Scene, eyes: readonly Camera[] ): void {

		this.hookRuns ++;
		this.countFor( scene );

		if ( this.fallback && this.hookRuns - this.fallbackUsedAt > 2 ) {

			this.fallback.target.dispose();
			this.fallback = null;

		}

		// Leaving XR: one eye again, the other's texture goes.
		while ( this.eyes.length > eyes.length ) this.eyes.pop()?.target.dispose();

		let root: Object3D = this;
		while ( root.parent !== null ) root = root.parent;
		if ( root !== scene ) {

			// Taken out of this scene: leave its hook (the scene should not keep the mirror alive).
			this.removeHook?.();
			this.removeHook = null;
			this.hookedScene = null;
			return;

		}

		if ( ! this.isShownIn( scene ) ) return;
		this.updatePlane();

		for ( let i = 0; i < eyes.length; i ++ ) {

			const eye = eyes[ i ];
			if ( ! this.eyeMaySee( eye ) || ! eyeSeesMirror( eye, this.plane, this.sphere, this.box ) ) {

				this.info.skipped ++;
				continue;

			}

			const reflection = this.eyes[ i ] ??= this.createEye( eye );
			this.renderPass( renderer, scene, eye, reflection );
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

	private isShownIn( scene: Scene ): boolean {

		for ( let object: Object3D | null = this; object !== null; object = object.parent ) {

			if ( ! object.visible ) return false;
			if ( object === scene ) return true;

		}

		return false;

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

	private createEye( eye: Camera ): EyeReflection {

		const camera = isOrthographic( eye ) ? new OrthographicCamera() : new PerspectiveCamera();
		// Posed from matrices below: render() must not recompute them from position/rotation.
		camera.matrixAutoUpdate = false;
		camera.matrixWorldAutoUpdate = false;
		const target = new WebGLRenderTarget( 1, 1, { type: HalfFloatType, samples: this.samples } );
		target.texture.name = 'StereoReflector';
		return {
			camera,
			target,
			matrices: {
				matrixWorld: camera.matrixWorld,
				matrixWorldInverse: camera.matrixWorldInverse,
				projectionMatrix: camera.projectionMatrix,
				projectionMatrixInverse: camera.projectionMatrixInverse,
				textureMatrix: new Matrix4(),
			},
		};

	}

	private textureSize( renderer: WebGLRenderer, eye: Camera, target: Vector2 ): Vector2 {

		if ( this.fixedSize ) return target.copy( this.fixedSize );

		const viewport = ( eye as { viewport?: Vector4 } ).viewport;
		const current = renderer.getRenderTarget();
		if ( viewport !== undefined ) target.set( viewport.z, viewport.w );
		else if ( current !== null ) target.set( current.width, current.height );
		else renderer.getDrawingBufferSize( target );

		return target.set( Math.max( 1, Math.round( target.x * this.resolutionScale ) ), Math.max( 1, Math.round( target.y * this.resolutionScale ) ) );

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

		this.textureSize( renderer, eye, _size );
		if ( target.width !== _size.x || target.height !== _size.y ) target.setSize( _size.x, _size.y );

		const previousTarget = renderer.getRenderTarget();
		const previousFace = renderer.getActiveCubeFace();
		const previousMipmap = renderer.getActiveMipmapLevel();
		const xrEnabled = renderer.xr.enabled;
		const shadowAutoUpdate = renderer.shadowMap.autoUpdate;
		const combined = this.currentProbe !== null;
		const sceneWithBackground = scene as Partial<Scene>;
		const background = sceneWithBackground.background;
		const clearAlpha = renderer.getClearAlpha();
		renderer.getClearColor( _savedClearColor );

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
				renderer.setClearColor( _black, 0 );

			}

			renderer.setRenderTarget( target );
			renderer.state.buffers.depth.setMask( true ); // a depth mask left off would keep the clear from clearing depth
			if ( renderer.autoClear === false ) renderer.clear();
			renderer.render( scene, camera );

		} finally {

			if ( combined ) {

				if ( background !== undefined ) sceneWithBackground.background = background;
				renderer.setClearColor( _savedClearColor, clearAlpha );

			}

			renderer.setRenderTarget( previousTarget, previousFace, previousMipmap );
			renderer.shadowMap.autoUpdate = shadowAutoUpdate;
			renderer.xr.enabled = xrEnabled;
			scene.matrixWorldAutoUpdate = matrixAutoUpdate;
			this.visible = true;

		}

	}

}
