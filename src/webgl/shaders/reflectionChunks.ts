// The reflections: the varyings, the probe uniform and box intersection, the corrected lookups and
// the distance-based roughness (every binding needs them).
// One module per capability, so that a binding registers (and a bundle carries) only the GLSL it uses.
import parsVertex from '../../../shaders/localcubemap_pars_vertex.glsl?raw';
import vertex from '../../../shaders/localcubemap_vertex.glsl?raw';
import parsFragment from '../../../shaders/localcubemap_pars_fragment.glsl?raw';
import reflectionFragment from '../../../shaders/localcubemap_reflection_fragment.glsl?raw';
import physicalReflectionFragment from '../../../shaders/localcubemap_physical_reflection_fragment.glsl?raw';
import mirrorParsFragment from '../../../shaders/localcubemap_mirror_pars_fragment.glsl?raw';
import distanceRoughnessParsFragment from '../../../shaders/localcubemap_distance_roughness_pars_fragment.glsl?raw';
import distanceRoughnessFragment from '../../../shaders/localcubemap_distance_roughness_fragment.glsl?raw';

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
 * `localCubemapSampleMirror( envMapRotation * corrected )`: the non-PBR lookup in the probe's cubemap, its level
 * from the shorter axis of the pixel's footprint. Include after `envmap_common_pars_fragment`.
 */
export const localcubemap_mirror_pars_fragment: string = mirrorParsFragment;
/** The probe's distance-based roughness (`localCubemapLookupRoughness`); needs `localcubemap_pars_fragment` before it. */
export const localcubemap_distance_roughness_pars_fragment: string = distanceRoughnessParsFragment;
/** Declares `localCubemapRoughness` inside three's getIBLRadiance, before the correction. */
export const localcubemap_distance_roughness_fragment: string = distanceRoughnessFragment;
