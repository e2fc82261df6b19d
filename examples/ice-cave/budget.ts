// The mobile-headset budget, measured per frame: draw calls and triangles per eye, programs,
// texture memory. Aims: <= 60 draw calls per eye, <= 150k triangles, one shadow map, no cubemap
// re-rendered per frame, under 48 MB of textures.
import type { Light, Texture, WebGLRenderer, WebGLRenderTarget } from 'three';
import type { StereoReflector } from 'three-local-cubemap';
import type { IceCave } from './cave.js';

export const BUDGET = { drawCallsPerEye: 60, trianglesPerEye: 150_000, shadowMaps: 1, textureMegabytes: 48 };

export interface FrameBudget {
	eyes: number;
	drawCallsPerEye: number;
	trianglesPerEye: number;
	programs: number;
	textureMegabytes: number;
	shadowMaps: number;
	cubemapsRenderedPerFrame: number;
}

const BYTES_PER_TEXEL: Record<number, number> = { 1009: 4, 1016: 8, 1015: 16 }; // UnsignedByte, HalfFloat, Float (RGBA)

/** GPU bytes of a texture of width × height × layers (cube: 6), with its mip chain when it has one. */
export function textureBytes( texture: Texture, width: number, height: number, layers = 1 ): number {

	const texel = BYTES_PER_TEXEL[ texture.type ] ?? 4;
	const mips = texture.generateMipmaps || texture.mipmaps?.length ? 4 / 3 : 1;
	return width * height * layers * texel * mips;

}

export function targetBytes( target: WebGLRenderTarget | null | undefined, layers = 1 ): number {

	if ( ! target ) return 0;
	const colour = textureBytes( target.texture, target.width, target.height, layers );
	const depth = target.depthBuffer ? target.width * target.height * layers * 4 : 0;
	return colour + depth;

}

/**
 * Counts one frame: switches three's per-render reset off so the nested passes (reflections,
 * shadow maps) count too, renders, and puts the setting back.
 */
export function measureFrame( renderer: WebGLRenderer, render: () => void,
	extra: { textureBytes: number; lights: Light[]; cubemapsRenderedPerFrame: number } ): FrameBudget {

	const autoReset = renderer.info.autoReset;
	renderer.info.autoReset = false;
	renderer.info.reset();
	render();
	const eyes = renderer.xr.isPresenting ? renderer.xr.getCamera().cameras.length : 1;
	const budget: FrameBudget = {
		eyes,
		drawCallsPerEye: renderer.info.render.calls / eyes,
		trianglesPerEye: renderer.info.render.triangles / eyes,
		programs: renderer.info.programs?.length ?? 0,
		textureMegabytes: extra.textureBytes / ( 1024 * 1024 ),
		// a HemisphereLight has no shadow to cast
		shadowMaps: extra.lights.filter( ( l ) => l.castShadow && ( l as { shadow?: unknown } ).shadow ).length,
		cubemapsRenderedPerFrame: extra.cubemapsRenderedPerFrame,
	};
	renderer.info.autoReset = autoReset;
	return budget;

}

export function formatBudget( b: FrameBudget ): string {

	const mark = ( ok: boolean ) => ( ok ? '' : ' ⚠' );
	return [
		`draw calls / eye ${b.drawCallsPerEye.toFixed( 0 )}${mark( b.drawCallsPerEye <= BUDGET.drawCallsPerEye )} (≤ ${BUDGET.drawCallsPerEye})`,
		`triangles / eye ${( b.trianglesPerEye / 1000 ).toFixed( 1 )}k${mark( b.trianglesPerEye <= BUDGET.trianglesPerEye )} (≤ 150k)`,
		`programs ${b.programs}`,
		`texture memory ${b.textureMegabytes.toFixed( 1 )} MB${mark( b.textureMegabytes < BUDGET.textureMegabytes )} (< ` +
			`${BUDGET.textureMegabytes} MB)`,
		`shadow maps ${b.shadowMaps}${mark( b.shadowMaps <= BUDGET.shadowMaps )} (≤ 1)`,
		`cubemaps re-rendered / frame ${b.cubemapsRenderedPerFrame}${mark( b.cubemapsRenderedPerFrame === 0 )}`,
		`eyes ${b.eyes}`,
	].join( '<br>' );

}

/** A cube's six faces, or a 2D texture's one (three's PMREM is a 2D atlas of the cube's mips). */
function cubeBytes( texture: Texture | null ): number {

	if ( ! texture ) return 0;
	const image = texture.image as Array<{ width: number }> | { width: number; height: number } | undefined;
	if ( Array.isArray( image ) ) return image[ 0 ] ? textureBytes( texture, image[ 0 ].width, image[ 0 ].width, 6 ) : 0;
	return image ? textureBytes( texture, image.width, image.height ) : 0;

}

/**
 * What the cave keeps on the GPU in textures: the probe (cube, PMREM, shadow coverage), the sun's
 * shadow map, the pool's per-eye targets, the walls' generated normal map.
 */
export function caveTextureBytes( cave: IceCave ): number {

	const { probe } = cave;
	let bytes = cubeBytes( probe.texture ) + cubeBytes( probe.environmentTexture ) + cave.generatedTextureBytes;
	if ( probe.shadowTexture.value !== probe.texture ) bytes += cubeBytes( probe.shadowTexture.value );
	bytes += targetBytes( cave.sun.shadow.map as WebGLRenderTarget | null );
	const pool = cave.pool as StereoReflector | null;
	if ( pool && ( pool as { isStereoReflector?: boolean } ).isStereoReflector ) {

		for ( let eye = 0; eye < 2; eye ++ ) {

			const texture = pool.getEyeTexture( eye );
			const image = texture?.image as { width: number; height: number } | undefined;
			if ( texture && image ) bytes += textureBytes( texture, image.width, image.height ) + image.width * image.height * 4; // + depth

		}

	}

	return bytes;

}
