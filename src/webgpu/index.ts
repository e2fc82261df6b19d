/**
 * `three-local-cubemap/webgpu`: the package on `WebGPURenderer` and node materials (TSL), three r187
 * and later. Imports `three/webgpu` and `three/tsl`; the main entry (`three-local-cubemap`) never does.
 *
 * @module three-local-cubemap/webgpu
 */
export {
	localCubemapBoxExitDistance, localCubemapContainsBoxPoint, localCubemapCorrectDirection, localCubemapDirectionToBox,
	localCubemapExitDistance, localCubemapPointToBox, localCubemapSafeDirection,
} from './boxIntersectionNodes.js';
export { localCubemapProbeNodes, correctDirectionNode } from './probeNodes.js';
export type { LocalCubemapProbeNodes } from './probeNodes.js';
export { boxContains, boxExitDistance, boxExitPoint, correctDirection } from '../core/math/boxIntersection.js';
export type { ProxyBox } from '../core/math/boxIntersection.js';
export { LocalCubemapUniforms } from '../core/probe/LocalCubemapUniforms.js';
export type { LocalCubemapState } from '../core/probe/LocalCubemapUniforms.js';
export { LocalCubemap } from './LocalCubemap.js';
export type { LocalCubemapOptions, CaptureOptions, ProgressiveCaptureOptions, LocalCubemapEventMap } from './LocalCubemap.js';
export { applyLocalCubemap, removeLocalCubemap, getLocalCubemap, localCubemapMirrorLevel } from './applyLocalCubemap.js';
export type { LocalCubemapMaterialOptions, LocalCubemapNodeMaterial } from './applyLocalCubemap.js';
export { WEBGPU_MIN_REVISION } from './revision.js';
export { LocalCubemapGroup, GroupNodes, localCubemapInfluenceWeight } from './group/index.js';
export type { LocalCubemapGroupOptions } from './group/index.js';
export { MAX_PROBES_PER_MATERIAL } from '../core/probe/probeGroup.js';
export type { LocalCubemapGroupEventMap } from '../core/probe/probeGroup.js';
export { influenceWeight, influenceDistance, blendShares, sharesAt, probeOrder, compareProbeOrder } from '../core/math/probeWeights.js';
export type { InfluenceVolume, ProbeOrderKey, BlendShares } from '../core/math/probeWeights.js';
export { estimateCaptureBytes } from '../core/probe/captureMemory.js';
export { LocalCubemapHelper } from '../core/helpers/LocalCubemapHelper.js';
export type { LocalCubemapHelperOptions, LocalCubemapHelperProbe, LocalCubemapHelperGroup } from '../core/helpers/LocalCubemapHelper.js';
export { mirrorCamera, obliqueNearPlane, reflectionMatrix, eyeSeesMirror } from '../core/math/mirrorCamera.js';
export type { MirrorCameraMatrices } from '../core/math/mirrorCamera.js';
export { refractDirection, refractRay, refractedLookup, schlickFresnel, dispersionIors, transmittance } from '../core/math/refractionModels.js';
export type { RefractedRay } from '../core/math/refractionModels.js';
export { StereoReflector, onEyeCameras, reflectionViewIndex, stereoReflectionColor, createStereoReflectionUniforms } from './xr/index.js';
export type { StereoReflectorOptions, StereoReflectorInfo, StereoReflectionUniforms, StereoReflectorBlend, WebGPUEyeCamerasCallback } from './xr/index.js';
export {
	localCubemapFresnelMix, localCubemapRefractRay, localCubemapRefractedRadiance, localCubemapSchlickFresnel, localCubemapTransmittance,
} from './refraction/refractionNodes.js';
export type { RefractedRayNodes, RefractionNodes } from './refraction/refractionNodes.js';
export { localCubemapLookupRoughness, lookupRoughnessNode } from './distanceRoughnessNodes.js';
export { localCubemapShadowVisibility } from './shadow/shadowNodes.js';
export type { CoverageCubeNode } from './shadow/shadowNodes.js';
export { LocalCubemapError } from '../core/errors.js';
export { LocalCubemapGLTFPlugin, applyGLTFLocalCubemaps } from './gltf/LocalCubemapGLTFPlugin.js';
export type { LocalCubemapGLTFPluginOptions, GLTFLocalCubemaps } from './gltf/LocalCubemapGLTFPlugin.js';
export { readProbeExtras, LOCAL_CUBEMAP_EXTRAS, LOCAL_CUBEMAP_EXTRAS_VERSION } from '../core/gltf/probeExtras.js';
export type { GLTFProbeDescription } from '../core/gltf/probeExtras.js';
export { MX_REFLECTION_PROBES } from '../core/gltf/reflectionProbes.js';
