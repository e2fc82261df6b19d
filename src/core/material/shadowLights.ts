import { Vector3, type DirectionalLight, type Light, type PointLight, type SpotLight, type Texture } from 'three';
import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';

/** One light the local cubemap shadows: `applyLocalCubemap( material, probe, { shadows: [ { light, softness } ] } )`. */
export interface LocalCubemapShadowOptions {
	/** A PointLight, SpotLight or DirectionalLight (the ray to it follows its direction). */
	light: PointLight | SpotLight | DirectionalLight;
	/**
	 * How fast the shadow blurs away from the opening: mip levels of the cubemap per world unit
	 * between the shaded point and where its ray to the light leaves the box. 0 = sharp everywhere.
	 * Read every frame from this object: assigning a new value takes effect without a recompile.
	 */
	softness: number;
}

/**
 * The `type` of a shadowed light in the GLSL struct; the shadow chunk `#define`s the same names
 * with the same values (a unit test holds them together).
 */
export const LOCAL_CUBEMAP_POINT_LIGHT = 0;
export const LOCAL_CUBEMAP_SPOT_LIGHT = 1;
export const LOCAL_CUBEMAP_DIRECTIONAL_LIGHT = 2;
export type ShadowLightType = typeof LOCAL_CUBEMAP_POINT_LIGHT | typeof LOCAL_CUBEMAP_SPOT_LIGHT | typeof LOCAL_CUBEMAP_DIRECTIONAL_LIGHT;

const KNOWN_KEYS = [ 'light', 'softness' ] as const;

function lightType( light: unknown ): ShadowLightType | null {

	const l = light as { isPointLight?: boolean; isSpotLight?: boolean; isDirectionalLight?: boolean } | null;
	if ( ! l || typeof l !== 'object' ) return null;
	if ( l.isSpotLight === true ) return LOCAL_CUBEMAP_SPOT_LIGHT;
	if ( l.isPointLight === true ) return LOCAL_CUBEMAP_POINT_LIGHT;
	if ( l.isDirectionalLight === true ) return LOCAL_CUBEMAP_DIRECTIONAL_LIGHT;
	return null;

}

function assertSoftness( where: string, name: string, softness: unknown ): asserts softness is number {

	if ( typeof softness !== 'number' || ! Number.isFinite( softness ) || softness < 0 ) {

		fail( where, `${name} must be a finite number >= 0, got ${describeValue( softness )}` );

	}

}

/** Checks the `shadows` option; returns the entries themselves (validated). */
export function resolveShadows( where: string, shadows: unknown ): LocalCubemapShadowOptions[] {

	if ( shadows === undefined ) return [];
	if ( ! Array.isArray( shadows ) ) fail( where, `option shadows must be an array of { light, softness }, got ${describeValue( shadows )}` );

	const seen = new Set<unknown>();
	return shadows.map( ( entry: unknown, i ) => {

		if ( ! entry || typeof entry !== 'object' ) fail( where, `shadows[${i}] must be an object { light, softness }, got ${describeValue( entry )}` );
		assertKnownKeys( where, `shadows[${i}]`, entry, KNOWN_KEYS );

		const { light, softness } = entry as Partial<LocalCubemapShadowOptions>;
		if ( lightType( light ) === null ) {

			fail( where, `shadows[${i}].light must be a THREE.PointLight, SpotLight or DirectionalLight, got ${describeValue( light )}` );

		}

		assertSoftness( where, `shadows[${i}].softness`, softness );

		if ( seen.has( light ) ) fail( where, `shadows[${i}].light is listed twice (${( light as Light ).type} "${( light as Light ).name}"): give each light once` );
		seen.add( light );
		return entry as LocalCubemapShadowOptions; // kept by reference: softness stays live

	} );

}

/**
 * What both entries refuse of well-formed shadows: a material without direct lighting, and
 * softness > 0 on a cubemap without mipmaps (`what`: the texture named in the message).
 */
export function assertShadowsFit( where: string, shadows: LocalCubemapShadowOptions[], basic: boolean, mipmapped: boolean, what = 'probe\'s texture' ): void {

	if ( shadows.length === 0 ) return;
	if ( basic ) fail( where, 'option shadows: MeshBasicMaterial has no direct lighting to shadow; use MeshLambertMaterial, MeshPhongMaterial, MeshStandardMaterial or MeshPhysicalMaterial' );
	if ( ! mipmapped && shadows.some( ( s ) => s.softness > 0 ) ) {

		fail( where, `option shadows: softness > 0 needs a mipmapped cubemap, but the ${what} has no mipmaps (set generateMipmaps and a mipmap minFilter), or use softness 0` );

	}

}

/** The GLSL `LocalCubemapShadowLight` struct for one light, in world space. */
export class ShadowLightUniform {

	readonly position = new Vector3();
	readonly direction = new Vector3();
	softness = 0;
	readonly type: ShadowLightType;
	/** toLight = origin - fragment * positional: one multiply-add per component whatever the type. */
	readonly origin = new Vector3();
	readonly positional: number;
	readonly light: LocalCubemapShadowOptions[ 'light' ];
	private readonly options: LocalCubemapShadowOptions;

	constructor( options: LocalCubemapShadowOptions ) {

		this.options = options;
		this.light = options.light;
		this.type = lightType( options.light ) as ShadowLightType;
		this.positional = this.type === LOCAL_CUBEMAP_DIRECTIONAL_LIGHT ? 0 : 1;
		this.refresh();

	}

	/**
	 * From the light's world matrices, exactly as three's WebGLLights derives its own view-space
	 * uniforms (target minus position), so the shader can recognise the light.
	 */
	refresh(): void {

		const softness = this.options.softness;
		if ( softness !== this.softness ) {

			assertSoftness( 'LocalCubemap shadows', 'softness', softness );
			this.softness = softness;

		}

		this.position.setFromMatrixPosition( this.light.matrixWorld );
		if ( this.type !== LOCAL_CUBEMAP_POINT_LIGHT ) {

			const target = ( this.light as SpotLight | DirectionalLight ).target;
			this.direction.setFromMatrixPosition( target.matrixWorld ).negate().add( this.position ).normalize();

		}

		this.origin.copy( this.type === LOCAL_CUBEMAP_DIRECTIONAL_LIGHT ? this.direction : this.position );

	}

}

/**
 * The shadow uniforms the library binds to every shadowed material, for a ShaderMaterial that
 * `#include`s `localcubemap_shadow_pars_fragment`: spread them into its uniforms.
 */
export interface LocalCubemapShadowUniforms {
	/** The coverage cube (probe.shadowTexture): capture() swaps its value, so bind this object itself. */
	readonly localCubemapShadowMap: { value: Texture | null };
	/** The last mip level of the cubemap (the softest lookup), 0 without mipmaps. */
	readonly localCubemapShadowMaxLevel: { readonly value: number };
	/** The x sign of the lookup: -1 for a CubeTexture of images (three mirrors those), 1 for a render target. */
	readonly localCubemapShadowFlipX: { readonly value: number };
}

export interface ShadowUniforms extends LocalCubemapShadowUniforms {
	localCubemapShadowLights: { readonly value: ShadowLightUniform[] };
}

/**
 * The uniforms of one material's shadows: its lights, and the probe's shadowUniforms. The light
 * array refreshes itself from the lights' world matrices whenever three uploads it (each frame,
 * after it updated the scene's matrices), so moving a light needs no call and never recompiles;
 * nothing is allocated per frame.
 */
export function createShadowUniforms( probe: { readonly shadowUniforms: LocalCubemapShadowUniforms },
	shadows: LocalCubemapShadowOptions[] ): ShadowUniforms {

	const lights = shadows.map( ( s ) => new ShadowLightUniform( s ) );
	return {
		localCubemapShadowLights: {
			get value() {

				for ( const light of lights ) light.refresh();
				return lights;

			},
		},
		...probe.shadowUniforms,
	};

}
