import { Fn, clamp, dot, exp, float, log, max, mix, pow, reflect, refract, select, vec3 } from 'three/tsl';
import { localCubemapExitDistance } from '../boxIntersectionNodes.js';
import type { LocalCubemapProbeNodes } from '../probeNodes.js';
import type { F, V3 } from '../tsl.js';

/**
 * The TSL twins of `src/core/math/refractionModels.ts` (and of
 * `shaders/localcubemap_refraction_pars_fragment.glsl`), function for function. The optics come in
 * as uniform nodes (RefractionNodes): new values change no program.
 */


/** Schlick's approximation of the Fresnel reflectance of air → ior at cos θ (θ from the normal). */
export const localCubemapSchlickFresnel = /*@__PURE__*/ Fn( ( [ cosTheta, ior ]: [ F, F ] ) => {

	const f0 = pow( float( ior ).sub( 1.0 ).div( float( ior ).add( 1.0 ) ), 2.0 ).toConst();
	const m = float( 1.0 ).sub( clamp( cosTheta, 0.0, 1.0 ) ).toConst();
	return f0.add( float( 1.0 ).sub( f0 ).mul( m.mul( m ).mul( m.mul( m ) ).mul( m ) ) );

} );

/** Beer–Lambert: what is left of each channel after `distance` world units, `absorption` being what is left after one. */
export const localCubemapTransmittance = /*@__PURE__*/ Fn( ( [ absorption, distance ]: [ V3, F ] ) => {

	return exp( log( max( absorption, vec3( 1e-4 ) ) ).mul( distance ) );

} );

/** A refracted ray, as nodes: where it leaves the object, its direction on to the box, the way inside the medium. */
export interface RefractedRayNodes {
	origin: V3;
	direction: V3;
	inside: F;
}

/**
 * Mirrors `refractRay` / `localCubemapRefractRay`. Thickness 0: one interface, the medium fills the
 * probe's box. Thickness > 0: a sphere of that diameter touching the surface at the point: refract
 * in, travel the chord, refract out. Both are computed and one is selected by the uniform thickness
 * (no program per case).
 */
export function localCubemapRefractRay( probe: LocalCubemapProbeNodes, position: V3, view: V3, normal: V3, ior: F,
	thickness: F ): RefractedRayNodes {

	const inward = refract( view, normal, float( 1.0 ).div( ior ) ).toConst();
	const oneInterface = localCubemapExitDistance( position, inward, probe.boxMin, probe.boxMax, probe.worldToBox );

	const radius = float( thickness ).mul( 0.5 ).toConst();
	const safeRadius = max( radius, 1e-6 );
	const chord = float( thickness ).mul( max( dot( normal, inward ).negate(), 0.0 ) ).toConst();
	const exitPoint = vec3( position ).add( inward.mul( chord ) ).toConst();
	const inwardNormal = exitPoint.sub( position ).add( vec3( normal ).mul( radius ) ).div( safeRadius ).negate().toConst();
	const outward = refract( inward, inwardNormal, ior ).toConst();
	// A sphere never reflects totally inside; rounding at grazing entry might: reflect then.
	const twoInterfaces = select( dot( outward, outward ).greaterThan( 0.0 ), outward, reflect( inward, inwardNormal ) );

	const single = float( thickness ).lessThanEqual( 0.0 );
	return {
		origin: select( single, position, exitPoint ),
		direction: select( single, inward, twoInterfaces ),
		inside: select( single, oneInterface, chord ),
	};

}

/** The optics of one binding as uniform nodes (the WebGL entry's LocalCubemapRefraction struct). */
export interface RefractionNodes {
	ior: F;
	thickness: F;
	dispersion: F;
	absorption: V3;
	/** How much of the diffuse term the refraction replaces (a Physical material's taken-over transmission, else 1). */
	weight: F;
}

/**
 * The refracted radiance, already through the absorption: `sample` looks the cubemap up along a
 * corrected direction (the mirror lookup, or the PMREM at a roughness). With dispersion, red, green
 * and blue each refract by their own ior ( ior ∓ ( ior − 1 )·0.025·dispersion ); without, the one
 * lookup serves all three (a uniform branch, as the GLSL's).
 */
export function localCubemapRefractedRadiance(
	probe: LocalCubemapProbeNodes, optics: RefractionNodes, position: V3, view: V3, normal: V3,
	correct: ( origin: V3, direction: V3 ) => V3, sample: ( direction: V3 ) => V3,
): V3 {

	const one = ( ior: F ): V3 => {

		const ray = localCubemapRefractRay( probe, position, view, normal, ior, optics.thickness );
		return sample( correct( ray.origin, ray.direction ) ).mul( localCubemapTransmittance( optics.absorption, ray.inside ) );

	};

	const ior = optics.ior;
	const halfSpread = float( ior ).sub( 1.0 ).mul( 0.025 ).mul( optics.dispersion ).toConst();
	const middle = one( ior ).toConst();
	const dispersed = vec3( one( float( ior ).sub( halfSpread ) ).x, middle.y, one( float( ior ).add( halfSpread ) ).z );
	return select( float( optics.dispersion ).lessThanEqual( 0.0 ), middle, dispersed );

}

/** Fresnel mix of the refraction (transmitted) and the reflection, as the Basic, Lambert and Phong chunk: mix( T, R, F ). */
export function localCubemapFresnelMix( transmitted: V3, reflected: V3, view: V3, normal: V3, ior: F ): V3 {

	return mix( transmitted, reflected, localCubemapSchlickFresnel( dot( vec3( view ).negate(), normal ), ior ) );

}
