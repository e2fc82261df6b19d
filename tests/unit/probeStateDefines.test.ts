// What a bound material's build assumes of its probe (distance roughness above 0; on WebGPU also a
// world-aligned box) follows the probe: the define or the build changes when the state does, and
// only then (a uniform change inside a state rebuilds nothing).
import { Box3, CubeTexture, MeshStandardMaterial, PointLight, REVISION, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import * as WebGL from 'three-local-cubemap';

const MODERN = Number( REVISION ) >= 187;
const WebGPU = MODERN ? await import( 'three-local-cubemap/webgpu' )
	: ( null as never as typeof import( 'three-local-cubemap/webgpu' ) );

const options = () => ( {
	position: new Vector3( 0.5, 1, 0.2 ), box: new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) ), resolution: 16,
} );

/** Runs the material's onBeforeRender as WebGLRenderer does before a draw. */
function beforeDraw( material: MeshStandardMaterial ): void {

	const renderer = { properties: { get: () => ( {} ) } };
	( material.onBeforeRender as unknown as ( ...args: unknown[] ) => void ).call( material, renderer, null, null, null, null, null );

}

describe( 'distance roughness at 0 leaves its work out (WebGL)', () => {

	it( 'the define is set while the probe\'s distanceRoughness is above 0, kept current before each draw, one recompile per switch', () => {

		const probe = new WebGL.LocalCubemap( options() );
		const material = WebGL.applyLocalCubemap( new MeshStandardMaterial(), probe );
		const defines = () => material.defines as Record<string, string>;
		expect( 'LOCAL_CUBEMAP_DISTANCE_ROUGHNESS' in defines() ).toBe( false );
		beforeDraw( material );
		const version = material.version;
		probe.distanceRoughness = 0.5;
		beforeDraw( material );
		expect( defines().LOCAL_CUBEMAP_DISTANCE_ROUGHNESS ).toBe( '' );
		expect( material.version ).toBe( version + 1 );
		probe.distanceRoughness = 0.8; // the same state: the uniform carries it
		beforeDraw( material );
		expect( material.version ).toBe( version + 1 );
		probe.distanceRoughness = 0;
		beforeDraw( material );
		expect( 'LOCAL_CUBEMAP_DISTANCE_ROUGHNESS' in defines() ).toBe( false );
		expect( material.version ).toBe( version + 2 );
		// Bound while above 0: set from the start.
		const graded = new WebGL.LocalCubemap( options() );
		graded.distanceRoughness = 1;
		expect( ( WebGL.applyLocalCubemap( new MeshStandardMaterial(), graded ).defines as Record<string, string> ).LOCAL_CUBEMAP_DISTANCE_ROUGHNESS ).toBe( '' );
		// Shadows only: no reflections, no define.
		const shadowsOnly = WebGL.applyLocalCubemap( new MeshStandardMaterial(), graded, { reflections: false } );
		beforeDraw( shadowsOnly );
		expect( 'LOCAL_CUBEMAP_DISTANCE_ROUGHNESS' in ( shadowsOnly.defines as Record<string, string> ) ).toBe( false );

	} );

} );

describe.runIf( MODERN )( 'the WebGPU build follows the probe\'s state', () => {

	it( 'a bound PBR material gets a new lookup and a rebuild when distance roughness turns on or off and when the box turns oriented or back, and not otherwise', async () => {

		const { MeshStandardNodeMaterial } = await import( 'three/webgpu' );
		// A cubemap made elsewhere: PBR materials get their lookup at once (a probe of its own gets it at its first capture).
		const probe = new WebGPU.LocalCubemap( { ...options(), texture: new CubeTexture() } );
		const material = WebGPU.applyLocalCubemap( new MeshStandardNodeMaterial(), probe );
		const version = material.version;
		const lookups = [ material.envNode ];
		const step = ( expected: number, changed: boolean ) => {

			expect( material.version ).toBe( version + expected );
			if ( changed ) lookups.push( material.envNode );
			expect( new Set( lookups ).size ).toBe( lookups.length );
			expect( material.envNode ).toBe( lookups[ lookups.length - 1 ] );

		};

		probe.distanceRoughness = 0.5;
		step( 1, true );
		probe.distanceRoughness = 0.7;
		probe.position.x += 0.1;
		probe.update(); // moved: uniforms only
		step( 1, false );
		probe.boxMatrix.makeRotationY( 0.3 );
		probe.update();
		step( 2, true );
		probe.boxMatrix.identity();
		probe.update();
		step( 3, true );
		WebGPU.removeLocalCubemap( material );
		probe.distanceRoughness = 0;
		expect( material.version ).toBe( version + 4 ); // the removal's own rebuild, none from the probe

	} );

	it( 'a shadowed material\'s build key follows the box\'s alignment (its visibility leaves out the transform of an aligned box)', async () => {

		const { MeshStandardNodeMaterial } = await import( 'three/webgpu' );
		const probe = new WebGPU.LocalCubemap( options() );
		const shadows = [ { light: new PointLight(), softness: 1 } ];
		const material = WebGPU.applyLocalCubemap( new MeshStandardNodeMaterial(), probe, { reflections: false, shadows } );
		const aligned = material.customProgramCacheKey();
		const version = material.version;
		probe.boxMatrix.makeRotationY( 0.3 );
		probe.update();
		expect( material.version ).toBe( version + 1 );
		expect( material.customProgramCacheKey() ).not.toBe( aligned );
		probe.boxMatrix.identity();
		probe.update();
		expect( material.version ).toBe( version + 2 );
		expect( material.customProgramCacheKey() ).toBe( aligned );

	} );

} );
