// Probe groups on WebGPURenderer: the group (shared bookkeeping with the main entry), its TSL blend,
// and the binding applyLocalCubemap uses. src/webgpu/index.ts re-exports these.
export { LocalCubemapGroup, type LocalCubemapGroupOptions } from './LocalCubemapGroup.js';
export { GroupNodes, localCubemapInfluenceWeight } from './groupNodes.js';
