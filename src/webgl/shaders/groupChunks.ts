// A probe group's blend (materials bound to a LocalCubemapGroup, and StereoReflector's combined mode).
// One module per capability, so that a binding registers (and a bundle carries) only the GLSL it uses.
import groupParsFragment from '../../../shaders/localcubemap_group_pars_fragment.glsl?raw';
import groupReflectionParsFragment from '../../../shaders/localcubemap_group_reflection_pars_fragment.glsl?raw';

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
