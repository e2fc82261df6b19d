// The benchmark's variants: two scenes (the Ice Cave; nine metal spheres in a checker room, see
// spheres.ts), techniques swapped one at a time.
import type { CaveTechniques } from '../../examples/ice-cave/cave.js';
import type { CostSwitch, SpheresTechnique } from './spheres.js';

export interface BenchVariant {
	name: string;
	/** What the row of the table says. */
	label: string;
	/** The Ice Cave's techniques; absent for a spheres variant. */
	techniques?: CaveTechniques;
	/** The spheres scene (512², its own page) with this technique on the spheres. */
	spheres?: SpheresTechnique;
	/**
	 * The renderer: WebGLRenderer with the main entry (default), or WebGPURenderer on its WebGL2 backend with three-local-cubemap/webgpu
	 * (spheres scene: plain, package, minimal and their -shadow kinds).
	 */
	renderer?: 'webgpu';
	/** Emulated WebXR session, both eyes. */
	xr: boolean;
	/** Everything casts into the lantern's cube shadow map, re-rendered every frame. */
	pointLightShadowMap?: boolean;
	/** A glass sphere in view: three's MeshPhysicalMaterial transmission, or this package's refraction of the probe. */
	glass?: 'transmission' | 'local-refraction';
	/** Test-only: pieces of the package's shader work switched off (spheres, WebGLRenderer), to find where its cost is. */
	without?: CostSwitch[];
	/** The variant this one is divided by in the ratio table: the first variant of its bench page. */
	baseline: string;
	/** The minimal reference this one is also divided by: the least its technique can cost. */
	reference?: string;
}

/** The package variant `of` with each set of pieces switched off (test-only rows of the diagnostic pages). */
function diagnostic( of: string, spheres: SpheresTechnique, reference: string, sets: CostSwitch[][] ): BenchVariant[] {

	return sets.map( ( without ) => ( {
		name: `${of}-without-${without.length > 3 ? 'all' : without.join( '+' )}`,
		label: `spheres: the package ${spheres === 'package' ? 'reflections' : '+ shadowed light'} without ${without.length > 3 ? 'every piece measured' : without.join( ', ' )} (test-only)`,
		spheres, without, xr: false, baseline: reference, reference,
	} ) );

}

const none: CaveTechniques = { reflections: 'plain', cubemapShadows: false, shadowMaps: 'none', pool: 'none' };

export const VARIANTS: BenchVariant[] = [
	{ name: 'baseline', label: 'baseline: plain envMap, no shadows', techniques: none, xr: false, baseline: 'baseline' },
	{ name: 'local-reflections', label: 'local cubemap reflections', techniques: { ...none, reflections: 'local' }, xr: false, baseline: 'baseline' },
	{ name: 'local-reflections-shadows', label: 'local reflections + cubemap soft shadows', techniques: { ...none, reflections: 'local', cubemapShadows: true }, xr: false, baseline: 'baseline' },
	{ name: 'cube-camera', label: 'instead: CubeCamera re-captured every frame', techniques: { ...none, reflections: 'cubeCamera' }, xr: false, baseline: 'baseline' },
	{ name: 'three-reflector', label: 'instead: three.js\'s Reflector for the pool', techniques: { ...none, pool: 'threeReflector' }, xr: false, baseline: 'baseline' },
	{ name: 'point-shadow-map', label: 'instead: point light shadow map every frame', techniques: { ...none, shadowMaps: 'sunAndPointLight' }, xr: false, pointLightShadowMap: true, baseline: 'baseline' },
	{ name: 'stereo-reflector-mono', label: 'StereoReflector (full mirror), mono', techniques: { ...none, pool: 'mirror' }, xr: false, baseline: 'baseline' },
	{ name: 'xr-baseline', label: 'XR baseline: both eyes, no pool', techniques: none, xr: true, baseline: 'xr-baseline' },
	{ name: 'xr-stereo-reflector', label: 'XR: StereoReflector (full mirror), both eyes', techniques: { ...none, pool: 'mirror' }, xr: true, baseline: 'xr-baseline' },
	{ name: 'xr-three-reflector', label: 'XR: three.js\'s Reflector', techniques: { ...none, pool: 'threeReflector' }, xr: true, baseline: 'xr-baseline' },
	// Same scene as the full mirror but for the pool's mode: the static cave from the probe.
	{ name: 'xr-combined', label: 'XR: StereoReflector combined (probe + dynamic layer)', techniques: { ...none, pool: 'combined' }, xr: true, baseline: 'xr-baseline' },
	// The same glass sphere in view: three's screen-space transmission pass vs the local cubemap's refraction.
	{ name: 'glass-three-transmission', label: 'glass sphere: three.js\'s MeshPhysicalMaterial transmission', techniques: none, glass: 'transmission', xr: false, baseline: 'baseline' },
	{ name: 'glass-local-refraction', label: 'glass sphere: local cubemap refraction (two interfaces)', techniques: none, glass: 'local-refraction', xr: false, baseline: 'baseline' },
	// The held-out scene: the package against minimal references written in spheres.ts.
	{ name: 'spheres-plain', label: 'spheres: three\'s plain envMap', spheres: 'plain', xr: false, baseline: 'spheres-plain' },
	{ name: 'spheres-minimal', label: 'spheres: minimal box correction (world AABB slab)', spheres: 'minimal', xr: false, baseline: 'spheres-plain' },
	{ name: 'spheres-package', label: 'spheres: this package\'s reflections', spheres: 'package', xr: false, baseline: 'spheres-plain', reference: 'spheres-minimal' },
	{ name: 'spheres-minimal-shadow', label: 'spheres: minimal correction + one minimal shadowed point light', spheres: 'minimal-shadow', xr: false, baseline: 'spheres-plain' },
	// Many probes: 1, 2 and 4 overlapping probes of one group (every probe fetched at every sphere
	// pixel) against one probe, and against a minimal blend of four written in spheres.ts.
	{ name: 'spheres-group-1', label: 'spheres: a group of 1 probe', spheres: 'group-1', xr: false, baseline: 'spheres-package' },
	{ name: 'spheres-group-2', label: 'spheres: a group of 2 overlapping probes', spheres: 'group-2', xr: false, baseline: 'spheres-package' },
	{ name: 'spheres-minimal-blend-4', label: 'spheres: minimal blend of 4 probes (world AABBs)', spheres: 'minimal-blend-4', xr: false, baseline: 'spheres-package' },
	{ name: 'spheres-group-4', label: 'spheres: a group of 4 overlapping probes', spheres: 'group-4', xr: false, baseline: 'spheres-package', reference: 'spheres-minimal-blend-4' },
	// The same spheres on WebGPURenderer (forceWebGL: the backend a headless browser and a WebXR
	// session get) with node materials bound by three-local-cubemap/webgpu, against TSL minimal
	// references written in spheresWebGPU.ts (the least the technique costs on this renderer).
	{ name: 'webgpu-spheres-plain', label: 'spheres on WebGPURenderer (WebGL2): three\'s plain envMap', spheres: 'plain', renderer: 'webgpu', xr: false, baseline: 'webgpu-spheres-plain' },
	{ name: 'webgpu-spheres-minimal', label: 'spheres on WebGPURenderer (WebGL2): minimal box correction (TSL, world AABB slab)', spheres: 'minimal', renderer: 'webgpu', xr: false, baseline: 'webgpu-spheres-plain' },
	{ name: 'webgpu-spheres-package', label: 'spheres on WebGPURenderer (WebGL2): three-local-cubemap/webgpu reflections', spheres: 'package', renderer: 'webgpu', xr: false, baseline: 'webgpu-spheres-plain', reference: 'webgpu-spheres-minimal' },
	{ name: 'webgpu-spheres-minimal-shadow', label: 'spheres on WebGPURenderer (WebGL2): minimal correction + one minimal shadowed point light (TSL)', spheres: 'minimal-shadow', renderer: 'webgpu', xr: false, baseline: 'webgpu-spheres-plain' },
	{ name: 'webgpu-spheres-package-shadow', label: 'spheres on WebGPURenderer (WebGL2): three-local-cubemap/webgpu reflections + one shadowed point light', spheres: 'package-shadow', renderer: 'webgpu', xr: false, baseline: 'webgpu-spheres-plain', reference: 'webgpu-spheres-minimal-shadow' },
	{ name: 'spheres-package-shadow', label: 'spheres: this package\'s reflections + one shadowed point light', spheres: 'package-shadow', xr: false, baseline: 'spheres-plain', reference: 'spheres-minimal-shadow' },
	// Test-only: the package with pieces of its work switched off (tests/bench/spheres.ts patches the compiled source).
	...diagnostic( 'spheres-package', 'package', 'spheres-minimal', [
		[ 'distance-roughness' ], [ 'direction-guard' ], [ 'exit-clamp', 'wall-fallback' ], [ 'distance-roughness', 'direction-guard', 'exit-clamp', 'wall-fallback' ],
	] ),
	...diagnostic( 'spheres-package-shadow', 'package-shadow', 'spheres-minimal-shadow', [
		[ 'light-matching' ], [ 'through-wall' ], [ 'coverage-flip', 'level-clamp' ],
		[ 'distance-roughness', 'direction-guard', 'exit-clamp', 'wall-fallback', 'light-matching', 'through-wall', 'coverage-flip', 'level-clamp' ],
	] ),
];

/**
 * What runs side by side: a page of at most four variants (more thrash SwiftShader's routine
 * cache), its first variant the baseline every other one is divided by, round by round. A variant
 * may sit on several pages (each its own measurement). `diagnostic` pages run only when named in
 * BENCH_PAGES: the package with one piece of its work switched off, to find where the cost is.
 */
export interface BenchPageSpec {
	name: string;
	variants: string[];
	diagnostic?: boolean;
}

export const BENCH_PAGES: BenchPageSpec[] = [
	{ name: 'cave-reflections', variants: [ 'baseline', 'local-reflections', 'local-reflections-shadows', 'cube-camera' ] },
	{ name: 'cave-instead', variants: [ 'baseline', 'three-reflector', 'point-shadow-map', 'stereo-reflector-mono' ] },
	{ name: 'cave-glass', variants: [ 'baseline', 'glass-three-transmission', 'glass-local-refraction' ] },
	{ name: 'cave-xr', variants: [ 'xr-baseline', 'xr-stereo-reflector', 'xr-three-reflector', 'xr-combined' ] },
	{ name: 'spheres-reflections', variants: [ 'spheres-plain', 'spheres-minimal', 'spheres-package' ] },
	{ name: 'spheres-shadow', variants: [ 'spheres-plain', 'spheres-minimal-shadow', 'spheres-package-shadow' ] },
	{ name: 'webgpu-reflections', variants: [ 'webgpu-spheres-plain', 'webgpu-spheres-minimal', 'webgpu-spheres-package' ] },
	{ name: 'webgpu-shadow', variants: [ 'webgpu-spheres-plain', 'webgpu-spheres-minimal-shadow', 'webgpu-spheres-package-shadow' ] },
	{ name: 'spheres-groups', variants: [ 'spheres-package', 'spheres-group-1', 'spheres-group-2' ] },
	{ name: 'spheres-blend-4', variants: [ 'spheres-package', 'spheres-minimal-blend-4', 'spheres-group-4' ] },
	// Where the one-probe cost goes: against the minimal reference, the package and the package with pieces off.
	{ name: 'cost-reflections-a', diagnostic: true, variants: [ 'spheres-minimal', 'spheres-package', 'spheres-package-without-all', 'spheres-package-without-distance-roughness' ] },
	{ name: 'cost-reflections-b', diagnostic: true, variants: [ 'spheres-minimal', 'spheres-package', 'spheres-package-without-direction-guard', 'spheres-package-without-exit-clamp+wall-fallback' ] },
	{ name: 'cost-shadow-a', diagnostic: true, variants: [ 'spheres-minimal-shadow', 'spheres-package-shadow', 'spheres-package-shadow-without-all', 'spheres-package-shadow-without-light-matching' ] },
	{ name: 'cost-shadow-b', diagnostic: true, variants: [ 'spheres-minimal-shadow', 'spheres-package-shadow', 'spheres-package-shadow-without-through-wall', 'spheres-package-shadow-without-coverage-flip+level-clamp' ] },
];

/** The pages that hold `name`. */
export function pagesOf( name: string ): BenchPageSpec[] {

	return BENCH_PAGES.filter( ( p ) => p.variants.includes( name ) );

}
