// The per-eye reflections of one mirror: each eye's camera, render target and texture matrix,
// from creation to teardown. Made on an eye's first pass, sized to the eye each pass, trimmed when
// leaving XR (one eye again), plus one for cameras the per-eye hook has not seen.
import {
	HalfFloatType, Matrix4, OrthographicCamera, PerspectiveCamera, Vector2, WebGLRenderTarget,
	type Camera, type Vector4, type WebGLRenderer,
} from 'three';
import type { MirrorCameraMatrices } from '../../core/math/mirrorCamera.js';
import { posedByMatrices } from '../../core/xr/mirrorPose.js';

/** One eye's reflection: its camera, target and texture matrix. */
export interface EyeReflection {
	camera: PerspectiveCamera | OrthographicCamera;
	target: WebGLRenderTarget;
	matrices: MirrorCameraMatrices;
}

/** How large the textures are: a fixed size, or a share of each eye's viewport. */
export interface EyeTextureSize {
	fixed: Vector2 | null;
	scale: number;
	samples: number;
}

/** Hook runs a fallback may go unused before it is freed. */
const FALLBACK_LIFETIME = 2;
const _size = new Vector2();

function isOrthographic( camera: Camera ): boolean {

	return ( camera as { isOrthographicCamera?: boolean } ).isOrthographicCamera === true;

}

/** A camera of `eye`'s kind (perspective when null), posed from matrices, and its matrices. */
function poseFor( eye: Camera | null, textureMatrix: Matrix4 ): Pick<EyeReflection, 'camera' | 'matrices'> {

	return posedByMatrices( eye !== null && isOrthographic( eye ) ? new OrthographicCamera() : new PerspectiveCamera(), textureMatrix );

}

export class EyeReflections {

	/** The reflection of the eye being drawn, or last drawn. */
	current: EyeReflection | null = null;

	private readonly size: EyeTextureSize;
	/** Per eye index; an eye that never saw the mirror has none yet. */
	private readonly eyes: Array<EyeReflection | undefined> = [];
	/** For a camera the hook has not seen (the first frame, another mirror's pass). */
	private fallbackEye: EyeReflection | null = null;
	private fallbackUsedAt = 0;
	private runs = 0;

	constructor( size: EyeTextureSize ) {

		this.size = size;

	}

	/** Eye `index`'s reflection, or undefined before its first pass. */
	peek( index: number ): EyeReflection | undefined {

		return this.eyes[ index ];

	}

	/** Eye `index`'s reflection, made on first use with a camera of `eye`'s kind (any kind when null). */
	eye( index: number, eye: Camera | null ): EyeReflection {

		const reflection = this.eyes[ index ] ??= this.create( eye );
		if ( eye !== null ) this.matchKind( reflection, eye );
		return reflection;

	}

	/** The reflection for a camera the hook has not seen; shared by all such cameras, freed when unused. */
	fallback( eye: Camera ): EyeReflection {

		this.fallbackUsedAt = this.runs;
		const reflection = this.fallbackEye ??= this.create( eye );
		this.matchKind( reflection, eye );
		return reflection;

	}

	/** At the start of each hook run: the eyes beyond `count` go (leaving XR), and an unused fallback. */
	begin( count: number ): void {

		this.runs ++;
		if ( this.fallbackEye !== null && this.runs - this.fallbackUsedAt > FALLBACK_LIFETIME ) {

			this.release( this.fallbackEye );
			this.fallbackEye = null;

		}

		while ( this.eyes.length > count ) {

			const reflection = this.eyes.pop();
			if ( reflection ) this.release( reflection ); // an eye never seen leaves a hole

		}

	}

	/** Sizes `reflection`'s target for `eye`: the fixed size, or the eye's viewport (or the current target, the canvas) scaled. */
	resize( renderer: WebGLRenderer, eye: Camera, reflection: EyeReflection ): void {

		const { fixed, scale } = this.size;
		if ( fixed ) _size.copy( fixed );
		else {

			const viewport = ( eye as { viewport?: Vector4 } ).viewport;
			const current = renderer.getRenderTarget();
			if ( viewport !== undefined ) _size.set( viewport.z, viewport.w );
			else if ( current !== null ) _size.set( current.width, current.height );
			else renderer.getDrawingBufferSize( _size );
			_size.set( Math.max( 1, Math.round( _size.x * scale ) ), Math.max( 1, Math.round( _size.y * scale ) ) );

		}

		const target = reflection.target;
		if ( target.width !== _size.x || target.height !== _size.y ) target.setSize( _size.x, _size.y );

	}

	/** Frees every target. */
	dispose(): void {

		for ( const reflection of this.eyes ) if ( reflection ) this.release( reflection );
		this.eyes.length = 0;
		if ( this.fallbackEye !== null ) this.release( this.fallbackEye );
		this.fallbackEye = null;

	}

	private create( eye: Camera | null ): EyeReflection {

		const { fixed, samples } = this.size;
		const target = new WebGLRenderTarget( fixed?.x ?? 1, fixed?.y ?? 1, { type: HalfFloatType, samples } );
		target.texture.name = 'StereoReflector';
		return { ...poseFor( eye, new Matrix4() ), target };

	}

	/** An orthographic eye needs an orthographic reflection camera (three's shaders read isOrthographic), and back. */
	private matchKind( reflection: EyeReflection, eye: Camera ): void {

		if ( isOrthographic( eye ) === isOrthographic( reflection.camera ) ) return;
		Object.assign( reflection, poseFor( eye, reflection.matrices.textureMatrix ) );

	}

	/** The one teardown, for dispose, trimming and the fallback's expiry. */
	private release( reflection: EyeReflection ): void {

		reflection.target.dispose();
		if ( this.current === reflection ) this.current = null;

	}

}
