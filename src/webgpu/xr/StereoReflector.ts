import {
	ArrayCamera, Box3, Color, HalfFloatType, Matrix4, Mesh, MeshBasicNodeMaterial, PerspectiveCamera,
	Plane, PlaneGeometry, RenderTarget, Sphere, Vector2, Vector4,
	type BufferGeometry, type Camera, type Layers, type Object3D, type Scene, type WebGPURenderer,
} from 'three/webgpu';
import { cubeTexture, positionWorld, reflectVector } from 'three/tsl';
import { describeValue, fail } from '../../core/utils/validation.js';
import {
	REFLECTOR_OPTION_KEYS, resolveReflectorOptions, type ReflectorEntry, type ReflectorOptions,
} from '../../core/xr/reflectorOptions.js';
import { SceneHookJoin } from '../../core/xr/sceneHook.js';
import { ReflectorProbe } from '../../core/xr/reflectorProbe.js';
import { posedByMatrices, takeEyeRange, updateMirrorBounds, type MirrorBounds } from '../../core/xr/mirrorPose.js';
import { GroupNodes } from '../group/groupNodes.js';
import type { LocalCubemapGroup } from '../group/LocalCubemapGroup.js';
import type { LocalCubemap } from '../LocalCubemap.js';
import { correctDirectionNode } from '../probeNodes.js';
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
	/**
	 * MSAA samples of the reflection texture. Default 0 (three's ReflectorNode); multiview MSAA needs
	 * the browser's multisampled multiview.
	 */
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
const ENTRY: ReflectorEntry = { where: WHERE, keys: REFLECTOR_OPTION_KEYS, multisample: 0 /* three's ReflectorNode's */ };
/** Views of the multiview pass: two eyes. */
const VIEWS = 2;

const _size = new Vector2();

/** One eye's mirrored camera, posed from matrices (render() must not recompute them). */
function eyeCamera() {

	const camera = new PerspectiveCamera();
	camera.viewport = new Vector4();
	return posedByMatrices( camera, new Matrix4() );

}

/** What the passes change on the renderer and the scene: saved before them, put back after. */
interface PassState {
	target: RenderTarget | null;
	face: number;
	level: number;
	autoClear: boolean;
	matrixWorldAutoUpdate: boolean;
	/** Combined mode: the passes clear to alpha 0 without the scene's background. */
	combined: boolean;
	background: Scene[ 'background' ];
	clearColor: Color;
	clearAlpha: number;
}

/**
 * Whether the passes must be multiview: three builds every shader of a frame for multiview when the
 * frame's output target is multiview (an XR session with OVR_multiview2), the passes' too.
 */
function passesAreMultiview( renderer: WebGPURenderer, eyes: readonly Camera[] ): boolean {

	if ( eyes.length > VIEWS ) fail( WHERE, `renders at most ${VIEWS} views, the render has ${eyes.length} cameras` );
	// The cast: getOutputRenderTarget is r187's XR output target, which @types/three does not declare.
	const output = ( renderer as unknown as { getOutputRenderTarget?: () => MultiviewTarget | null } ).getOutputRenderTarget?.();
	const multiview = output?.multiview === true;
	if ( multiview && eyes.length !== VIEWS ) fail( WHERE, `a multiview render needs ${VIEWS} eye cameras, got ${eyes.length}` );
	return multiview;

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
	/** Combined mode's probe or group: a disposed one turns combined mode off, with a warning. */
	private readonly followedProbe = new ReflectorProbe<LocalCubemap | LocalCubemapGroup>(
		WHERE, ( probe ) => ( probe as LocalCubemapGroup ).isNodeLocalCubemapGroup === true, () => {

			this.probe = null;

		},
	);
	private staticColor: Node | null = null;
	private readonly sceneHook: SceneHookJoin;
	/** The mirror's plane and bounds, updated before each frame's passes. */
	private readonly bounds: MirrorBounds = { plane: new Plane(), sphere: new Sphere(), box: new Box3() };
	/** Per eye of the render: whether it sees the mirror's front. */
	private readonly seen: boolean[] = [];
	private readonly saved: PassState = {
		target: null, face: 0, level: 0, autoClear: true, matrixWorldAutoUpdate: true,
		combined: false, background: null, clearColor: new Color(), clearAlpha: 1,
	};
	private readonly prepare = ( renderer: WebGPURenderer, scene: Scene, eyes: readonly Camera[] ) => this.renderEyes( renderer, scene, eyes );
	constructor( geometry?: BufferGeometry, options: StereoReflectorOptions = {} ) {

		const resolved = resolveReflectorOptions( ENTRY, geometry, options );

		super( geometry ?? new PlaneGeometry( 1, 1 ), new MeshBasicNodeMaterial() );
		( this as { type: string } ).type = 'StereoReflector';
		this.ownsGeometry = geometry === undefined;
		this.fixedSize = resolved.fixedSize;
		this.resolutionScale = resolved.resolutionScale;
		this.samples = resolved.samples;
		this.clipBias = resolved.clipBias;
		this.reflectionLayers = resolved.layers;
		this.blend = resolved.blend ?? 'overlay';

		// Until the first pass, a one-pixel two-layer target stands in: the material always has its texture.
		this.uniforms = createStereoReflectionUniforms( this.ensureTarget( 1, 1, false ).texture, new Color( resolved.color ?? 0x7f7f7f ) );
		this.probe = options.probe ?? null;

		this.arrayCamera.cameras = this.eyes.map( ( eye ) => eye.camera );
		// The cast: @types/three declares isMultiViewCamera read-only; three reads it to pick multiview.
		( this.arrayCamera as unknown as { isMultiViewCamera: boolean } ).isMultiViewCamera = true;
		this.arrayCamera.matrixAutoUpdate = false;
		this.arrayCamera.matrixWorldAutoUpdate = false;

		this.sceneHook = new SceneHookJoin( this, ( scene ) => onEyeCameras( scene, this.prepare ) );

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

		return this.followedProbe.current;

	}

	set probe( probe: LocalCubemap | LocalCubemapGroup | null ) {

		const node = probe as {
			isNodeLocalCubemap?: boolean; isNodeLocalCubemapGroup?: boolean;
			isLocalCubemap?: boolean; isLocalCubemapGroup?: boolean; probes?: unknown[];
		} | null;
		if ( node !== null && ( ! node || ( node.isNodeLocalCubemap !== true && node.isNodeLocalCubemapGroup !== true ) ) ) {

			const webgl = !! node && ( node.isLocalCubemap === true || node.isLocalCubemapGroup === true );
			fail( WHERE, webgl
				? 'probe is a LocalCubemap or LocalCubemapGroup of the main entry (WebGLRenderer); make it with the one of three-local-cubemap/webgpu'
				: `probe must be a LocalCubemap, a LocalCubemapGroup or null, got ${describeValue( probe )}` );

		}

		if ( node?.isNodeLocalCubemapGroup === true && node.probes?.length === 0 ) fail( WHERE, 'the LocalCubemapGroup has no probes' );
		this.followedProbe.follow( probe );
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

	/**
	 * Drawn in a scene whose hook it is not in (its tree moved there, which sends the mirror no event):
	 * joins that scene's hook, so the next frames have their passes (this one shows the last reflection).
	 */
	override onBeforeRender( _renderer: unknown, scene: Object3D ): void {

		this.sceneHook.drawnIn( scene );

	}

	/** Frees the reflection target, the material, the default geometry, and leaves the scene's hook. */
	dispose(): void {

		this.sceneHook.release();
		this.followedProbe.follow( null );
		this.target?.dispose();
		this.target = null;
		this.material.dispose();
		if ( this.ownsGeometry ) this.geometry.dispose();

	}

	private updateColorNode(): void {

		this.material.colorNode = stereoReflectionColor( this.uniforms, this.blend, this.viewIndex, this.staticColor );
		this.material.needsUpdate = true;

	}

	/** The two-layer target, remade when its size or kind (multiview or layer by layer) changes. */
	private ensureTarget( width: number, height: number, multiview: boolean ): RenderTarget {

		const current = this.target;
		if ( current !== null && ( current as MultiviewTarget ).multiview === multiview ) {

			if ( current.width !== width || current.height !== height ) current.setSize( width, height, VIEWS );
			return current;

		}

		const options = { depth: VIEWS, multiview, type: HalfFloatType, samples: this.samples };
		const target = new RenderTarget( width, height, options as ConstructorParameters<typeof RenderTarget>[ 2 ] );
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
		if ( ! this.sceneHook.shownIn( scene ) ) return;

		const multiview = passesAreMultiview( renderer, eyes );
		updateMirrorBounds( this.geometry, this.matrixWorld, this.bounds );
		if ( ! this.findSeeingEyes( renderer.coordinateSystem, eyes ) ) return;

		const target = this.poseEyes( renderer, eyes, multiview );
		this.beginPasses( renderer, scene );
		try {

			if ( multiview ) this.renderMultiview( renderer, scene, target );
			else this.renderEachEye( renderer, scene, target, eyes.length );

		} finally {

			this.endPasses( renderer, scene );

		}

	}

	/** Which eyes see the mirror's front (`seen`; the others count as skipped); false when none does. */
	private findSeeingEyes( clip: WebGPURenderer[ 'coordinateSystem' ], eyes: readonly Camera[] ): boolean {

		const { plane, sphere, box } = this.bounds;
		this.seen.length = eyes.length;
		for ( let i = 0; i < eyes.length; i ++ ) {

			this.seen[ i ] = this.layers.test( eyes[ i ].layers ) && eyeSeesMirrorIn( clip, eyes[ i ], plane, sphere, box );
			if ( ! this.seen[ i ] ) this.info.skipped ++;

		}

		return this.info.skipped < eyes.length;

	}

	/** Sizes the target for the eyes (from the first) and poses each eye's mirrored camera. */
	private poseEyes( renderer: WebGPURenderer, eyes: readonly Camera[], multiview: boolean ): RenderTarget {

		this.textureSize( renderer, eyes[ 0 ], _size );
		const target = this.ensureTarget( _size.x, _size.y, multiview );
		for ( let i = 0; i < eyes.length; i ++ ) this.poseEye( eyes[ i ], i, renderer.coordinateSystem, _size );
		return target;

	}

	/** Saves what the passes change, and sets it for them. */
	private beginPasses( renderer: WebGPURenderer, scene: Scene ): void {

		const saved = this.saved;
		saved.target = renderer.getRenderTarget();
		saved.face = renderer.getActiveCubeFace();
		saved.level = renderer.getActiveMipmapLevel();
		saved.autoClear = renderer.autoClear;
		saved.matrixWorldAutoUpdate = scene.matrixWorldAutoUpdate;
		saved.combined = this.followedProbe.current !== null;
		saved.background = scene.background;
		saved.clearAlpha = renderer.getClearAlpha();
		renderer.getClearColor( saved.clearColor );

		scene.matrixWorldAutoUpdate = false; // the frame's render() has just updated every matrix
		this.visible = false; // not in its own reflection
		renderer.autoClear = true;
		if ( saved.combined ) {

			// Only the dynamic layer, over alpha 0: where it stays 0 the probe shows through.
			scene.background = null;
			renderer.setClearColor( 0x000000, 0 );

		}

	}

	/** Puts back what beginPasses changed. */
	private endPasses( renderer: WebGPURenderer, scene: Scene ): void {

		const saved = this.saved;
		if ( saved.combined ) {

			scene.background = saved.background;
			renderer.setClearColor( saved.clearColor, saved.clearAlpha );

		}

		renderer.setRenderTarget( saved.target, saved.face, saved.level );
		renderer.autoClear = saved.autoClear;
		scene.matrixWorldAutoUpdate = saved.matrixWorldAutoUpdate;
		this.visible = true;
		saved.target = saved.background = null; // hold no target or texture of the frame past it

	}

	/** Both eyes in one pass: every draw writes both layers, gl_ViewID_OVR picks the eye's matrices. */
	private renderMultiview( renderer: WebGPURenderer, scene: Scene, target: RenderTarget ): void {

		const array = this.arrayCamera;
		const left = this.eyes[ 0 ].camera;
		array.matrixWorld.copy( left.matrixWorld );
		array.matrixWorldInverse.copy( left.matrixWorldInverse );
		array.projectionMatrix.copy( left.projectionMatrix );
		array.projectionMatrixInverse.copy( left.projectionMatrixInverse );
		array.layers.mask = left.layers.mask | this.eyes[ 1 ].camera.layers.mask;
		renderer.setRenderTarget( target );
		renderer.render( scene, array );
		this.info.passes = 1;
		this.info.views = VIEWS;
		this.info.multiview = true;

	}

	/** One pass per eye that sees the mirror, each into its layer of the array texture. */
	private renderEachEye( renderer: WebGPURenderer, scene: Scene, target: RenderTarget, count: number ): void {

		for ( let i = 0; i < count; i ++ ) {

			if ( ! this.seen[ i ] ) continue;
			renderer.setRenderTarget( target, i );
			renderer.render( scene, this.eyes[ i ].camera );
			this.info.passes ++;
			this.info.views ++;

		}

	}

	/** Poses eye `index`'s mirrored camera and writes the texture matrix its layer is sampled with. */
	private poseEye( eye: Camera, index: number, clip: WebGPURenderer[ 'coordinateSystem' ], size: Vector2 ): void {

		const { camera, matrices } = this.eyes[ index ];
		mirrorCameraIn( clip, eye, this.bounds.plane, this.clipBias, matrices );

		camera.coordinateSystem = eye.coordinateSystem;
		takeEyeRange( camera, eye, this.reflectionLayers );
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

}

/**
 * Combined mode's static surroundings: one probe's corrected lookup along the mirror's reflected
 * ray (its textureNode, swapped for a stand-in during its capture), or a group's per-pixel blend
 * (the slots of GroupNodes, as for a material bound to the group).
 */
function staticLookup( probe: LocalCubemap | LocalCubemapGroup, material: MeshBasicNodeMaterial ): Node {

	if ( ( probe as LocalCubemapGroup ).isNodeLocalCubemapGroup === true ) {

		return new GroupNodes( probe as LocalCubemapGroup, material, false ).mirrorColor( reflectVector );

	}

	const single = probe as LocalCubemap;
	const direction = correctDirectionNode( single.nodes, positionWorld, reflectVector );
	return ( single.textureNode as ReturnType<typeof cubeTexture> ).sample( direction );

}
