// Whole shaders the library runs itself (not chunks, so not in the published `./shaders` table).
import coverageVertex from '../../../shaders/localcubemap_coverage_vertex.glsl?raw';
import coverageFragment from '../../../shaders/localcubemap_coverage_fragment.glsl?raw';
import stereoReflectorVertex from '../../../shaders/stereoreflector_vert.glsl?raw';
import stereoReflectorFragment from '../../../shaders/stereoreflector_frag.glsl?raw';

/** The capture's coverage copy: a box around a cube camera, writing the source cube's alpha. */
export const COVERAGE_COPY_SHADER = { vertexShader: coverageVertex, fragmentShader: coverageFragment } as const;

/** StereoReflector's built-in material: the stereoreflector_* chunks in a whole vertex and fragment shader. */
export const STEREO_REFLECTOR_SHADER = { vertexShader: stereoReflectorVertex, fragmentShader: stereoReflectorFragment } as const;
