import {
	Color, CubeCamera, CubeRenderTarget, LinearFilter, LinearMipmapLinearFilter, MeshBasicNodeMaterial, UnsignedByteType,
	type Layers, type Material, type Mesh, type Object3D, type Texture, type Vector3, type WebGPURenderer,
} from 'three/webgpu';

/** What a coverage bake reads of its probe. */
export interface CoverageSource {
	readonly position: Vector3;
	readonly near: number;
	readonly far: number;
}

type Maps = Material & { map?: Texture | null; alphaMap?: Texture | null };

/** What of a material decides its coverage; a change of what is structural rebuilds its stand-in. */
function coverageKey( material: Maps ): string {

	return `${!! material.map}|${!! material.alphaMap}|${material.alphaTest > 0}|${material.transparent}|${material.alphaHash}`;

}

/**
 * The soft shadows' coverage cube on WebGPURenderer, the twin of the WebGL entry's alpha pass and
 * coverage copy (src/webgl/probe/capture.ts, coverageCube.ts): the scene rendered from C once more, each
 * mesh's material swapped for a black stand-in that keeps what decides its alpha (opacity, map and
 * alphaMap alpha, alphaTest, alphaHash, transparency, side), over a background of alpha 0, into an
 * 8-bit cube with mipmaps: alpha = coverage. WebGPURenderer has no colour-mask lock over the
 * materials as the WebGL entry uses, hence the stand-ins. Owns what it makes.
 */
export class NodeCoverageCapture {

	readonly target: CubeRenderTarget;
	private cubeCamera: CubeCamera | null = null;
	private readonly standIns = new Map<Material, { key: string; material: MeshBasicNodeMaterial }>();

	constructor( resolution: number ) {

		this.target = new CubeRenderTarget( resolution,
			{ type: UnsignedByteType, generateMipmaps: true, minFilter: LinearMipmapLinearFilter, magFilter: LinearFilter } );
		this.target.texture.name = 'LocalCubemap coverage';

	}

	private standInFor( material: Material ): MeshBasicNodeMaterial {

		const source = material as Maps;
		const key = coverageKey( source );
		let entry = this.standIns.get( material );
		if ( ! entry || entry.key !== key ) {

			entry?.material.dispose();
			entry = { key, material: new MeshBasicNodeMaterial() };
			entry.material.name = 'LocalCubemap coverage stand-in';
			this.standIns.set( material, entry );

		}

		// Uniform values: copied every bake, no rebuild.
		const standIn = entry.material;
		standIn.color.setRGB( 0, 0, 0 );
		standIn.map = source.map ?? null;
		standIn.alphaMap = source.alphaMap ?? null;
		standIn.opacity = source.opacity;
		standIn.alphaTest = source.alphaTest;
		standIn.alphaHash = source.alphaHash;
		standIn.transparent = source.transparent;
		standIn.side = source.side;
		standIn.depthWrite = source.depthWrite;
		standIn.depthTest = source.depthTest;
		standIn.fog = false;
		standIn.toneMapped = false;
		return standIn;

	}

	/** The six faces (mipmaps rebuilt by the renderer after the last). */
	bake( renderer: WebGPURenderer, scene: Object3D, source: CoverageSource, layers: Layers | undefined ): void {

		const camera = this.cubeCamera ??= new CubeCamera( source.near, source.far, this.target as never );
		camera.position.copy( source.position );
		for ( const face of camera.children ) face.layers.mask = layers ? layers.mask : 1;
		camera.updateMatrixWorld( true );

		const swapped: Array<[ Mesh, Material | Material[] ]> = [];
		scene.traverse( ( object ) => {

			const mesh = object as Mesh;
			if ( mesh.isMesh !== true ) return;
			swapped.push( [ mesh, mesh.material ] );
			mesh.material = Array.isArray( mesh.material ) ? mesh.material.map( ( m ) => this.standInFor( m ) ) : this.standInFor( mesh.material );

		} );

		const sceneLike = scene as Object3D & { background?: unknown; fog?: unknown };
		const background = sceneLike.background;
		const fog = sceneLike.fog;
		const clearColor = renderer.getClearColor( new Color() );
		const clearAlpha = renderer.getClearAlpha();
		sceneLike.background = null;
		sceneLike.fog = null;
		renderer.setClearColor( 0x000000, 0 );

		try {

			camera.update( renderer as never, scene );

		} finally {

			renderer.setClearColor( clearColor, clearAlpha );
			sceneLike.background = background;
			sceneLike.fog = fog;
			for ( const [ mesh, material ] of swapped ) mesh.material = material;

		}

	}

	dispose(): void {

		for ( const { material } of this.standIns.values() ) material.dispose();
		this.standIns.clear();
		this.target.dispose();
		this.cubeCamera = null;

	}

}
