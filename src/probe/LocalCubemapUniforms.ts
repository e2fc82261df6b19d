import { Matrix4, Vector3 } from 'three';
import type { ProxyBox } from './boxIntersection.js';

/** What a probe is made of, as far as the shaders care. */
export interface LocalCubemapState {
	readonly position: Vector3;
	readonly box: { readonly min: Vector3; readonly max: Vector3 };
	/** Box space → world; the box is given in this space. */
	readonly boxMatrix: Matrix4;
}

/**
 * The GLSL `LocalCubemap` struct, as three.js struct-uniform values. One instance per probe,
 * shared by reference with every material bound to it: updating it moves them all,
 * with no recompile.
 */
export class LocalCubemapUniforms implements ProxyBox {

	readonly position = new Vector3();
	readonly boxMin = new Vector3();
	readonly boxMax = new Vector3();
	readonly worldToBox = new Matrix4();
	insideTolerance = 0;

	updateFrom( probe: LocalCubemapState ): this {

		this.position.copy( probe.position );
		this.boxMin.copy( probe.box.min );
		this.boxMax.copy( probe.box.max );
		this.worldToBox.copy( probe.boxMatrix ).invert();
		// Surfaces lying on a wall (a floor at box.min.y) must count as inside despite rounding.
		this.insideTolerance = 1e-4 * this.boxMax.distanceTo( this.boxMin );
		return this;

	}

}
