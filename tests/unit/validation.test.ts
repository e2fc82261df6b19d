import { describe, expect, it } from 'vitest';
import { Box3, CubeTexture, Matrix4, MeshBasicMaterial, MeshNormalMaterial, MeshToonMaterial, ShaderMaterial, Texture, Vector3,
	WebGLCubeRenderTarget } from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';

const box = () => new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) );
const position = () => new Vector3( 0.5, 1, 0.2 );

describe( 'LocalCubemap validation', () => {

	it( 'rejects an empty or inverted box, naming it', () => {

		expect( () => new LocalCubemap( { position: position(), box: new Box3() } ) ).toThrow( /box is empty or inverted/ );
		expect( () => new LocalCubemap( { position: position(), box: new Box3( new Vector3( 1, 0, 0 ), new Vector3( - 1, 2, 2 ) ) } ) )
			.toThrow( /box is empty or inverted/ );
		expect( () => new LocalCubemap( { position: position(), box: new Box3( new Vector3( 0, 0, 0 ), new Vector3( 2, 0, 2 ) ) } ) )
			.toThrow( /box is flat: zero thickness along y/ );

	} );

	it( 'rejects non-finite values', () => {

		expect( () => new LocalCubemap( { position: new Vector3( NaN, 0, 0 ), box: box() } ) ).toThrow( /position has a non-finite component/ );
		expect( () => new LocalCubemap( { position: position(), box: new Box3( new Vector3( - Infinity, 0, 0 ), new Vector3( 1, 1, 1 ) ) } ) )
			.toThrow( /box.min has a non-finite component/ );
		const m = new Matrix4();
		m.elements[ 3 ] = NaN;
		expect( () => new LocalCubemap( { position: position(), box: box(), boxMatrix: m } ) ).toThrow( /boxMatrix has non-finite elements/ );

	} );

	it( 'rejects a singular box matrix and a probe outside its box', () => {

		expect( () => new LocalCubemap( { position: position(), box: box(), boxMatrix: new Matrix4().makeScale( 1, 0, 1 ) } ) )
			.toThrow( /singular/ );
		expect( () => new LocalCubemap( { position: new Vector3( 5, 1, 0 ), box: box() } ) ).toThrow( /outside the box/ );

	} );

	it( 'rejects textures that are not cubemaps and bad resolutions', () => {

		expect( () => new LocalCubemap( { position: position(), box: box(), texture: new Texture() as unknown as CubeTexture } ) )
			.toThrow( /texture must be a CubeTexture or a WebGLCubeRenderTarget/ );
		expect( () => new LocalCubemap( { position: position(), box: box(), resolution: 0 } ) )
			.toThrow( /resolution must be a positive integer/ );
		expect( () => new LocalCubemap( { position: position(), box: box(), resolution: 12.5 } ) ).toThrow( /resolution/ );

	} );

	it( 'accepts a loaded CubeTexture and a cube render target', () => {

		const cube = new CubeTexture();
		expect( new LocalCubemap( { position: position(), box: box(), texture: cube } ).texture ).toBe( cube );
		const target = new WebGLCubeRenderTarget( 16 );
		expect( new LocalCubemap( { position: position(), box: box(), texture: target } ).texture ).toBe( target.texture );

	} );

	it( 'validates again on update() after the state was changed', () => {

		const probe = new LocalCubemap( { position: position(), box: box() } );
		probe.position.set( 0, Infinity, 0 );
		expect( () => probe.update() ).toThrow( /non-finite/ );
		probe.position.set( 0, 1, 0 );
		probe.box.max.x = - 3;
		expect( () => probe.update() ).toThrow( /empty or inverted/ );

	} );

	it( 'refuses to capture into a CubeTexture made elsewhere', () => {

		const probe = new LocalCubemap( { position: position(), box: box(), texture: new CubeTexture() } );
		expect( () => probe.capture( {} as never, {} as never ) ).toThrow( /nothing to render into/ );

	} );

} );

describe( 'applyLocalCubemap validation', () => {

	const probe = new LocalCubemap( { position: position(), box: box() } );

	it( 'names a material type it cannot extend (and tsc refuses it: the @ts-expect-error lines fail the typecheck if the type is widened)', () => {

		// @ts-expect-error a MeshToonMaterial is not a material the main entry extends
		expect( () => applyLocalCubemap( new MeshToonMaterial(), probe ) ).toThrow( /MeshToonMaterial cannot be extended/ );
		// @ts-expect-error nor is a MeshNormalMaterial
		expect( () => applyLocalCubemap( new MeshNormalMaterial(), probe ) ).toThrow( /MeshNormalMaterial cannot be extended/ );
		// @ts-expect-error nor a ShaderMaterial (registerLocalCubemapChunks is its way)
		expect( () => applyLocalCubemap( new ShaderMaterial(), probe ) )
			.toThrow( /ShaderMaterial cannot be extended.*registerLocalCubemapChunks/ );
		expect( () => applyLocalCubemap( {} as never, probe ) ).toThrow( /material must be a THREE.Material/ );

	} );

	it( 'names a bad probe or option', () => {

		expect( () => applyLocalCubemap( new MeshBasicMaterial(), {} as never ) ).toThrow( /probe must be a LocalCubemap/ );
		expect( () => applyLocalCubemap( new MeshBasicMaterial(), probe, { reflection: true } as never ) )
			.toThrow( /options has unknown key "reflection"/ );
		expect( () => applyLocalCubemap( new MeshBasicMaterial(), probe, { reflections: 'yes' } as never ) )
			.toThrow( /reflections must be a boolean/ );

	} );

} );
