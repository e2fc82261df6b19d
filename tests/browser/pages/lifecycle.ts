// Programs, memory and renderer state around probes and materials, on a real WebGL2 context; the
// scenarios live in ./lifecycle/ (the spec is tests/browser/lifecycle.spec.ts).
import { programScenarios } from './lifecycle/programs.js';
import { resourceScenarios } from './lifecycle/resources.js';

const api = { ...programScenarios, ...resourceScenarios };

declare global {
	interface Window { lifecycle: typeof api }
}

window.lifecycle = api;
document.title = 'ready';
