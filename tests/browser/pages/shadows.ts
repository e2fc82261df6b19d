// Soft shadows from the local cubemap on a real WebGL2 context; the scenarios live in ./shadows/,
// one file per kind (the spec is tests/browser/shadows.spec.ts).
import { windowOracleScenarios } from './shadows/windowOracle.js';
import { lightScenarios } from './shadows/lights.js';
import { shaderMaterialScenarios } from './shadows/shaderMaterial.js';
import { cubemapScenarios } from './shadows/cubemaps.js';
import { groupShadowScenarios } from './shadows/group.js';

export type { FloorType } from './shadows/lab.js';

const api = { ...windowOracleScenarios, ...lightScenarios, ...shaderMaterialScenarios, ...cubemapScenarios, ...groupShadowScenarios };

declare global {
	interface Window { shadowLab: typeof api }
}

window.shadowLab = api;
