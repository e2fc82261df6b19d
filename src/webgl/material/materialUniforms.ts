import type { LocalCubemap } from '../probe/LocalCubemap.js';
import type { ShadowLightUniform, ShadowUniforms } from '../../core/material/shadowLights.js';
import { NO_REFRACTION, type RefractionUniform } from '../../core/material/refractionOptions.js';
import type { GroupSlots } from '../../core/probe/groupSlots.js';

const NO_LIGHTS: ShadowLightUniform[] = [];

/**
 * The uniforms applyLocalCubemap gives one material, for the material's whole life. three keeps a
 * compiled program's uniforms with the material and, when it finds that program again in the
 * material's cache (a rebinding to another probe, shadows switched off and on), reuses them
 * without calling onBeforeCompile. So every entry is one object forever, and reads the binding
 * in force when three uploads it.
 */
export class MaterialUniforms {

	private probe: LocalCubemap | null = null;
	private shadows: ShadowUniforms | null = null;
	private refraction: RefractionUniform | null = null;
	private slots: GroupSlots | null = null;
	readonly entries: Readonly<Record<string, { readonly value: unknown }>>;

	constructor() {

		// eslint-disable-next-line @typescript-eslint/no-this-alias
		const self = this;
		this.entries = {
			localCubemap: { get value() {

				return self.probe?.uniform.value ?? null;

			} },
			localCubemapDistanceRoughness: { get value() {

				return self.probe?.distanceRoughness ?? 0;

			} },
			localCubemapShadowLights: { get value() {

				return self.shadows?.localCubemapShadowLights.value ?? NO_LIGHTS;

			} },
			localCubemapShadowMap: { get value() {

				return self.shadows?.localCubemapShadowMap.value ?? null;

			} },
			localCubemapShadowMaxLevel: { get value() {

				return self.shadows?.localCubemapShadowMaxLevel.value ?? 0;

			} },
			localCubemapShadowFlipX: { get value() {

				return self.shadows?.localCubemapShadowFlipX.value ?? 1;

			} },
			localCubemapRefraction: { get value() {

				return self.refraction ?? NO_REFRACTION;

			} },
			// A probe group's slots (see GroupSlots); read only by programs compiled for a group.
			localCubemaps: { get value() {

				return self.slots?.projections ?? null;

			} },
			localCubemapInfluences: { get value() {

				return self.slots?.influences ?? null;

			} },
			localCubemapGroupCount: { get value() {

				return self.slots?.count ?? 0;

			} },
			localCubemapGroupMaps: { get value() {

				return self.slots?.maps ?? null;

			} },
			localCubemapGroupFlipX: { get value() {

				return self.slots?.flips ?? null;

			} },
			localCubemapGroupShadowMaps: { get value() {

				return self.slots?.shadowMaps ?? null;

			} },
			localCubemapGroupShadowMaxLevel: { get value() {

				return self.slots?.shadowMaxLevels ?? null;

			} },
			localCubemapGroupShadowFlipX: { get value() {

				return self.slots?.shadowFlips ?? null;

			} },
			localCubemapGroupFallback: { get value() {

				return self.slots?.fallback ?? null;

			} },
		};

	}

	/** A group binding's front probe changed: the one-probe entries (its box, its distance roughness) follow it. */
	setProbe( probe: LocalCubemap ): void {

		this.probe = probe;

	}

	/** Points every entry at this binding. */
	bind( probe: LocalCubemap, shadows: ShadowUniforms | null, refraction: RefractionUniform | null = null,
		slots: GroupSlots | null = null ): void {

		this.probe = probe;
		this.shadows = shadows;
		this.refraction = refraction;
		this.slots = slots;

	}

}
