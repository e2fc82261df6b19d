export { LocalCubemap } from './probe/LocalCubemap.js';
export type { LocalCubemapOptions, CaptureOptions } from './probe/LocalCubemap.js';
export { LocalCubemapUniforms } from './probe/LocalCubemapUniforms.js';
export type { LocalCubemapState } from './probe/LocalCubemapUniforms.js';
export { boxContains, boxExitDistance, boxExitPoint, correctDirection } from './probe/boxIntersection.js';
export type { ProxyBox } from './probe/boxIntersection.js';
export { applyLocalCubemap, removeLocalCubemap, getLocalCubemap } from './material/applyLocalCubemap.js';
export type { LocalCubemapMaterialOptions } from './material/applyLocalCubemap.js';
export { registerLocalCubemapChunks, CHUNK_PREFIX } from './material/chunks.js';
