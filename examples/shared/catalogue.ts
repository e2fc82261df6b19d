// Every example, in the order the index lists them. The pixel tests walk this list too.
export interface ExampleEntry {
	/** Folder under examples/. */
	name: string;
	title: string;
	/** What it shows, in a few words: the line under its thumbnail on the index. */
	summary: string;
	/** The longer description of the index page. */
	description: string;
	/** Frames the pixel test renders before it compares. */
	testFrames: number;
	/** Share of pixels that may differ from the golden image. */
	pixelBudget: number;
	/** The pixel test's page size, when not the default 640×480. */
	viewport?: { width: number; height: number };
	/** How long the pixel test waits for the page's test frames, ms (default 90 s). */
	loadTimeout?: number;
	/**
	 * The baked probe files it loads by default (public/probes/<name>/…, written by `npm run bake`);
	 * ?capture captures them live instead. None: it captures live (no bake yet).
	 */
	baked?: string[];
	/** Other modes worth a link from the index (query strings), with what each shows. */
	modes?: Array<{ query: string; label: string }>;
}

export const EXAMPLES: ExampleEntry[] = [
	{
		name: 'ice-cave',
		title: 'The Ice Cave',
		summary: 'Soft cubemap shadows, glints, a per-eye frozen pool and shafts of light in one scene',
		description: 'The flagship demo: sunlight through the openings as soft cubemap shadows and shafts in the air, ridged ice walls with ' +
			'parallax-corrected glints, a frozen pool reflecting per eye, an ice statue, snow and fireflies, a fly-through and a side-by-side ' +
				'comparison with three.js; desktop and WebXR (?emulate for an emulated headset).',
		testFrames: 4,
		pixelBudget: 0.004,
		viewport: { width: 1280, height: 720 },
		// Start-up bakes the probe and compiles ~18 programs: on a shared CPU rasterizer that is slow.
		loadTimeout: 240_000,
		modes: [ { query: 'emulate', label: 'emulated headset' }, { query: 'split', label: 'side by side with three.js' } ],
	},
	{
		name: 'reflections',
		title: 'Parallax-corrected reflections',
		summary: 'Parallax-corrected reflections against three.js\'s plain envMap',
		description: 'A room with a reflective floor and spheres of several roughnesses; toggle the correction, move the probe, resize the box.',
		testFrames: 3,
		pixelBudget: 0.002,
		baked: [ 'probe/probe.json' ],
	},
	{
		name: 'stereo-reflections',
		title: 'Stereo reflections on a frozen lake',
		summary: 'A StereoReflector: the room from a cubemap, moving objects per eye',
		description: 'A StereoReflector in combined mode: the room from a local cubemap, moving objects from one planar pass per eye; ' +
			'VRButton, and ?emulate for an emulated headset showing both eyes.',
		testFrames: 3,
		pixelBudget: 0.002,
		baked: [ 'probe/probe.json' ],
		modes: [ { query: 'emulate', label: 'emulated headset' } ],
	},
	{
		name: 'shader-material',
		title: 'The chunks in a ShaderMaterial',
		summary: 'The GLSL chunks #included in a hand-written ShaderMaterial',
		description: 'A hand-written ShaderMaterial that #includes the registered localcubemap_* chunks.',
		testFrames: 2,
		pixelBudget: 0.002,
		baked: [ 'probe/probe.json' ],
	},
	{
		name: 'soft-shadows',
		title: 'Dynamic soft shadows',
		summary: 'Soft window shadows from the cubemap\'s alpha, a moving light',
		description: 'A room lit through a window by a moving light: soft shadows from the cubemap\'s alpha for the room, an ordinary shadow ' +
			'map for the moving objects; softness and both techniques in the panel.',
		testFrames: 3,
		pixelBudget: 0.002,
		baked: [ 'probe/probe.json' ],
	},
	{
		name: 'refraction',
		title: 'Refraction through local cubemaps',
		summary: 'Glass, water and a dispersive crystal refracting corrected cubemaps',
		description: 'A glass sphere, a water pool over a tiled floor and a dispersive crystal refract the room through corrected cubemaps, ' +
			'mixed with reflections by Fresnel; sliders for ior, thickness, dispersion and absorption.',
		testFrames: 2,
		pixelBudget: 0.002,
		baked: [ 'room/probe.json', 'pool/probe.json' ],
	},
	{
		name: 'house',
		title: 'A house of probes',
		summary: 'Four probes in one group, blended per pixel across the doorways',
		description: 'A probe per room in one LocalCubemapGroup: reflective floors and a wandering mirror ball blended per pixel across the ' +
			'doorways, soft window shadows per room, the LocalCubemapHelper on a toggle; desktop and WebXR (?emulate).',
		testFrames: 2,
		pixelBudget: 0.004,
		// Four probes captured on a CPU rasterizer.
		loadTimeout: 240_000,
		baked: [ 'group/group.json' ],
		modes: [ { query: 'emulate', label: 'emulated headset' } ],
	},
	{
		name: 'gltf',
		title: 'Probes from a glTF file',
		summary: 'A glTF scene whose rooms carry their probes as extras, read by the GLTFLoader plugin',
		description: 'house.glb, made from the house by scripts/make-gltf-house.mjs: each room\'s probe a box-shaped empty with C and ' +
			'the influence as child empties (docs/gltf.md). LocalCubemapGLTFPlugin makes the group, applyGLTFLocalCubemaps binds it; the ' +
				'probes are captured at start-up; the helper on a toggle (?helper).',
		testFrames: 2,
		pixelBudget: 0.004,
		loadTimeout: 240_000,
		modes: [ { query: 'helper', label: 'the probes (helper)' } ],
	},
	{
		name: 'webgpu',
		title: 'WebGPURenderer: reflections with node materials',
		summary: 'The same techniques on WebGPURenderer with node materials',
		description: 'The reflections room and the frozen lake (?scene=lake) on WebGPURenderer: node materials bound with ' +
			'three-local-cubemap/webgpu, a StereoReflector reflecting per eye in WebXR, both eyes in one multiview pass where the session grants ' +
				'it; ?emulate for an emulated headset.',
		testFrames: 3,
		pixelBudget: 0.002,
		modes: [ { query: 'scene=lake', label: 'the frozen lake' }, { query: 'scene=lake&emulate', label: 'the lake in an emulated headset' } ],
	},
];
