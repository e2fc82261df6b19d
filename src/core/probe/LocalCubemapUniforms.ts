import { Matrix4, Vector3 } from 'three';
import type { ProxyBox } from '../math/boxIntersection.js';

const IDENTITY = new Matrix4();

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
	/** The box grown by insideTolerance: containment is two compares. */
	readonly insideMin = new Vector3();
	readonly insideMax = new Vector3();
	readonly worldToBox = new Matrix4();
	insideTolerance = 0;
	/** boxMatrix is the identity: shaders take the box as a world-space AABB (LOCAL_CUBEMAP_AXIS_ALIGNED). Not a GLSL member. */
	axisAligned = true;

	updateFrom( probe: LocalCubemapState ): this {

		this.position.copy( probe.position );
		this.boxMin.copy( probe.box.min );
		this.boxMax.copy( probe.box.max );
		this.worldToBox.copy( probe.boxMatrix ).invert();
		// Surfaces lying on a wall (a floor at box.min.y) must count as inside despite rounding.
		this.insideTolerance = 1e-4 * this.boxMax.distanceTo( this.boxMin );
		this.insideMin.copy( this.boxMin ).subScalar( this.insideTolerance );
		this.insideMax.copy( this.boxMax ).addScalar( this.insideTolerance );
		this.axisAligned = probe.boxMatrix.equals( IDENTITY );
		return this;

	}

}
