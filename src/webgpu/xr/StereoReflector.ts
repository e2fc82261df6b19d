import {
	ArrayCamera, Box3, Color, HalfFloatType, Layers, Matrix3, Matrix4, Mesh, MeshBasicNodeMaterial, PerspectiveCamera,
	Plane, PlaneGeometry, RenderTarget, Sphere, Vector2, Vector3, Vector4,
	type BufferGeometry, type Camera, type Object3D, type Scene, type WebGPURenderer,
} from 'three/webgpu';
import { cubeTexture, positionWorld, reflectVector } from 'three/tsl';
import { assertKnownKeys, describeValue, fail } from '../../core/utils/validation.js';
import type { ReflectorOptions } from '../../core/xr/reflectorOptions.js';
import { GroupNodes } from '../group/groupNodes.js';
import type { LocalCubemapGroup } from '../group/LocalCubemapGroup.js';
import type { LocalCubemap } from '../LocalCubemap.js';
import { correctDirectionNode } from '../probeNodes.js';
import type { MirrorCameraMatrices } from '../../core/math/mirrorCamera.js';
import { onEyeCameras } from './eyeCameras.js';
import {
	createStereoReflectionUniforms, reflectionViewIndex, stereoReflectionColor,
	type Node, type StereoReflectionUniforms, type StereoReflectorBlend,
} from './stereoReflectionNode.js';
import { eyeSeesMirrorIn, mirrorCameraIn } from './mirrorCameraClip.js';

/**
 * The options of the WebGL entry's StereoReflector that make sense on WebGPURenderer (same names,
 * meanings and defaults; no `shader`, and `samples` is the WebGL entry's old name), but for
 * `multisample`, whose default here is 0 as in three's ReflectorNode, and `probe`, which takes this
 * entry's probes and groups.
 */
export type StereoReflectorOptions = ReflectorOptions & {
	/** MSAA samples of the reflection texture. Default 0 (three's ReflectorNode); multiview MSAA needs the browser's multisampled multiview. */
	multisample?: number;
	/**
	 * Combined mode: static surroundings from this probe's parallax-corrected cubemap (or a group's
	 * cubemaps, blended per pixel as for a material bound to the group), the planar pass over them.
	 * Give the dynamic objects' layer as `layers`.
	 */
	probe?: LocalCubemap | LocalCubemapGroup | null;
};

/** What the last render of the scene did. */
export interface StereoReflectorInfo {
	/** Reflection renders: 1 for both eyes in a multiview pass, else one per eye that sees the mirror. */
	passes: number;
	/** Eyes whose reflection those passes rendered. */
	views: number;
	/** Eyes that did not see the mirror's front. */
	skipped: number;
	/** Whether the passes were multiview (both eyes in one pass). */
	multiview: boolean;
}

/** three r187's multiview flag on render targets (the 0.170 typings predate it). */
type MultiviewTarget = RenderTarget & { multiview?: boolean };

const WHERE = 'StereoReflector (WebGPU)';
const KNOWN_OPTIONS = [ 'color', 'tint', 'blend', 'textureWidth', 'textureHeight', 'resolutionScale', 'clipBias', 'multisample', 'layers', 'probe' ] as const;
const DEFAULT_TEXTURE_SIZE = 512;
/** Views of the multiview pass: two eyes. */
const VIEWS = 2;

const _normalMatrix = new Matrix3();
const _normal = new Vector3();
const _point = new Vector3();
const _size = new Vector2();

function textureSide( name: string, value: unknown ): number {

	if ( typeof value !== 'number' || ! Number.isFinite( value ) || Math.floor( value ) < 1 ) fail( WHERE, `${name} must be a number of pixels, at least 1, got ${describeValue( value )}` );
	return Math.floor( value );

}

/** One eye's mirrored camera, posed from matrices (render() must not recompute them). */
function eyeCamera(): { camera: PerspectiveCamera; matrices: MirrorCameraMatrices } {

	const camera = new PerspectiveCamera();
	camera.matrixAutoUpdate = false;
	camera.matrixWorldAutoUpdate = false;
	camera.viewport = new Vector4();
	return {
		camera,
		matrices: {
			matrixWorld: camera.matrixWorld,
			matrixWorldInverse: camera.matrixWorldInverse,
			projectionMatrix: camera.projectionMatrix,
			projectionMatrixInverse: camera.projectionMatrixInverse,
			textureMatrix: new Matrix4(),
		},
	};

}

/**
 * A planar mirror for WebGPURenderer that reflects per eye in WebXR, in one multiview pass when the
 * renderer draws both eyes at once (`new WebGPURenderer( { multiview: true } )` in a session with
 * `OVR_multiview2`), eye by eye otherwise.
 *
 * The geometry lies in its local z = 0 plane and reflects towards +z (like PlaneGeometry). Before
 * the main pass of every render of its scene (the scene's onBeforeRender, where three has posed the
 * eyes), it renders each eye's mirrored camera into one layer of a two-layer array texture: with
 * multiview as one pass of a mirrored ArrayCamera, else one pass per eye that sees it. Its node
 * material samples the layer of the view being drawn (gl_ViewID_OVR, or three's camera index when
 * three draws the eyes one by one), so both eyes get their own reflection in one draw.
 */
export class StereoReflector extends Mesh<BufferGeometry, MeshBasicNodeMaterial> {

	readonly isStereoReflector = true;

	clipBias: number;
	/** What the passes render; null: each eye's own layers. */
	reflectionLayers: Layers | null;
	readonly info: StereoReflectorInfo = { passes: 0, views: 0, skipped: 0, multiview: false };

	private readonly uniforms: StereoReflectionUniforms;
	private readonly blend: StereoReflectorBlend;
	private readonly fixedSize: Vector2 | null;
	private readonly resolutionScale: number;
	private readonly samples: number;
	private readonly ownsGeometry: boolean;
	private readonly eyes = [ eyeCamera(), eyeCamera() ];
	private readonly arrayCamera = new ArrayCamera();
	private target: RenderTarget | null = null;
	private viewIndex: Node = reflectionViewIndex;
	private currentProbe: LocalCubemap | LocalCubemapGroup | null = null;
	private staticColor: Node | null = null;
	private readonly clearColor = new Color();
	private hookedScene: Scene | null = null;
	private removeHook: ( () => void ) | null = null;
	private readonly plane = new Plane();
	private readonly sphere = new Sphere();
	private readonly box = new Box3();
	private readonly prepare = ( renderer: WebGPURenderer, scene: Scene, eyes: readonly Camera[] ) => this.renderEyes( renderer, scene, eyes );
	private readonly followScene = () => this.joinSceneHook();
	/** Combined mode must not sample freed cubemaps: a disposed probe or group turns it off, with a warning (as the WebGL entry's). */
	private readonly onProbeDispose = () => {

		const probe = this.currentProbe!;
		console.warn( `three-local-cubemap: ${WHERE}: its ${( probe as LocalCubemapGroup ).isNodeLocalCubemapGroup === true ? 'group' : 'probe'} was disposed while the mirror used it; combined mode is off (probe = null), the mirror reflects the planar pass alone` );
		this.probe = null;

	};

	constructor( geometry?: BufferGeometry, options: StereoReflectorOptions = {} ) {

		if ( geometry !== undefined && ( ! geometry || ( geometry as BufferGeometry ).isBufferGeometry !== true ) ) fail( WHERE, `geometry must be a THREE.BufferGeometry, got ${describeValue( geometry )}` );
		if ( options === null || typeof options !== 'object' ) fail( WHERE, `options must be an object, got ${describeValue( options )}` );
		assertKnownKeys( WHERE, 'options', options, KNOWN_OPTIONS );

		const { textureWidth, textureHeight, resolutionScale, tint, blend } = options;
		let fixedSize: Vector2 | null = null;
		let scale = 1;
		if ( resolutionScale !== undefined ) {

			if ( textureWidth !== undefined || textureHeight !== undefined ) fail( WHERE, 'give resolutionScale or textureWidth/textureHeight, not both' );
			if ( typeof resolutionScale !== 'number' || ! ( resolutionScale > 0 ) || ! Number.isFinite( resolutionScale ) ) fail( WHERE, `resolutionScale must be a positive number, got ${describeValue( resolutionScale )}` );
			scale = resolutionScale;

		} else {

			fixedSize = new Vector2( textureSide( 'textureWidth', textureWidth ?? DEFAULT_TEXTURE_SIZE ), textureSide( 'textureHeight', textureHeight ?? DEFAULT_TEXTURE_SIZE ) );

		}

		const samples = options.multisample ?? 0;
		if ( typeof samples !== 'number' || ! Number.isInteger( samples ) || samples < 0 ) fail( WHERE, `multisample must be a non-negative integer, got ${describeValue( samples )}` );
		if ( blend !== undefined && blend !== 'overlay' && blend !== 'multiply' ) fail( WHERE, `blend must be 'overlay' or 'multiply', got ${describeValue( blend )}` );
		if ( tint !== undefined && options.color !== undefined ) fail( WHERE, 'give color (blended by overlay, as three\'s Reflector) or tint (multiplied), not both' );
		if ( tint !== undefined && blend === 'overlay' ) fail( WHERE, 'tint multiplies the reflection; with blend \'overlay\' give color instead' );
		const clipBias = options.clipBias ?? 0;
		if ( typeof clipBias !== 'number' || ! Number.isFinite( clipBias ) ) fail( WHERE, `clipBias must be a finite number, got ${describeValue( options.clipBias )}` );
		if ( options.layers !== undefined && ( ! options.layers || ( options.layers as Layers ).mask === undefined ) ) fail( WHERE, `layers must be a THREE.Layers, got ${describeValue( options.layers )}` );

		super( geometry ?? new PlaneGeometry( 1, 1 ), new MeshBasicNodeMaterial() );
		( this as { type: string } ).type = 'StereoReflector';
		this.ownsGeometry = geometry === undefined;
		this.fixedSize = fixedSize;
		this.resolutionScale = scale;
		this.samples = samples;
		this.clipBias = clipBias;
		this.reflectionLayers = options.layers ?? null;
		this.blend = tint !== undefined ? 'multiply' : blend ?? 'overlay';

		// Until the first pass, a one-pixel two-layer target stands in: the material always has its texture.
		this.uniforms = createStereoReflectionUniforms( this.ensureTarget( 1, 1, false ).texture, new Color( tint ?? options.color ?? 0x7f7f7f ) );
		this.probe = options.probe ?? null;

		this.arrayCamera.cameras = this.eyes.map( ( eye ) => eye.camera );
		( this.arrayCamera as unknown as { isMultiViewCamera: boolean } ).isMultiViewCamera = true;
		this.arrayCamera.matrixAutoUpdate = false;
		this.arrayCamera.matrixWorldAutoUpdate = false;

		this.addEventListener( 'added', this.followScene );
		this.addEventListener( 'removed', this.followScene );

	}

	/** The colour the reflection is blended with; in multiply mode, the tint. */
	get color(): Color {

		return this.uniforms.color.value as Color;

	}

	/**
	 * Which view's layer and texture matrix the material samples: by default the view being drawn.
	 * A fixed one (e.g. `uint( 0 )` from three/tsl) makes every eye show that eye's reflection.
	 */
	get viewIndexNode(): Node {

		return this.viewIndex;

	}

	set viewIndexNode( node: Node ) {

		this.viewIndex = node ?? reflectionViewIndex;
		this.updateColorNode();

	}

	/** Combined mode's probe or group (of this entry), or null for a plain mirror. Setting it rebuilds the material once. */
	get probe(): LocalCubemap | LocalCubemapGroup | null {

		return this.currentProbe;

	}

	set probe( probe: LocalCubemap | LocalCubemapGroup | null ) {

		const node = probe as { isNodeLocalCubemap?: boolean; isNodeLocalCubemapGroup?: boolean; isLocalCubemap?: boolean; isLocalCubemapGroup?: boolean; probes?: unknown[] } | null;
		if ( node !== null && ( ! node || ( node.isNodeLocalCubemap !== true && node.isNodeLocalCubemapGroup !== true ) ) ) {

			const webgl = !! node && ( node.isLocalCubemap === true || node.isLocalCubemapGroup === true );
			fail( WHERE, webgl ? 'probe is a LocalCubemap or LocalCubemapGroup of the main entry (WebGLRenderer); make it with the one of three-local-cubemap/webgpu' : `probe must be a LocalCubemap, a LocalCubemapGroup or null, got ${describeValue( probe )}` );

		}

		if ( node?.isNodeLocalCubemapGroup === true && node.probes?.length === 0 ) fail( WHERE, 'the LocalCubemapGroup has no probes' );
		this.currentProbe?.removeEventListener( 'dispose', this.onProbeDispose );
		this.currentProbe = probe;
		probe?.addEventListener( 'dispose', this.onProbeDispose );
		this.staticColor = probe === null ? null : staticLookup( probe, this.material );
		this.updateColorNode();

	}

	/** The two-layer render target the mirror samples (layer 0 left or the only camera, 1 right). */
	getRenderTarget(): RenderTarget {

		return this.target as RenderTarget;

	}

	/** World position → projective texture coordinates into layer `index` (0 or 1). */
	getEyeTextureMatrix( index: number ): Matrix4 {

		return this.uniforms.matrices[ index ];

	}

	/** Frees the reflection target, the material, the default geometry, and leaves the scene's hook. */
	dispose(): void {

		this.leaveHook();
		this.currentProbe?.removeEventListener( 'dispose', this.onProbeDispose );
		this.currentProbe = null;
		this.target?.dispose();
		this.target = null;
		this.material.dispose();
		if ( this.ownsGeometry ) this.geometry.dispose();

	}

	private updateColorNode(): void {

		this.material.colorNode = stereoReflectionColor( this.uniforms, this.blend, this.viewIndex, this.staticColor );
		this.material.needsUpdate = true;

	}

	private joinSceneHook(): void {

		let root: Object3D = this;
		while ( root.parent !== null ) root = root.parent;
		if ( ( root as Scene ).isScene !== true ) {

			this.leaveHook();
			// The tree joins a scene later: follow its top.
			if ( root !== this ) root.addEventListener( 'added', this.followScene );
			return;

		}

		if ( root === this.hookedScene ) return;
		this.leaveHook();
		this.hookedScene = root as Scene;
		this.removeHook = onEyeCameras( root as Scene, this.prepare );

	}

	private leaveHook(): void {

		this.removeHook?.();
		this.removeHook = null;
		this.hookedScene = null;

	}

	/** The two-layer target, remade when its size or kind (multiview or layer by layer) changes. */
	private ensureTarget( width: number, height: number, multiview: boolean ): RenderTarget {

		const current = this.target;
		if ( current !== null && ( current as MultiviewTarget ).multiview === multiview ) {

			if ( current.width !== width || current.height !== height ) current.setSize( width, height, VIEWS );
			return current;

		}

		const target = new RenderTarget( width, height, { depth: VIEWS, multiview, type: HalfFloatType, samples: this.samples } as ConstructorParameters<typeof RenderTarget>[ 2 ] );
		target.texture.name = 'StereoReflector';
		if ( current !== null ) {

			current.dispose();
			this.uniforms.map.value = target.texture;

		}

		this.target = target;
		return target;

	}

	/** The per-eye hook: the reflection passes, before the main pass. */
	private renderEyes( renderer: WebGPURenderer, scene: Scene, eyes: readonly Camera[] ): void {

		const info = this.info;
		info.passes = info.views = info.skipped = 0;
		info.multiview = false;

		if ( ! this.shownIn( scene ) ) return;
		if ( eyes.length > VIEWS ) fail( WHERE, `renders at most ${VIEWS} views, the render has ${eyes.length} cameras` );

		this.updatePlane();

		// three builds every shader of a frame for multiview when the frame's output target is
		// multiview (an XR session with OVR_multiview2): the passes must be multiview then too.
		const multiview = ( ( renderer as unknown as { getOutputRenderTarget?: () => MultiviewTarget | null } ).getOutputRenderTarget?.() )?.multiview === true;
		if ( multiview && eyes.length !== VIEWS ) fail( WHERE, `a multiview render needs ${VIEWS} eye cameras, got ${eyes.length}` );

		const clip = renderer.coordinateSystem;
		const seen: boolean[] = [];
		for ( let i = 0; i < eyes.length; i ++ ) {

			seen[ i ] = this.layers.test( eyes[ i ].layers ) && eyeSeesMirrorIn( clip, eyes[ i ], this.plane, this.sphere, this.box );
			if ( ! seen[ i ] ) info.skipped ++;

		}

		if ( info.skipped === eyes.length ) return;

		this.textureSize( renderer, eyes[ 0 ], _size );
		const target = this.ensureTarget( _size.x, _size.y, multiview );

		for ( let i = 0; i < eyes.length; i ++ ) this.poseEye( eyes[ i ], i, clip, _size );

		const previousTarget = renderer.getRenderTarget();
		const previousFace = renderer.getActiveCubeFace();
		const previousLevel = renderer.getActiveMipmapLevel();
		const previousAutoClear = renderer.autoClear;
		const matrixAutoUpdate = scene.matrixWorldAutoUpdate;
		scene.matrixWorldAutoUpdate = false; // the frame's render() has just updated every matrix
		this.visible = false; // not in its own reflection
		renderer.autoClear = true;
		const combined = this.currentProbe !== null;
		const background = scene.background;
		const clearAlpha = renderer.getClearAlpha();
		renderer.getClearColor( this.clearColor );

		try {

			if ( combined ) {

				// Only the dynamic layer, over alpha 0: where it stays 0 the probe shows through.
				scene.background = null;
				renderer.setClearColor( 0x000000, 0 );

			}

			if ( multiview ) {

				// Both eyes in one pass: every draw writes both layers, gl_ViewID_OVR picks the eye's matrices.
				this.arrayCamera.matrixWorld.copy( this.eyes[ 0 ].camera.matrixWorld );
				this.arrayCamera.matrixWorldInverse.copy( this.eyes[ 0 ].camera.matrixWorldInverse );
				this.arrayCamera.projectionMatrix.copy( this.eyes[ 0 ].camera.projectionMatrix );
				this.arrayCamera.projectionMatrixInverse.copy( this.eyes[ 0 ].camera.projectionMatrixInverse );
				this.arrayCamera.layers.mask = this.eyes[ 0 ].camera.layers.mask | this.eyes[ 1 ].camera.layers.mask;
				renderer.setRenderTarget( target );
				renderer.render( scene, this.arrayCamera );
				info.passes = 1;
				info.views = VIEWS;
				info.multiview = true;

			} else {

				for ( let i = 0; i < eyes.length; i ++ ) {

					if ( ! seen[ i ] ) continue;
					renderer.setRenderTarget( target, i ); // layer i of the array texture
					renderer.render( scene, this.eyes[ i ].camera );
					info.passes ++;
					info.views ++;

				}

			}

		} finally {

			if ( combined ) {

				scene.background = background;
				renderer.setClearColor( this.clearColor, clearAlpha );

			}

			renderer.setRenderTarget( previousTarget, previousFace, previousLevel );
			renderer.autoClear = previousAutoClear;
			scene.matrixWorldAutoUpdate = matrixAutoUpdate;
			this.visible = true;

		}

	}

	/** Poses eye `index`'s mirrored camera and writes the texture matrix its layer is sampled with. */
	private poseEye( eye: Camera, index: number, clip: WebGPURenderer[ 'coordinateSystem' ], size: Vector2 ): void {

		const { camera, matrices } = this.eyes[ index ];
		mirrorCameraIn( clip, eye, this.plane, this.clipBias, matrices );

		camera.coordinateSystem = eye.coordinateSystem;
		const range = eye as { near?: number; far?: number };
		if ( range.near !== undefined ) camera.near = range.near;
		if ( range.far !== undefined ) camera.far = range.far;
		camera.layers.mask = ( this.reflectionLayers ?? eye.layers ).mask;
		( camera.viewport as Vector4 ).set( 0, 0, size.x, size.y );
		// World position → texture coordinates; the node reads it at the fragment's world position.
		this.uniforms.matrices[ index ].copy( matrices.textureMatrix );

	}

	/** Per eye: the fixed size, or a share of the eye's viewport (of the drawing buffer for a plain camera). */
	private textureSize( renderer: WebGPURenderer, eye: Camera, out: Vector2 ): Vector2 {

		if ( this.fixedSize !== null ) return out.copy( this.fixedSize );
		const viewport = ( eye as { viewport?: Vector4 } ).viewport;
		if ( viewport !== undefined && viewport.z > 0 && viewport.w > 0 ) out.set( viewport.z, viewport.w );
		else renderer.getDrawingBufferSize( out );
		return out.set( Math.max( 1, Math.round( out.x * this.resolutionScale ) ), Math.max( 1, Math.round( out.y * this.resolutionScale ) ) );

	}

	private shownIn( scene: Scene ): boolean {

		let visible = true;
		for ( let object: Object3D | null = this; object !== null; object = object.parent ) {

			visible &&= object.visible;
			if ( object === scene ) return visible;

		}

		return false;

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

}

/**
 * Combined mode's static surroundings: one probe's corrected lookup along the mirror's reflected
 * ray (its textureNode, swapped for a stand-in during its capture), or a group's per-pixel blend
 * (the slots of GroupNodes, as for a material bound to the group).
 */
function staticLookup( probe: LocalCubemap | LocalCubemapGroup, material: MeshBasicNodeMaterial ): Node {

	if ( ( probe as LocalCubemapGroup ).isNodeLocalCubemapGroup === true ) return new GroupNodes( probe as LocalCubemapGroup, material, false ).mirrorColor( reflectVector );
	const single = probe as LocalCubemap;
	return ( single.textureNode as ReturnType<typeof cubeTexture> ).sample( correctDirectionNode( single.nodes, positionWorld, reflectVector ) );

}
