import { Vector2, type BufferGeometry, type ColorRepresentation, type Layers } from 'three';
import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';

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
	/**
	 * A fixed texture size per eye, in pixels (fractional sizes are floored, as WebGL does with
	 * three's). Default 512 (three's), unless `resolutionScale`.
	 */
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

/** The options every entry's StereoReflector takes; each adds its own (WebGL: `samples`, `shader`). */
export const REFLECTOR_OPTION_KEYS = [
	'color', 'tint', 'blend', 'textureWidth', 'textureHeight', 'resolutionScale', 'clipBias', 'multisample', 'layers', 'probe',
] as const;

/** three's Reflector's texture size per side when none is given. */
const DEFAULT_TEXTURE_SIZE = 512;
const BLENDS: readonly unknown[] = [ 'overlay', 'multiply' ] satisfies StereoReflectorBlend[];

/** What differs between the entries' reflectors: the error prefix, the option keys, the MSAA default. */
export interface ReflectorEntry {
	where: string;
	/** Every option key the entry takes (REFLECTOR_OPTION_KEYS and its own). */
	keys: readonly string[];
	/** MSAA samples when none are given. */
	multisample: number;
}

/** A reflector's options, checked, with the entry's defaults. */
export interface ResolvedReflectorOptions {
	/** The texture size per eye, or null: `resolutionScale` of each eye's viewport. */
	fixedSize: Vector2 | null;
	resolutionScale: number;
	samples: number;
	/** The colour given (`color`, or `tint`), or undefined for three's 0x7F7F7F. */
	color: ColorRepresentation | undefined;
	/** The blend given (`multiply` with `tint`), or undefined for three's overlay. */
	blend: StereoReflectorBlend | undefined;
	clipBias: number;
	/** What the passes render; null: each eye's own layers. */
	layers: Layers | null;
}

/** What the resolver reads: the shared options, the MSAA samples and the WebGL entry's alias of them. */
type OptionsRead = ReflectorOptions & { multisample?: number; samples?: number };

/**
 * Checks the geometry and the options of `new StereoReflector( geometry, options )` on either entry,
 * before anything is made (a refused constructor builds nothing), and applies the entry's defaults.
 */
export function resolveReflectorOptions( entry: ReflectorEntry, geometry: unknown, options: unknown ): ResolvedReflectorOptions {

	const { where } = entry;
	if ( geometry !== undefined && ( ! geometry || ( geometry as BufferGeometry ).isBufferGeometry !== true ) ) {

		fail( where, `geometry must be a THREE.BufferGeometry, got ${describeValue( geometry )}` );

	}

	if ( options === null || typeof options !== 'object' ) fail( where, `options must be an object, got ${describeValue( options )}` );
	assertKnownKeys( where, 'options', options, entry.keys );

	const read = options as OptionsRead;
	const clipBias = read.clipBias ?? 0;
	if ( typeof clipBias !== 'number' || ! Number.isFinite( clipBias ) ) {

		fail( where, `clipBias must be a finite number, got ${describeValue( read.clipBias )}` );

	}

	if ( read.layers !== undefined && ( ! read.layers || ( read.layers as Layers ).mask === undefined ) ) {

		fail( where, `layers must be a THREE.Layers, got ${describeValue( read.layers )}` );

	}

	return {
		...textureSize( where, read ),
		samples: multisample( where, read, entry.multisample ),
		...colorAndBlend( where, read ),
		clipBias,
		layers: read.layers ?? null,
	};

}

/** A texture side: a positive number, floored (WebGL truncates three's fractional sizes the same way). */
function textureSide( where: string, name: string, value: unknown ): number {

	if ( typeof value !== 'number' || ! Number.isFinite( value ) || Math.floor( value ) < 1 ) {

		fail( where, `${name} must be a number of pixels, at least 1, got ${describeValue( value )}` );

	}

	return Math.floor( value );

}

function textureSize( where: string, options: OptionsRead ): Pick<ResolvedReflectorOptions, 'fixedSize' | 'resolutionScale'> {

	const { textureWidth, textureHeight, resolutionScale } = options;
	if ( resolutionScale !== undefined ) {

		const fixed = textureWidth !== undefined || textureHeight !== undefined;
		if ( fixed ) fail( where, 'give resolutionScale or textureWidth/textureHeight, not both' );
		if ( typeof resolutionScale !== 'number' || ! ( resolutionScale > 0 ) || ! Number.isFinite( resolutionScale ) ) {

			fail( where, `resolutionScale must be a positive number, got ${describeValue( resolutionScale )}` );

		}

		return { fixedSize: null, resolutionScale };

	}

	// As three's Reflector: a side not given is 512.
	const width = textureSide( where, 'textureWidth', textureWidth ?? DEFAULT_TEXTURE_SIZE );
	const height = textureSide( where, 'textureHeight', textureHeight ?? DEFAULT_TEXTURE_SIZE );
	return { fixedSize: new Vector2( width, height ), resolutionScale: 1 };

}

function multisample( where: string, options: OptionsRead, fallback: number ): number {

	const { multisample: value, samples } = options;
	if ( value !== undefined && samples !== undefined && value !== samples ) {

		fail( where, `multisample (${describeValue( value )}) and its alias samples (${describeValue( samples )}) disagree: give one` );

	}

	const chosen = value ?? samples ?? fallback;
	if ( typeof chosen !== 'number' || ! Number.isInteger( chosen ) || chosen < 0 ) {

		fail( where, `${value !== undefined ? 'multisample' : 'samples'} must be a non-negative integer, got ${describeValue( chosen )}` );

	}

	return chosen;

}

/** The colour and blend from `color`, `tint` and `blend`. */
function colorAndBlend( where: string, options: OptionsRead ): Pick<ResolvedReflectorOptions, 'color' | 'blend'> {

	const { color, tint, blend } = options;
	if ( blend !== undefined && ! BLENDS.includes( blend ) ) {

		fail( where, `blend must be 'overlay' or 'multiply', got ${describeValue( blend )}` );

	}

	if ( tint === undefined ) return { color, blend };
	if ( color !== undefined ) fail( where, 'give color (blended by overlay, as three\'s Reflector) or tint (multiplied), not both' );
	if ( blend === 'overlay' ) fail( where, 'tint multiplies the reflection; with blend \'overlay\' give color instead' );
	return { color: tint, blend: 'multiply' };

}
