import {
	BackSide, BoxGeometry, CubeCamera, LinearMipmapLinearFilter, Mesh, NoBlending, Scene, ShaderMaterial,
	UnsignedByteType, WebGLCubeRenderTarget, type Texture, type WebGLRenderer,
} from 'three';
import { COVERAGE_COPY_SHADER } from '../shaders/programs.js';

/**
 * The cube the shadow lookups sample: an 8-bit copy of the probe cubemap's alpha (coverage), in
 * every channel, with its own mipmaps. Filtering the half-float RGBA cubemap instead made the
 * lookup several times dearer (SwiftShader) and moves twice the bytes (mobile GPUs); coverage
 * needs no more than 8 bits. Same size and orientation as the source (a render target).
 */
export class CoverageCube {

	readonly target: WebGLCubeRenderTarget;
	private readonly scene = new Scene();
	private readonly camera: CubeCamera;
	private readonly material: ShaderMaterial;
	private readonly geometry = new BoxGeometry( 2, 2, 2 );

	constructor( size: number ) {

		this.target = new WebGLCubeRenderTarget( size, { type: UnsignedByteType, generateMipmaps: true, minFilter: LinearMipmapLinearFilter } );
		this.target.texture.name = 'LocalCubemap coverage';
		this.material = new ShaderMaterial( {
			uniforms: { source: { value: null } },
			...COVERAGE_COPY_SHADER,
			side: BackSide,
			blending: NoBlending,
			depthTest: false,
			depthWrite: false,
			toneMapped: false,
		} );
		this.scene.add( new Mesh( this.geometry, this.material ) );
		this.camera = new CubeCamera( 0.1, 10, this.target );

	}

	get texture(): Texture {

		return this.target.texture;

	}

	/** Copies the alpha of `source` (a cube render target's texture of the same size) and rebuilds the mipmaps. */
	copy( renderer: WebGLRenderer, source: Texture, size: number ): void {

		if ( this.target.width !== size ) this.target.setSize( size, size );
		this.material.uniforms.source.value = source;
		try {

			this.camera.update( renderer, this.scene );

		} finally {

			this.material.uniforms.source.value = null;

		}

	}

	dispose(): void {

		this.target.dispose();
		this.material.dispose();
		this.geometry.dispose();

	}

}
