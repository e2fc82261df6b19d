import { cameraWorldMatrix, diffuseColor, dot, float, normalWorld, pmremTexture, positionViewDirection, positionWorld,
	roughness, uniform, vec3 } from 'three/tsl';
import type { Color, Material, Node, Texture } from 'three/webgpu';
import type { LocalCubemapRefractionOptions, RefractionUniform } from '../../core/material/refractionOptions.js';
import { takeOverTransmission } from '../../core/material/physicalTransmission.js';
import { localCubemapFresnelMix, localCubemapRefractedRadiance, localCubemapSchlickFresnel,
	type RefractionNodes } from './refractionNodes.js';
import type { LocalCubemapProbeNodes } from '../probeNodes.js';
import { colorAsVec3, materialFloat, nodeSlots, slotsOf, type V3 } from '../tsl.js';


/** The probe's lookups the refraction samples through (applyLocalCubemap owns them). */
export interface RefractionLookups {
	readonly nodes: LocalCubemapProbeNodes;
	/** The box-corrected direction from C of a ray from `origin` along `direction`. */
	correct( origin: V3, direction: V3 ): V3;
	/** Basic, Lambert, Phong: the cubemap at the mirror's level. */
	mirror( direction: V3 ): V3;
	/** Standard, Physical: the probe's PMREM at the material's roughness; null before the first capture. */
	pmrem: ( ( direction: V3 ) => V3 ) | null;
	/** Basic, Lambert, Phong with reflections on: the corrected reflection the Fresnel mix takes. */
	reflection: V3 | null;
}

type NodeSlots = {
	backdropNode: Node | null;
	backdropAlphaNode: Node | null;
	setupEnvironment: ( builder: unknown ) => Node | null;
};

const SLOTS = [ 'backdropNode', 'backdropAlphaNode', 'setupEnvironment' ] as const;

/**
 * The refraction of one node material: the refracted, box-corrected lookup becomes the material's
 * backdrop, which three's LightsNode puts in place of the diffuse term (totalDiffuse =
 * mix( totalDiffuse, backdrop, backdropAlpha )), as the WebGL chunks replace it:
 * - Basic, Lambert, Phong: backdrop = diffuseColor · T, or with reflections mix( T, R, Fresnel ) and
 *   no combine of three's (the material's environment is switched off while bound, as the WebGL
 *   chunk replaces the envmap blend).
 * - Standard, Physical: backdrop = diffuseColor · envMapIntensity · T · ( 1 − Fresnel with
 *   reflections ), by the weight (a Physical material's transmission, taken over as in the WebGL
 *   entry); three's specular IBL of the probe is the reflection; without reflections no environment.
 * The optics are uniforms. `restore()` puts back the material's own properties exactly.
 */
export class NodeRefraction {

	readonly optics: RefractionNodes;
	/** Whether the backdrop is set (a PBR material's waits for the probe's first PMREM). */
	applied = false;
	private readonly values: RefractionUniform;
	private readonly saved: Array<{ name: typeof SLOTS[ number ]; own: boolean; value: unknown }>;
	private readonly restoreTransmission: ( () => void ) | null;

	constructor( private readonly material: Material, private readonly pbr: boolean, private readonly reflections: boolean,
		resolved: Required<LocalCubemapRefractionOptions> ) {

		const weight = uniform( 1 );
		this.optics = {
			ior: uniform( resolved.ior ),
			thickness: uniform( resolved.thickness ),
			dispersion: uniform( resolved.dispersion ),
			absorption: colorAsVec3( uniform( resolved.absorption.clone() ) ),
			weight,
		};
		this.values = {
			ior: resolved.ior, thickness: resolved.thickness, dispersion: resolved.dispersion, absorption: resolved.absorption.clone(),
			get weight() {

				return weight.value as number;

			},
			set weight( value: number ) {

				weight.value = value;

			},
		};

		const slots = nodeSlots( material );
		this.saved = SLOTS.map( ( name ) => ( { name, own: Object.prototype.hasOwnProperty.call( material, name ), value: slots[ name ] } ) );
		this.restoreTransmission = takeOverTransmission( material, this.values );

	}

	/** New ior, thickness, dispersion and absorption: uniform values, the program stays. */
	setOptics( resolved: Required<LocalCubemapRefractionOptions> ): void {

		// The cast: the optics are uniform nodes of four types; only their values are set here.
		const optics = this.optics as unknown as Record<'ior' | 'thickness' | 'dispersion' | 'absorption', { value: unknown }>;
		optics.ior.value = resolved.ior;
		optics.thickness.value = resolved.thickness;
		optics.dispersion.value = resolved.dispersion;
		( optics.absorption.value as Color ).copy( resolved.absorption );

	}

	/** Sets the material's backdrop from the probe's lookups (again after a capture: a PBR material's PMREM). */
	apply( lookups: RefractionLookups ): void {

		const target = slotsOf<NodeSlots>( this.material );
		const view = positionViewDirection.negate().transformDirection( cameraWorldMatrix ).toConst();
		const normal = normalWorld;
		const ior = this.optics.ior;
		const sample = this.pbr ? lookups.pmrem : lookups.mirror;
		if ( ! sample ) return; // a PBR material before the probe's first capture: at the capture

		this.applied = true;
		const radiance = localCubemapRefractedRadiance( lookups.nodes, this.optics, positionWorld, view, normal,
			lookups.correct, sample );
		const transmitted = diffuseColor.rgb.mul( radiance );
		if ( this.pbr ) {

			const intensity = materialFloat( 'envMapIntensity' );
			const fresnel = this.reflections ? float( 1.0 ).sub( localCubemapSchlickFresnel( dot( vec3( view ).negate(), normal ), ior ) )
				: float( 1.0 );
			target.backdropNode = transmitted.mul( intensity ).mul( fresnel );
			target.backdropAlphaNode = this.optics.weight;
			if ( ! this.reflections ) target.setupEnvironment = () => null;

		} else {

			target.backdropNode = ( lookups.reflection ? localCubemapFresnelMix( transmitted, lookups.reflection, view, normal, ior )
				: transmitted );
			target.backdropAlphaNode = null;
			target.setupEnvironment = () => null;

		}

		this.material.needsUpdate = true;

	}

	/** Puts back the material's backdrop, environment and transmission as they were. */
	restore(): void {

		const slots = nodeSlots( this.material );
		for ( const { name, own, value } of this.saved ) {

			if ( own ) slots[ name ] = value;
			else delete slots[ name ];

		}

		this.restoreTransmission?.();
		this.material.needsUpdate = true;

	}

}

/** A PMREM's lookup at the material's (geometry-adjusted) roughness, as the WebGL chunk's roughnessToMip( material.roughness ). */
export function pmremAtRoughness( environment: Texture ): ( direction: V3 ) => V3 {

	return ( direction ) => pmremTexture( environment, direction, roughness );

}
