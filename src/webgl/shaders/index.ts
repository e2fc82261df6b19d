/**
 * `three-local-cubemap/shaders`: the GLSL chunks as strings, one per file in `shaders/`, for
 * hand-written `ShaderMaterial`s (`registerLocalCubemapChunks()` puts them into `THREE.ShaderChunk`).
 * One module per capability: the registry registers each with the binding that needs it.
 *
 * @module three-local-cubemap/shaders
 */
export * from './reflectionChunks.js';
export * from './shadowChunks.js';
export * from './groupChunks.js';
export * from './refractionChunks.js';
export * from './stereoReflectorChunks.js';
