import { Box3, Matrix4, Vector3, type Material, type Object3D, type Texture } from 'three';
import type { GroupProbe, ProbeGroup } from './probeGroup.js';
import { LocalCubemapUniforms } from './LocalCubemapUniforms.js';
import { cubeFlipX } from '../utils/cubeFlipX.js';

/** One slot of `localCubemapInfluences` (the struct in shaders/localcubemap_group_pars_fragment.glsl). */
interface InfluenceSlot {
	worldToInfluence: Matrix4;
	influenceMin: Vector3;
	influenceMax: Vector3;
	blendDistance: number;
	insideTolerance: number;
}

/** What the slots read of a probe (either entry's LocalCubemap); the shadow slots only where the probe has shadows. */
export interface SlotProbe extends GroupProbe {
	readonly texture: Texture;
	readonly environmentTexture: Texture | null;
	readonly shadowUniforms?: {
		localCubemapShadowMap: { value: Texture | null };
		localCubemapShadowMaxLevel: { value: number };
		localCubemapShadowFlipX: { value: number };
	};
}

/** What the slots read of a group (either entry's LocalCubemapGroup). */
export interface SlotGroup<P extends SlotProbe = SlotProbe> extends ProbeGroup<P> {
	/** The fallback's radiance cube (pbr: its PMREM), or null without one. */
	fallbackMap( renderer: never, pbr: boolean ): Texture | null;
	/** What a slot samples while its probe's cubemap is the render target. */
	readonly feedbackPlaceholder: Texture;
}

/** What the slots read of the renderer (WebGLRenderer; the WebGPU entry passes its own view). */
export interface SlotRenderer {
	info: { render: { frame: number } };
	getRenderTarget(): { texture: Texture } | null;
}

const _bounds = new Box3();
const _objectBounds = new Box3();

/**
 * The probes one material blends, as uniform values: slot i of every array is the i-th selected
 * probe in blend order. The arrays are the material's for its whole life (three keeps compiled
 * uniforms, see MaterialUniforms), refreshed in place: moving, adding or resizing probes changes
 * values, never the program, within the compiled maximum (`size`).
 */
export class GroupSlots<P extends SlotProbe = SlotProbe> {

	readonly size: number;
	readonly projections: LocalCubemapUniforms[];
	readonly influences: InfluenceSlot[];
	readonly maps: Array<Texture | null>;
	readonly flips: number[];
	/** Each slot's coverage cube (probe.shadowTexture), its last mip level and x sign: read by shadowed programs only. */
	readonly shadowMaps: Array<Texture | null>;
	readonly shadowMaxLevels: number[];
	readonly shadowFlips: number[];
	/** The group's fallback environment (radiance cube, or PMREM for PBR), or null. */
	fallback: Texture | null = null;
	count = 0;
	/** The selected probes, in blend order. */
	readonly selection: P[] = [];

	private lastPass = - 1;
	private warnedOverflow = false;

	constructor( readonly group: SlotGroup<P>, readonly material: Material, readonly pbr: boolean ) {

		this.size = group.maxProbesPerMaterial;
		// Unused slots keep harmless values: an empty box, no share (count stops before them).
		this.projections = Array.from( { length: this.size }, () => new LocalCubemapUniforms() );
		this.influences = Array.from( { length: this.size }, () => ( {
			worldToInfluence: new Matrix4(), influenceMin: new Vector3(), influenceMax: new Vector3(), blendDistance: 0, insideTolerance: 0,
		} ) );
		this.maps = new Array( this.size ).fill( null );
		this.flips = new Array( this.size ).fill( 1 );
		this.shadowMaps = new Array( this.size ).fill( null );
		this.shadowMaxLevels = new Array( this.size ).fill( 0 );
		this.shadowFlips = new Array( this.size ).fill( 1 );
		this.refresh( null, null );

	}

	/**
	 * Called before each draw of the material (material.onBeforeRender). Selects the probes (only
	 * when the group holds more than the compiled maximum: from every object in the scene drawn
	 * with this material, once per render pass) and fills the slots. While a probe's own cubemap
	 * is the render target (its capture), its slot samples nothing instead: no feedback loop.
	 */
	beforeRender( renderer: SlotRenderer, scene: Object3D ): void {

		let bounds: Box3 | null = null;
		if ( this.group.probes.length > this.size ) {

			const pass = renderer.info.render.frame;
			if ( pass === this.lastPass ) {

				bounds = null;

			} else {

				this.lastPass = pass;
				bounds = this.sceneBounds( scene );

			}

		}

		const target = renderer.getRenderTarget();
		this.refresh( bounds, target ? target.texture : null );
		this.fallback = this.group.fallbackMap( renderer as never, this.pbr ) ?? this.group.feedbackPlaceholder;

	}

	/** The world bounds of every object drawn with this material. */
	private sceneBounds( scene: Object3D ): Box3 {

		const bounds = _bounds.makeEmpty();
		scene.traverseVisible( ( object ) => {

			const mesh = object as Object3D & {
			material?: Material | Material[]; geometry?: { boundingBox: Box3 | null; computeBoundingBox(): void };
		};
			const material = mesh.material;
			if ( ! material || ! mesh.geometry ) return;
			if ( material !== this.material && ! ( Array.isArray( material ) && material.includes( this.material ) ) ) return;
			if ( ! mesh.geometry.boundingBox ) mesh.geometry.computeBoundingBox();
			bounds.union( _objectBounds.copy( mesh.geometry.boundingBox! ).applyMatrix4( mesh.matrixWorld ) );

		} );

		return bounds;

	}

	/** Fills the slots from the group (re-selecting when bounds are given). */
	refresh( bounds: Box3 | null, renderTargetTexture: Texture | null ): void {

		const group = this.group;
		if ( bounds !== null || this.selection.length === 0 || group.probes.length <= this.size ) {

			group.select( bounds, this.selection );
			const relevant = bounds ? group.order.filter( ( p ) => group.influenceWorldBounds( p ).intersectsBox( bounds ) ).length : 0;
			if ( relevant > this.size && ! this.warnedOverflow ) {

				this.warnedOverflow = true;
				console.warn( `three-local-cubemap: applyLocalCubemap: the objects drawn with this ${this.material.type} reach ${relevant} probes of the group, more than its maxProbesPerMaterial ${this.size}; the last ones in blend order are left out (give those objects their own material, or raise maxProbesPerMaterial)` );

			}

		}

		this.count = this.selection.length;
		for ( let i = 0; i < this.size; i ++ ) {

			// An unused slot (no share) samples the front probe's map: a null sampler would make three
			// bind a texture of its own, which nothing ever frees.
			const probe = this.selection[ i ] ?? this.selection[ 0 ];
			if ( ! probe ) {

				this.maps[ i ] = null;
				this.shadowMaps[ i ] = null;
				continue;

			}

			this.projections[ i ] = probe.uniform.value;
			const volume = group.influenceOf( probe );
			const slot = this.influences[ i ];
			slot.worldToInfluence = volume.worldToInfluence;
			slot.influenceMin = volume.influenceMin;
			slot.influenceMax = volume.influenceMax;
			slot.blendDistance = volume.blendDistance;
			slot.insideTolerance = volume.insideTolerance;
			const map = this.pbr ? probe.environmentTexture : probe.texture;
			this.maps[ i ] = map && map === renderTargetTexture ? group.feedbackPlaceholder : map;
			this.flips[ i ] = map ? cubeFlipX( map ) : 1;
			// During the probe's own capture its shadowTexture is already a stand-in (see capture.ts).
			const shadow = probe.shadowUniforms;
			if ( ! shadow ) continue;
			const coverage = shadow.localCubemapShadowMap.value;
			this.shadowMaps[ i ] = coverage && coverage === renderTargetTexture ? group.feedbackPlaceholder : coverage;
			this.shadowMaxLevels[ i ] = shadow.localCubemapShadowMaxLevel.value;
			this.shadowFlips[ i ] = shadow.localCubemapShadowFlipX.value;

		}

	}

}
