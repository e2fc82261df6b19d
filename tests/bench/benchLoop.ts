// What both benchmark pages (bench.ts: WebGLRenderer; benchWebGPU.ts: WebGPURenderer) share: the
// frame loop, the prepared variants, and the window.bench API bench.spec.ts drives.
import type { Texture } from 'three';
import { textureBytes, type FrameBudget } from '../../examples/ice-cave/budget.js';
import type { BenchVariant } from './variants.js';

export interface BenchRun {
	variant: string;
	/** Milliseconds per frame, one entry per repetition (each the mean of `frames` frames). */
	repetitions: number[];
	budget: FrameBudget;
	/** Spheres scene: the last frame in 8×8 blocks of mean RGB (0–255), row by row, to compare variants' images. */
	thumbnail?: number[];
	/** The scene stays prepared between rounds. */
	keep: boolean;
}

/** A variant's scene, warmed up, checked and counted, ready for timed frames. */
export interface Prepared {
	render(): void;
	budget: FrameBudget;
	thumbnail?: number[];
	dispose(): void;
}

export interface BenchPage {
	/** The renderer's animation loop (the XR session's, when presenting). */
	setAnimationLoop( frame: ( () => void ) | null ): void;
	/** Waits, inside the frame, until the GPU has really drawn it. */
	finishFrame(): void;
	/** The variant, or an Error when this page cannot run it. */
	variantFor( name: string ): BenchVariant;
	/** Builds, warms up, checks and counts the variant. */
	build( variant: BenchVariant ): Promise<Prepared>;
	/** Before a variant is prepared (e.g. enter the XR session). */
	beforePrepare?(): Promise<void>;
	xr: boolean;
}

export interface BenchApi {
	prepare( name: string ): Promise<void>;
	/** Untimed frames of a prepared variant (after every switch of variant: its programs and textures back in the caches). */
	warm( name: string, frames: number ): Promise<void>;
	run( name: string, frames: number, repetitions: number ): Promise<BenchRun>;
	release( name: string ): void;
	xr: boolean;
}

declare global {
	interface Window { bench: BenchApi }
}

/** Calls `frame` once per animation frame `count` times. */
export function eachFrame( page: Pick<BenchPage, 'setAnimationLoop'>, count: number, frame: () => void ): Promise<void> {

	return new Promise( ( resolve ) => {

		let n = 0;
		page.setAnimationLoop( () => {

			frame();
			if ( ++ n >= count ) {

				page.setAnimationLoop( null );
				resolve();

			}

		} );

	} );

}

/** GPU bytes of a probe's cube texture, from its first face's size (0 for a texture that is no cube of faces, e.g. a PMREM atlas). */
export function cubeTextureBytes( texture: Texture | null ): number {

	const face = ( texture?.image as Array<{ width: number }> | undefined )?.[ 0 ];
	return texture && face ? textureBytes( texture, face.width, face.width, 6 ) : 0;

}

/** A square canvas's last frame (read with readPixels, rows from the bottom) in 8×8 blocks of mean RGB. */
export function thumbnailOf( pixels: Uint8Array, width: number, height: number ): number[] {

	const block = 8, columns = Math.floor( width / block ), rows = Math.floor( height / block );
	const out: number[] = [];
	for ( let by = 0; by < rows; by ++ ) for ( let bx = 0; bx < columns; bx ++ ) {

		const sum = [ 0, 0, 0 ];
		for ( let y = 0; y < block; y ++ ) for ( let x = 0; x < block; x ++ ) {

			const i = ( ( by * block + y ) * width + bx * block + x ) * 4;
			for ( let c = 0; c < 3; c ++ ) sum[ c ] += pixels[ i + c ];

		}

		out.push( ...sum.map( ( v ) => v / ( block * block ) ) );

	}

	return out;

}

/**
 * Installs window.bench for `page`. The spheres scenes stay prepared between rounds: their set-up (capture, PMREM, compiles) costs far more
 * than the frames timed.
 */
export function installBench( page: BenchPage ): void {

	const prepared = new Map<string, Prepared>();

	async function prepare( name: string ): Promise<void> {

		const variant = page.variantFor( name );
		await page.beforePrepare?.();
		if ( ! prepared.has( name ) ) prepared.set( name, await page.build( variant ) );

	}

	async function run( name: string, frames: number, repetitions: number ): Promise<BenchRun> {

		const variant = page.variantFor( name );
		const ready = prepared.get( name );
		if ( ! ready ) throw new Error( `variant ${name}: call bench.prepare() first` );

		const results: number[] = [];
		for ( let r = 0; r < repetitions; r ++ ) {

			let total = 0;
			await eachFrame( page, frames, () => {

				const start = performance.now();
				ready.render();
				page.finishFrame();
				total += performance.now() - start;

			} );
			results.push( total / frames );

		}

		return { variant: name, repetitions: results, budget: ready.budget, thumbnail: ready.thumbnail, keep: variant.spheres !== undefined };

	}

	async function warm( name: string, frames: number ): Promise<void> {

		const ready = prepared.get( name );
		if ( ! ready ) throw new Error( `variant ${name}: call bench.prepare() first` );
		await eachFrame( page, frames, () => {

			ready.render();
			page.finishFrame();

		} );

	}

	function release( name: string ): void {

		const ready = prepared.get( name );
		if ( ! ready || page.variantFor( name ).spheres !== undefined ) return;
		ready.dispose();
		prepared.delete( name );

	}

	window.bench = { prepare, warm, run, release, xr: page.xr };

}
