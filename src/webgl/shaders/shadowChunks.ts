// Soft shadows from the cubemap's alpha (materials bound with `shadows`).
// One module per capability, so that a binding registers (and a bundle carries) only the GLSL it uses.
import shadowLightPars from '../../../shaders/localcubemap_shadow_light_pars.glsl?raw';
import shadowParsFragment from '../../../shaders/localcubemap_shadow_pars_fragment.glsl?raw';

/**
 * The shadowed lights' struct, uniform array and light-type names, declared once for both stages;
 * `localcubemap_pars_vertex` and `localcubemap_shadow_pars_fragment` include it (register the chunks first).
 */
export const localcubemap_shadow_light_pars: string = shadowLightPars;
/**
 * Soft shadows from the cubemap's alpha: the shadowed-light uniforms and the visibility functions
 * (`localCubemapShadowVisibility`, and the per-light-type lookups three's light loops call). Needs
 * `localcubemap_pars_fragment` before it and `LOCAL_CUBEMAP_SHADOWS` (the number of lights) defined.
 */
export const localcubemap_shadow_pars_fragment: string = shadowParsFragment;
