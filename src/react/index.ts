/**
 * `three-local-cubemap/react`: the main entry's probes, groups, material bindings, helper and
 * stereo reflector as React Three Fiber components (react 19, @react-three/fiber 9; WebGLRenderer).
 *
 * @module three-local-cubemap/react
 */
export { LocalCubemap } from './LocalCubemap.js';
export type { LocalCubemapProps } from './LocalCubemap.js';
export { LocalCubemapGroup } from './LocalCubemapGroup.js';
export type { LocalCubemapGroupProps } from './LocalCubemapGroup.js';
export { useLocalCubemapMaterial } from './useLocalCubemapMaterial.js';
export type { LocalCubemapMaterialProps } from './useLocalCubemapMaterial.js';
export { LocalCubemapHelper } from './LocalCubemapHelper.js';
export type { LocalCubemapHelperProps } from './LocalCubemapHelper.js';
export { StereoReflector } from './StereoReflector.js';
export type { StereoReflectorProps } from './StereoReflector.js';
export { useProbeScope as useLocalCubemapScope } from './context.js';
export type { ProbeScope as LocalCubemapScope } from './context.js';
export type { VectorProp, BoxProp } from './props.js';
