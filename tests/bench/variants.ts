// The benchmark's variants: one scene (the Ice Cave), techniques swapped one at a time.
import type { CaveTechniques } from '../../examples/ice-cave/cave.js';

export interface BenchVariant {
	name: string;
	/** What the row of the table says. */
	label: string;
	techniques: CaveTechniques;
	/** Emulated WebXR session, both eyes. */
	xr: boolean;
	/** Everything casts into the lantern's cube shadow map, re-rendered every frame. */
	pointLightShadowMap?: boolean;
	/** The variant this one is divided by in the ratio table. */
	baseline: string;
	/** A glass sphere in view: local-cubemap refraction, or three.js's MeshPhysicalMaterial transmission. */
	glass?: 'localRefraction' | 'threeTransmission';
}

const none: CaveTechniques = { reflections: 'plain', cubemapShadows: false, shadowMaps: 'none', pool: 'none' };

export const VARIANTS: BenchVariant[] = [
	{ name: 'baseline', label: 'baseline: plain envMap, no shadows', techniques: none, xr: false, baseline: 'baseline' },
	{ name: 'local-reflections', label: 'local cubemap reflections', techniques: { ...none, reflections: 'local' }, xr: false, baseline: 'baseline' },
	{ name: 'local-reflections-shadows', label: 'local reflections + cubemap soft shadows', techniques: { ...none, reflections: 'local', cubemapShadows: true }, xr: false, baseline: 'baseline' },
	{ name: 'cube-camera', label: 'instead: CubeCamera re-captured every frame', techniques: { ...none, reflections: 'cubeCamera' }, xr: false, baseline: 'baseline' },
	{ name: 'three-reflector', label: "instead: three.js's Reflector for the pool", techniques: { ...none, pool: 'threeReflector' }, xr: false, baseline: 'baseline' },
	{ name: 'point-shadow-map', label: 'instead: point light shadow map every frame', techniques: { ...none, shadowMaps: 'sunAndPointLight' }, xr: false, pointLightShadowMap: true, baseline: 'baseline' },
	{ name: 'stereo-reflector-mono', label: 'StereoReflector (full mirror), mono', techniques: { ...none, pool: 'mirror' }, xr: false, baseline: 'baseline' },
	// The same glass sphere both ways: the ratio of the two rows is what the refraction saves.
	{ name: 'glass-three-transmission', label: "glass sphere: three.js's MeshPhysicalMaterial transmission", techniques: none, xr: false, glass: 'threeTransmission', baseline: 'baseline' },
	{ name: 'glass-local-refraction', label: 'glass sphere: local cubemap refraction (transmission pass replaced)', techniques: none, xr: false, glass: 'localRefraction', baseline: 'baseline' },
	{ name: 'xr-baseline', label: 'XR baseline: both eyes, no pool', techniques: none, xr: true, baseline: 'xr-baseline' },
	{ name: 'xr-stereo-reflector', label: 'XR: StereoReflector (full mirror), both eyes', techniques: { ...none, pool: 'mirror' }, xr: true, baseline: 'xr-baseline' },
	{ name: 'xr-three-reflector', label: "XR: three.js's Reflector", techniques: { ...none, pool: 'threeReflector' }, xr: true, baseline: 'xr-baseline' },
	// Same scene as the full mirror but for the pool's mode: the static cave from the probe.
	{ name: 'xr-combined', label: 'XR: StereoReflector combined (probe + dynamic layer)', techniques: { ...none, pool: 'combined' }, xr: true, baseline: 'xr-baseline' },
];
