/**
 * `three-local-cubemap`: local (parallax-corrected) cubemap reflections, soft shadows, refraction,
 * probe groups and stereo reflections for three.js's `WebGLRenderer` (three 0.170 and later).
 *
 * @module three-local-cubemap
 */
export { LocalCubemap } from './webgl/probe/LocalCubemap.js';
export type { LocalCubemapOptions, CaptureOptions, ProgressiveCaptureOptions, LocalCubemapEventMap, LocalCubemapShadowUniforms } from './webgl/probe/LocalCubemap.js';
export { LocalCubemapGroup } from './webgl/probe/LocalCubemapGroup.js';
export type { LocalCubemapGroupOptions, LocalCubemapGroupEventMap } from './webgl/probe/LocalCubemapGroup.js';
export { MAX_PROBES_PER_MATERIAL } from './core/probe/probeGroup.js';
export { influenceWeight, influenceDistance, blendShares, sharesAt, probeOrder, compareProbeOrder } from './core/math/probeWeights.js';
export type { InfluenceVolume, ProbeOrderKey, BlendShares } from './core/math/probeWeights.js';
export { estimateCaptureBytes } from './core/probe/captureMemory.js';
export { LocalCubemapUniforms } from './core/probe/LocalCubemapUniforms.js';
export type { LocalCubemapState } from './core/probe/LocalCubemapUniforms.js';
export { boxContains, boxExitDistance, boxExitPoint, correctDirection } from './core/math/boxIntersection.js';
export type { ProxyBox } from './core/math/boxIntersection.js';
export { applyLocalCubemap, removeLocalCubemap, getLocalCubemap } from './webgl/material/applyLocalCubemap.js';
export type { LocalCubemapMaterialOptions, LocalCubemapMaterial } from './webgl/material/applyLocalCubemap.js';
export { registerLocalCubemapChunks, CHUNK_PREFIX } from './webgl/shaders/registry.js';
export { LocalCubemapHelper } from './core/helpers/LocalCubemapHelper.js';
export type { LocalCubemapHelperOptions, LocalCubemapHelperProbe, LocalCubemapHelperGroup } from './core/helpers/LocalCubemapHelper.js';
export { StereoReflector } from './webgl/xr/StereoReflector.js';
export type { StereoReflectorOptions, StereoReflectorInfo } from './webgl/xr/StereoReflector.js';
export { StereoReflectorMaterial } from './webgl/xr/StereoReflectorMaterial.js';
export type { ReflectorShader, StereoReflectorBlend, StereoReflectorMaterialParameters, StereoReflectorUniforms } from './webgl/xr/StereoReflectorMaterial.js';
export { onEyeCameras, getEyeIndex } from './webgl/xr/eyeCameras.js';
export type { EyeCamerasCallback } from './webgl/xr/eyeCameras.js';
export { mirrorCamera, obliqueNearPlane, reflectionMatrix, eyeSeesMirror } from './core/math/mirrorCamera.js';
export type { MirrorCameraMatrices } from './core/math/mirrorCamera.js';
export type { LocalCubemapShadowOptions } from './core/material/shadowLights.js';
export { LOCAL_CUBEMAP_POINT_LIGHT, LOCAL_CUBEMAP_SPOT_LIGHT, LOCAL_CUBEMAP_DIRECTIONAL_LIGHT } from './core/material/shadowLights.js';
export type { LocalCubemapRefractionOptions } from './core/material/refractionOptions.js';
export { refractDirection, refractRay, refractedLookup, schlickFresnel, dispersionIors, transmittance } from './core/math/refractionModels.js';
export type { RefractedRay } from './core/math/refractionModels.js';
export type { LocalCubemapLoadOptions, ToFilesOptions } from './webgl/probe/LocalCubemap.js';
export type { BakedFile, BakedRadiance, BakeFormat } from './webgl/probe/probeBake.js';
export type { LocalCubemapJSON, LocalCubemapGroupJSON } from './core/files/probeFile.js';
export { LocalCubemapError } from './core/errors.js';
export { LocalCubemapGLTFPlugin, applyGLTFLocalCubemaps } from './webgl/gltf/LocalCubemapGLTFPlugin.js';
export type { LocalCubemapGLTFPluginOptions, GLTFLocalCubemaps } from './webgl/gltf/LocalCubemapGLTFPlugin.js';
export { readProbeExtras, LOCAL_CUBEMAP_EXTRAS, LOCAL_CUBEMAP_EXTRAS_VERSION } from './core/gltf/probeExtras.js';
export type { GLTFProbeDescription } from './core/gltf/probeExtras.js';
export { MX_REFLECTION_PROBES } from './core/gltf/reflectionProbes.js';
