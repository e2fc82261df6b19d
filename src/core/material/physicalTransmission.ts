import type { Material } from 'three';
import type { RefractionUniform } from './refractionOptions.js';

/**
 * A MeshPhysicalMaterial with transmission > 0 makes three.js render the opaque scene into a
 * screen-space texture first (a mid-frame framebuffer switch) and refract that. The local-cubemap
 * refraction replaces it: while bound, the material's `transmission` reads 0 to three (no
 * transmission pass, no USE_TRANSMISSION), and what is set to it becomes the refraction's weight.
 * Returns the function that puts the property back, with the last value set.
 */
export function takeOverTransmission( material: Material, uniform: RefractionUniform ): ( () => void ) | null {

	const physical = material as unknown as { isMeshPhysicalMaterial?: boolean; transmission: number };
	if ( physical.isMeshPhysicalMaterial !== true ) return null;

	// Without transmission a Physical material refracts fully, as a Standard one: nothing to take over.
	let transmission = physical.transmission;
	if ( ! ( transmission > 0 ) ) return null;

	const own = Object.getOwnPropertyDescriptor( material, 'transmission' );
	uniform.weight = transmission;
	// Three counts a transmission crossing 0 as a program change; reading 0 from now on is one.
	material.needsUpdate = true;

	Object.defineProperty( material, 'transmission', {
		configurable: true,
		enumerable: true,
		get: () => 0,
		set: ( value: number ) => {

			transmission = value;
			uniform.weight = Math.max( value, 0 );

		},
	} );

	return () => {

		if ( own ) Object.defineProperty( material, 'transmission', own );
		else delete ( material as unknown as Record<string, unknown> ).transmission;
		physical.transmission = transmission; // the prototype's setter bumps the version when needed

	};

}
