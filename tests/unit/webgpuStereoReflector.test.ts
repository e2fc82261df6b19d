// The WebGPU StereoReflector's options: the WebGL entry's names and meanings, bad input a clear Error.
// Not on the three 0.170 leg: its three/webgpu reads `self` when imported, which Node lacks, and its
// WebGPURenderer has no XR (the mirror is for r187's). Imported dynamically for that reason.
import { beforeAll, describe, expect, it } from 'vitest';

const three170 = process.env.THREE_VERSION === '170';
let StereoReflector: typeof import( '../../src/webgpu/xr/StereoReflector.js' ).StereoReflector;
let Layers: typeof import( 'three/webgpu' ).Layers;
let PlaneGeometry: typeof import( 'three/webgpu' ).PlaneGeometry;

describe.skipIf( three170 )( 'StereoReflector (WebGPU) options', () => {

	beforeAll( async () => {

		( { StereoReflector } = await import( '../../src/webgpu/xr/StereoReflector.js' ) );
		( { Layers, PlaneGeometry } = await import( 'three/webgpu' ) );

	} );

	it( 'takes the WebGL entry\'s options and reports them', () => {

		const layers = new Layers();
		const mirror = new StereoReflector( new PlaneGeometry( 2, 1 ), { tint: 0x336699, resolutionScale: 0.5, clipBias: 0.01, layers } );
		expect( mirror.color.getHex() ).toBe( 0x336699 );
		expect( mirror.clipBias ).toBe( 0.01 );
		expect( mirror.reflectionLayers ).toBe( layers );
		expect( mirror.getRenderTarget().depth, 'two layers, one per eye' ).toBe( 2 );
		expect( new StereoReflector().color.getHex(), 'three\'s Reflector colour by default' ).toBe( 0x7f7f7f );
		mirror.dispose();

	} );

	it( 'names the problem of bad input', () => {

		const make = ( options: object ) => () => new StereoReflector( undefined, options as never );
		expect( make( { textureWidht: 256 } ) ).toThrow( /three-local-cubemap: StereoReflector \(WebGPU\).*textureWidht/ );
		expect( make( { resolutionScale: 0 } ) ).toThrow( /resolutionScale must be a positive number/ );
		expect( make( { resolutionScale: 1, textureWidth: 64 } ) ).toThrow( /not both/ );
		expect( make( { textureWidth: 0.5 } ) ).toThrow( /textureWidth must be a number of pixels/ );
		expect( make( { multisample: - 1 } ) ).toThrow( /multisample must be a non-negative integer/ );
		expect( make( { blend: 'screen' } ) ).toThrow( /blend must be 'overlay' or 'multiply'/ );
		expect( make( { tint: 0xffffff, color: 0xffffff } ) ).toThrow( /color .* or tint .*, not both/ );
		expect( make( { clipBias: NaN } ) ).toThrow( /clipBias must be a finite number/ );
		expect( make( { layers: 3 } ) ).toThrow( /layers must be a THREE.Layers/ );
		expect( () => new StereoReflector( {} as never ) ).toThrow( /geometry must be a THREE.BufferGeometry/ );

	} );

} );
