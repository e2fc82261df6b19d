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
}

export const EXAMPLES: ExampleEntry[] = [
	{
		name: 'ice-cave',
		title: 'The Ice Cave',
		description: 'The flagship demo: sunlight through openings as soft cubemap shadows, icy reflections, a frozen pool reflecting per eye; desktop and WebXR (?emulate for an emulated headset).',
		testFrames: 4,
		pixelBudget: 0.004,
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
		description: 'A StereoReflector in combined mode: the room from a local cubemap, moving objects from one planar pass per eye; VRButton, and ?emulate for an emulated headset showing both eyes.',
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
		description: 'A room lit through a window by a moving light: soft shadows from the cubemap\'s alpha for the room, an ordinary shadow map for the moving objects; softness and both techniques in the panel.',
		testFrames: 3,
		pixelBudget: 0.002,
	},
	{
		name: 'house',
		title: 'A house of probes',
		description: 'A probe per room in one LocalCubemapGroup: reflective floors and a wandering mirror ball blended per pixel across the doorways, soft window shadows per room, the LocalCubemapHelper on a toggle; desktop and WebXR (?emulate).',
		testFrames: 2,
		pixelBudget: 0.004,
	},
];
