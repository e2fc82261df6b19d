// `three`'s REVISION: the same package as three/webgpu, and importable where three/webgpu of an old
// release is not (r170's build needs a browser global at import).
import { REVISION } from 'three';
import { fail } from '../core/utils/validation.js';

/**
 * The oldest three.js release the WebGPU entry is tested with. The package's peer range
 * (>=0.170) is the main entry's: a peer range cannot differ per entry, so this one says it at
 * run time (TSL changed much between releases; r170 also shipped three/webgpu as a second copy of
 * three's core, so its classes were not those of `three`).
 */
export const WEBGPU_MIN_REVISION = 187;

/** Throws a clear error when the three.js in use is older than the WebGPU entry supports. */
export function assertWebGPURevision( where: string, revision: string = REVISION ): void {

	const number = parseInt( revision, 10 );
	if ( ! ( number >= WEBGPU_MIN_REVISION ) ) {

		fail( where, `three-local-cubemap/webgpu needs three r${WEBGPU_MIN_REVISION} or later, this page has r${revision}; upgrade three, or ` +
			'use the WebGL entry (three-local-cubemap) with WebGLRenderer' );

	}

}
