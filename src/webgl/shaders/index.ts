/**
 * `three-local-cubemap/shaders`: the GLSL chunks as strings, one per file in `shaders/`, for
 * hand-written `ShaderMaterial`s (`registerLocalCubemapChunks()` puts them into `THREE.ShaderChunk`).
 *
 * @module three-local-cubemap/shaders
 */
import parsVertex from '../../../shaders/localcubemap_pars_vertex.glsl?raw';
import vertex from '../../../shaders/localcubemap_vertex.glsl?raw';
import parsFragment from '../../../shaders/localcubemap_pars_fragment.glsl?raw';
import reflectionFragment from '../../../shaders/localcubemap_reflection_fragment.glsl?raw';
import physicalReflectionFragment from '../../../shaders/localcubemap_physical_reflection_fragment.glsl?raw';
import reflectorParsVertex from '../../../shaders/stereoreflector_pars_vertex.glsl?raw';
import reflectorVertex from '../../../shaders/stereoreflector_vertex.glsl?raw';
import reflectorParsFragment from '../../../shaders/stereoreflector_pars_fragment.glsl?raw';
import reflectorFragment from '../../../shaders/stereoreflector_fragment.glsl?raw';
import shadowLightPars from '../../../shaders/localcubemap_shadow_light_pars.glsl?raw';
import shadowParsFragment from '../../../shaders/localcubemap_shadow_pars_fragment.glsl?raw';
import mirrorParsFragment from '../../../shaders/localcubemap_mirror_pars_fragment.glsl?raw';
import distanceRoughnessParsFragment from '../../../shaders/localcubemap_distance_roughness_pars_fragment.glsl?raw';
import distanceRoughnessFragment from '../../../shaders/localcubemap_distance_roughness_fragment.glsl?raw';
import refractionParsFragment from '../../../shaders/localcubemap_refraction_pars_fragment.glsl?raw';
import refractionFragment from '../../../shaders/localcubemap_refraction_fragment.glsl?raw';
import refractionPhysicalFragment from '../../../shaders/localcubemap_refraction_physical_fragment.glsl?raw';
import groupParsFragment from '../../../shaders/localcubemap_group_pars_fragment.glsl?raw';
import groupReflectionParsFragment from '../../../shaders/localcubemap_group_reflection_pars_fragment.glsl?raw';

/** Varyings: world position (and, for MeshBasicMaterial, world normal). */
export const localcubemap_pars_vertex: string = parsVertex;
/** Writes the varyings; include after `worldpos_vertex` (needs `transformed`). */
export const localcubemap_vertex: string = vertex;
/** The `LocalCubemap` struct uniform and the box-intersection functions. */
export const localcubemap_pars_fragment: string = parsFragment;
/** Corrects `reflectVec` inside three's `envmap_fragment` (Basic, Lambert, Phong). */
export const localcubemap_reflection_fragment: string = reflectionFragment;
/** Corrects `reflectVec` inside three's `getIBLRadiance` (Standard, Physical). */
export const localcubemap_physical_reflection_fragment: string = physicalReflectionFragment;
/**
 * Soft shadows from the cubemap's alpha: the shadowed-light uniforms and the visibility functions
 * (`localCubemapShadowVisibility`, and the per-light-type lookups three's light loops call). Needs
 * `localcubemap_pars_fragment` before it and `LOCAL_CUBEMAP_SHADOWS` (the number of lights) defined.
 */
export const localcubemap_shadow_pars_fragment: string = shadowParsFragment;
/**
 * A probe group's blend rule (the twin of src/core/math/probeWeights.ts): the influence uniforms, the
 * weight of a probe at a point and the front-to-back shares. `LOCAL_CUBEMAP_GROUP` = the number of
 * probe slots.
 */
export const localcubemap_group_pars_fragment: string = groupParsFragment;
/**
 * A probe group's reflections: the per-slot probes and cubemaps, and the blended lookups
 * (`localCubemapGroupColor`, `localCubemapGroupRadiance`). Needs `localcubemap_pars_fragment` and
 * `localcubemap_group_pars_fragment` before it.
 */
export const localcubemap_group_reflection_pars_fragment: string = groupReflectionParsFragment;
/**
 * The shadowed lights' struct, uniform array and light-type names, declared once for both stages;
 * `localcubemap_pars_vertex` and `localcubemap_shadow_pars_fragment` include it (register the chunks first).
 */
export const localcubemap_shadow_light_pars: string = shadowLightPars;
/** StereoReflector: `textureMatrix` (mirror-local → the drawn eye's texture, as three's Reflector's) and `vReflectorCoord`. */
export const stereoreflector_pars_vertex: string = reflectorParsVertex;
/** Writes `vReflectorCoord`; needs `transformed`. */
export const stereoreflector_vertex: string = reflectorVertex;
/** StereoReflector: the eye's reflection texture `tDiffuse`, the blend `color`, and in combined mode the probe. */
export const stereoreflector_pars_fragment: string = reflectorParsFragment;
/** Computes `reflectorColor`: the planar reflection (over the corrected probe lookup in combined mode), blended with `color`. */
export const stereoreflector_fragment: string = reflectorFragment;
/**
 * `localCubemapSampleMirror( envMapRotation * corrected )`: the non-PBR lookup in the probe's cubemap, its level
 * from the shorter axis of the pixel's footprint. Include after `envmap_common_pars_fragment`.
 */
export const localcubemap_mirror_pars_fragment: string = mirrorParsFragment;
/**
 * Refraction: the `localCubemapRefraction` uniform and the one- and two-interface models
 * (`localCubemapRefractRay`, `localCubemapRefractedRadiance`, `localCubemapSchlickFresnel`). Needs
 * `LOCAL_CUBEMAP_REFRACTION`, and after `localcubemap_mirror_pars_fragment` for non-PBR materials.
 */
export const localcubemap_refraction_pars_fragment: string = refractionParsFragment;
/** Basic, Lambert, Phong: the refraction (mixed with `envColor` by Fresnel) in place of three's envmap blend. */
export const localcubemap_refraction_fragment: string = refractionFragment;
/** Standard, Physical: the refraction in the diffuse term, after `transmission_fragment`. */
export const localcubemap_refraction_physical_fragment: string = refractionPhysicalFragment;
/** The probe's distance-based roughness (`localCubemapLookupRoughness`); needs `localcubemap_pars_fragment` before it. */
export const localcubemap_distance_roughness_pars_fragment: string = distanceRoughnessParsFragment;
/** Declares `localCubemapRoughness` inside three's getIBLRadiance, before the correction. */
export const localcubemap_distance_roughness_fragment: string = distanceRoughnessFragment;
