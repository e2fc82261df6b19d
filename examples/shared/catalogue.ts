// Every example, in the order the index lists them. The pixel tests walk this list too.
export interface ExampleEntry {
	/** Folder under examples/. */
	name: string;
	title: string;
	/** One line for the index page. */
	description: string;
	/** Frames the pixel test renders before it compares. */
	testFrames: number;
	/** Share of pixels that may differ from the golden image. */
	pixelBudget: number;
	/** The pixel test's page size, when not the default 640×480. */
	viewport?: { width: number; height: number };
	/** How long the pixel test waits for the page's test frames, ms (default 90 s). */
	loadTimeout?: number;
}

export const EXAMPLES: ExampleEntry[] = [
	{
		name: 'ice-cave',
		title: 'The Ice Cave',
		description: 'The flagship demo: sunlight through the openings as soft cubemap shadows and shafts in the air, ridged ice walls with ' +
			'parallax-corrected glints, a frozen pool reflecting per eye, an ice statue, snow and fireflies, a fly-through and a side-by-side ' +
				'comparison with three.js; desktop and WebXR (?emulate for an emulated headset).',
		testFrames: 4,
		pixelBudget: 0.004,
		viewport: { width: 1280, height: 720 },
		// Start-up bakes the probe and compiles ~18 programs: on a shared CPU rasterizer that is slow.
		loadTimeout: 240_000,
	},
	{
		name: 'reflections',
		title: 'Parallax-corrected reflections',
		description: 'A room with a reflective floor and spheres of several roughnesses; toggle the correction, move the probe, resize the box.',
		testFrames: 3,
		pixelBudget: 0.002,
	},
	{
		name: 'stereo-reflections',
		title: 'Stereo reflections on a frozen lake',
		description: 'A StereoReflector in combined mode: the room from a local cubemap, moving objects from one planar pass per eye; ' +
			'VRButton, and ?emulate for an emulated headset showing both eyes.',
		testFrames: 3,
		pixelBudget: 0.002,
	},
	{
		name: 'shader-material',
		title: 'The chunks in a ShaderMaterial',
		description: 'A hand-written ShaderMaterial that #includes the registered localcubemap_* chunks.',
		testFrames: 2,
		pixelBudget: 0.002,
	},
	{
		name: 'soft-shadows',
		title: 'Dynamic soft shadows',
		description: 'A room lit through a window by a moving light: soft shadows from the cubemap\'s alpha for the room, an ordinary shadow ' +
			'map for the moving objects; softness and both techniques in the panel.',
		testFrames: 3,
		pixelBudget: 0.002,
	},
	{
		name: 'refraction',
		title: 'Refraction through local cubemaps',
		description: 'A glass sphere, a water pool over a tiled floor and a dispersive crystal refract the room through corrected cubemaps, ' +
			'mixed with reflections by Fresnel; sliders for ior, thickness, dispersion and absorption.',
		testFrames: 2,
		pixelBudget: 0.002,
	},
	{
		name: 'house',
		title: 'A house of probes',
		description: 'A probe per room in one LocalCubemapGroup: reflective floors and a wandering mirror ball blended per pixel across the ' +
			'doorways, soft window shadows per room, the LocalCubemapHelper on a toggle; desktop and WebXR (?emulate).',
		testFrames: 2,
		pixelBudget: 0.004,
		// Four probes captured on a CPU rasterizer.
		loadTimeout: 240_000,
	},
	{
		name: 'webgpu',
		title: 'WebGPURenderer: reflections with node materials',
		description: 'The reflections room and the frozen lake (?scene=lake) on WebGPURenderer: node materials bound with ' +
			'three-local-cubemap/webgpu, a StereoReflector reflecting per eye in WebXR, both eyes in one multiview pass where the session grants ' +
				'it; ?emulate for an emulated headset.',
		testFrames: 3,
		pixelBudget: 0.002,
	},
];
