import { Matrix4, Vector3, type CubeTexture, type Material, type Object3D, type Texture } from 'three/webgpu';
import {
	Fn, clamp, cubeTexture, float, int, max, min, normalWorld, pmremTexture, positionWorld, reflectVector, select, textureSize, uniform, vec3,
	vec4,
} from 'three/tsl';
import { GroupSlots } from '../../core/probe/groupSlots.js';
import type { LocalCubemap } from '../LocalCubemap.js';
import { localCubemapMirrorLevel } from '../mirrorLevel.js';
import { correctDirectionNode, type LocalCubemapProbeNodes } from '../probeNodes.js';
import type { LocalCubemapGroup } from './LocalCubemapGroup.js';

/** TSL nodes, loosely typed (three's typings of TSL lag r187, as in xr/stereoReflectionNode.ts). */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
type N = any;
type V3 = N;
type M4 = N;
type F = N;

/**
 * The TSL twins of `localCubemapInfluenceWeight` (shaders/localcubemap_group_pars_fragment.glsl,
 * src/core/math/probeWeights.ts): 0 outside the influence box (beyond the tolerance), a linear fade
 * over blendDistance inside its faces, 1 deeper in (everywhere inside for blendDistance 0).
 */
export const localCubemapInfluenceWeight = /*@__PURE__*/ Fn( (
	[ worldPoint, worldToInfluence, influenceMin, influenceMax, blendDistance, insideTolerance ]: [ V3, M4, V3, V3, F, F ],
) => {

	const p = worldToInfluence.mul( vec4( worldPoint, 1.0 ) ).xyz.toConst();
	const toMin = p.sub( influenceMin ).toConst();
	const toMax = influenceMax.sub( p ).toConst();
	const d = min( min( min( toMin.x, toMin.y ), toMin.z ), min( min( toMax.x, toMax.y ), toMax.z ) ).toConst();
	const fade = select( blendDistance.lessThanEqual( 0.0 ), float( 1.0 ),
		clamp( max( d, 0.0 ).div( max( blendDistance, 1e-30 ) ), 0.0, 1.0 ) );

	return select( d.lessThan( insideTolerance.negate() ), float( 0.0 ), fade );

} );

/** One slot's uniforms: the selected probe's box and C, and its influence volume. */
interface SlotNodes {
	probe: LocalCubemapProbeNodes;
	worldToInfluence: M4;
	influenceMin: V3;
	influenceMax: V3;
	blendDistance: F;
	insideTolerance: F;
	/** Basic, Lambert, Phong: the selected probe's cubemap (its textureNode's value: a stand-in during its capture). */
	map: N;
	/** Standard, Physical: the PMREM nodes of each build, given the selected probe's PMREM. */
	pmrems: N[];
}

interface FrameView {
	renderId: number;
	object: Object3D | null;
	scene: Object3D | null;
}

/**
 * A material's TSL blend of a group: the main entry's GroupSlots (the same CPU selection of at
 * most maxProbesPerMaterial probes, in blend order) feeding one set of uniform nodes per slot. The
 * nodes read the slots at each object's draw (onObjectUpdate), so moving, adding or resizing
 * probes within the compiled maximum changes values, never the node graph. Only a slot's cubemap
 * turning from a render target into a loaded CubeTexture (or back) rebuilds once: three compiles
 * the x flip of a cube lookup from that flag.
 */
export class GroupNodes {

	readonly slots: GroupSlots<LocalCubemap>;
	readonly count: F;
	private readonly nodes: SlotNodes[];
	private readonly mapKinds: boolean[];
	private lastRender = - 1;
	private lastObject: Object3D | null = null;
	private readonly renderer = { info: { render: { frame: - 1 } }, getRenderTarget: () => null };

	constructor( readonly group: LocalCubemapGroup, readonly material: Material, readonly pbr: boolean ) {

		const slots = this.slots = new GroupSlots<LocalCubemap>( group, material, pbr );
		const sync = ( frame: FrameView ) => this.sync( frame );
		this.count = uniform( slots.count ).onObjectUpdate( ( frame: FrameView ) => {

			sync( frame );
			return slots.count;

		} );

		this.mapKinds = [];
		this.nodes = Array.from( { length: slots.size }, ( _, i ) => {

			const projection = () => slots.projections[ i ];
			const influence = () => slots.influences[ i ];
			// The cast: uniform()'s overloads pick the node type from the value's class, which a generic T does not reach.
			const follow = <T>( initial: T, read: () => T ) => uniform( initial as never ).onObjectUpdate( ( frame: FrameView ) => {

				sync( frame );
				return read();

			} ) as unknown as N;

			const map = cubeTexture( this.mapOf( i ) as CubeTexture );
			this.mapKinds[ i ] = this.mapOf( i ).isRenderTargetTexture === true;
			map.onObjectUpdate( ( frame: FrameView ) => {

				sync( frame );
				return this.mapOf( i );

			} );

			return {
				probe: {
					position: follow( projection().position, () => projection().position ),
					boxMin: follow( projection().boxMin, () => projection().boxMin ),
					boxMax: follow( projection().boxMax, () => projection().boxMax ),
					insideMin: follow( projection().insideMin, () => projection().insideMin ),
					insideMax: follow( projection().insideMax, () => projection().insideMax ),
					worldToBox: follow( projection().worldToBox, () => projection().worldToBox ),
				} as LocalCubemapProbeNodes,
				worldToInfluence: follow( influence().worldToInfluence ?? new Matrix4(), () => influence().worldToInfluence ),
				influenceMin: follow( influence().influenceMin ?? new Vector3(), () => influence().influenceMin ),
				influenceMax: follow( influence().influenceMax ?? new Vector3(), () => influence().influenceMax ),
				blendDistance: follow( influence().blendDistance, () => influence().blendDistance ),
				insideTolerance: follow( influence().insideTolerance, () => influence().insideTolerance ),
				map,
				pmrems: [],
			};

		} );

	}

	/** Whether every selected probe has what the material samples (a PBR material waits for the PMREMs of the first capture). */
	get ready(): boolean {

		return this.slots.selection.length > 0 && ( ! this.pbr || this.slots.selection.every( ( probe ) => probe.environmentTexture !== null ) );

	}

	/** Refills the slots outside a render (after the group changed): the next draw's values, the PMREMs the next render samples. */
	refresh(): void {

		this.slots.refresh( null, null );
		this.updateTextures();

	}

	/**
	 * Per-pixel shares of the slots, front to back (the twin of localCubemapGroupShares): share_i =
	 * min( weight_i, 1 - the earlier shares ), slots past the count none; and the fallback's rest.
	 */
	shares(): { shares: F[]; rest: F } {

		const shares: F[] = [];
		let taken: F = float( 0.0 );
		this.nodes.forEach( ( slot, i ) => {

			const weight = localCubemapInfluenceWeight( positionWorld, slot.worldToInfluence, slot.influenceMin, slot.influenceMax,
				slot.blendDistance, slot.insideTolerance );
			const share = select( float( i ).lessThan( this.count ), min( weight, float( 1.0 ).sub( taken ) ), float( 0.0 ) ).toConst() as F;
			shares.push( share );
			taken = taken.add( share ).toConst() as F;

		} );

		return { shares, rest: float( 1.0 ).sub( taken ) as F };

	}

	/**
	 * Basic, Lambert, Phong: the shares' mix of each slot's mirror lookup, exactly the one-probe lookup of applyLocalCubemap; the fallback the
	 * rest.
	 */
	mirrorColor( worldDir: V3 = reflectVector ): N {

		const { shares, rest } = this.shares();
		let color: N = vec4( 0.0 );
		this.nodes.forEach( ( slot, i ) => {

			const direction = correctDirectionNode( slot.probe, positionWorld, worldDir );
			const faceSize = float( ( textureSize( slot.map, int( 0 ) ) as N ).x );
			color = color.add( slot.map.sample( direction ).level( localCubemapMirrorLevel( direction, faceSize ) ).mul( shares[ i ] ) );

		} );

		const fallback = this.group.fallback;
		if ( fallback ) color = color.add( vec4( pmremTexture( fallback, worldDir, float( 0.0 ) ), 1.0 ).mul( rest ) );

		// Basic, Lambert and Phong node materials hand their envNode to three's CubeMapNode, which
		// takes only a texture node (it converts equirectangular maps): the mix passes as one, its
		// value the front slot's cubemap (a cube, so CubeMapNode uses the node as it is).
		const mix = ( Fn as N )( () => color )();
		const front = this.nodes[ 0 ].map;
		Object.defineProperty( mix, 'isTextureNode', { value: true } );
		Object.defineProperty( mix, 'value', { get: () => front.value } );
		return mix;

	}

	/**
	 * Standard, Physical: EnvironmentNode asks for radiance and irradiance through its context's
	 * getUV; each slot's PMREM answers along that slot's corrected direction (the irradiance lookup
	 * along the normal uncorrected, as for one probe), mixed by the shares; the fallback the rest.
	 */
	environmentNode(): N {

		return ( Fn as N )( ( builder: { context: { getUV?: ( texture: unknown, builder: unknown ) => V3 } } ) => {

			const getUV = builder.context.getUV;
			const { shares, rest } = this.shares();
			let color: N = vec3( 0.0 );
			this.nodes.forEach( ( slot, i ) => {

				const pmrem = pmremTexture( this.environmentOf( i ) as Texture );
				slot.pmrems.push( pmrem );
				const corrected = pmrem.context( {
					getUV: ( texture: unknown, b: unknown ) => {

						const direction = getUV ? getUV( texture, b ) : reflectVector;
						return direction === normalWorld ? direction : correctDirectionNode( slot.probe, positionWorld, direction );

					},
				} );
				color = color.add( corrected.mul( shares[ i ] ) );

			} );

			const fallback = this.group.fallback;
			if ( fallback ) color = color.add( pmremTexture( fallback ).mul( rest ) );
			return color;

		} )();

	}

	/** Once per object's draw: the slots (re-selected from the scene when the group holds more than the maximum). */
	private sync( frame: FrameView ): void {

		if ( frame.renderId === this.lastRender && frame.object === this.lastObject ) return;
		this.lastRender = frame.renderId;
		this.lastObject = frame.object;
		this.renderer.info.render.frame = frame.renderId;
		if ( frame.scene ) this.slots.beforeRender( this.renderer, frame.scene );
		else this.slots.refresh( null, null );
		this.updateTextures();

	}

	private mapOf( i: number ): Texture {

		const probe = this.slots.selection[ i ] ?? this.slots.selection[ 0 ];
		return probe ? probe.textureNode.value as Texture : this.group.feedbackPlaceholder;

	}

	private environmentOf( i: number ): Texture | null {

		const probe = this.slots.selection[ i ] ?? this.slots.selection[ 0 ];
		return probe?.environmentTexture ?? this.slots.selection.find( ( p ) => p.environmentTexture )?.environmentTexture ?? null;

	}

	private updateTextures(): void {

		this.nodes.forEach( ( slot, i ) => {

			const kind = this.mapOf( i ).isRenderTargetTexture === true;
			if ( kind !== this.mapKinds[ i ] ) {

				this.mapKinds[ i ] = kind;
				this.material.needsUpdate = true;

			}

			const environment = this.environmentOf( i );
			if ( environment ) for ( const pmrem of slot.pmrems ) if ( pmrem.value !== environment ) pmrem.value = environment;

		} );

	}

}
