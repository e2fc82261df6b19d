// The WebGPURenderer side of xr/: StereoReflector with per-eye and multiview reflection passes, and
// its TSL pieces. src/webgpu/index.ts re-exports these.
export { StereoReflector, type StereoReflectorOptions, type StereoReflectorInfo } from './StereoReflector.js';
export { reflectionViewIndex, stereoReflectionColor, createStereoReflectionUniforms, type StereoReflectionUniforms, type StereoReflectorBlend } from './stereoReflectionNode.js';
export { onEyeCameras, type WebGPUEyeCamerasCallback } from './eyeCameras.js';
