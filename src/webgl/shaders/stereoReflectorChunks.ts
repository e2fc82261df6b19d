// StereoReflector's planar reflection, per eye.
// One module per capability, so that a binding registers (and a bundle carries) only the GLSL it uses.
import reflectorParsVertex from '../../../shaders/stereoreflector_pars_vertex.glsl?raw';
import reflectorVertex from '../../../shaders/stereoreflector_vertex.glsl?raw';
import reflectorParsFragment from '../../../shaders/stereoreflector_pars_fragment.glsl?raw';
import reflectorFragment from '../../../shaders/stereoreflector_fragment.glsl?raw';

/** StereoReflector: `textureMatrix` (mirror-local → the drawn eye's texture, as three's Reflector's) and `vReflectorCoord`. */
export const stereoreflector_pars_vertex: string = reflectorParsVertex;
/** Writes `vReflectorCoord`; needs `transformed`. */
export const stereoreflector_vertex: string = reflectorVertex;
/** StereoReflector: the eye's reflection texture `tDiffuse`, the blend `color`, and in combined mode the probe. */
export const stereoreflector_pars_fragment: string = reflectorParsFragment;
/** Computes `reflectorColor`: the planar reflection (over the corrected probe lookup in combined mode), blended with `color`. */
export const stereoreflector_fragment: string = reflectorFragment;
