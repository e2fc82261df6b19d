// Refraction through the object (materials bound with `refraction`).
// One module per capability, so that a binding registers (and a bundle carries) only the GLSL it uses.
import refractionParsFragment from '../../../shaders/localcubemap_refraction_pars_fragment.glsl?raw';
import refractionFragment from '../../../shaders/localcubemap_refraction_fragment.glsl?raw';
import refractionPhysicalFragment from '../../../shaders/localcubemap_refraction_physical_fragment.glsl?raw';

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
