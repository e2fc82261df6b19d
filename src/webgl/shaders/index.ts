// The GLSL chunks as strings (the `three-local-cubemap/shaders` entry), one per file in shaders/,
// in one module per capability (registry.ts registers each with the binding that needs it).
export * from './reflectionChunks.js';
export * from './shadowChunks.js';
export * from './groupChunks.js';
export * from './refractionChunks.js';
export * from './stereoReflectorChunks.js';
