import type { ColorRepresentation, Layers } from 'three';

/** How a reflector's `color` combines with the reflection: `overlay` (three's Reflector) or `multiply`. */
export type StereoReflectorBlend = 'overlay' | 'multiply';

/**
 * The options both entries' StereoReflector take, with three's `Reflector` names, meanings and
 * defaults. Each entry adds its `probe` type, its `multisample` default and (WebGL) `shader`.
 */
export interface ReflectorOptions {
	/** Blended with the reflection by overlay, as three's Reflector does. Default 0x7F7F7F (three's). */
	color?: ColorRepresentation;
	/** Multiplies the reflection instead (the colour of the ice, the water): `color` with `blend: 'multiply'`. */
	tint?: ColorRepresentation;
	/** How `color` combines with the reflection: `overlay` (default, three's) or `multiply`. */
	blend?: StereoReflectorBlend;
	/** A fixed texture size per eye, in pixels (fractional sizes are floored, as WebGL does with three's). Default 512 (three's), unless `resolutionScale`. */
	textureWidth?: number;
	textureHeight?: number;
	/** Texture size as a share of each eye's viewport instead of a fixed size. */
	resolutionScale?: number;
	/** Moves the oblique near plane off the mirror, against seams where objects touch it. Default 0. */
	clipBias?: number;
	/**
	 * The layers the reflection passes render. Default: each eye's own layers. With a probe, give the
	 * dynamic objects' layer here (and enable it on the lights that should light them).
	 */
	layers?: Layers;
}
