// three-local-cubemap/webgpu's LocalCubemapGLTFPlugin (the cases: gltfProbeCases.ts), three r187+.
import { REVISION } from 'three';
import { describe } from 'vitest';
import { describeGLTFPlugin } from './gltfProbeCases.js';

// Loaded only where it can load: r170's three/webgpu build needs browser globals at import.
const MODERN = Number( REVISION ) >= 187;
const WebGPU = MODERN ? await import( 'three-local-cubemap/webgpu' ) : null;

describe.runIf( MODERN )( 'three r187+', () => describeGLTFPlugin( 'three-local-cubemap/webgpu', WebGPU as never,
	'LocalCubemapGLTFPlugin (WebGPU)' ) );
