// One option resolver for both entries' StereoReflector (src/core/xr/reflectorOptions.ts): the same
// bad option gets the same message on both, each with its entry's prefix, and each keeps its defaults.
// The WebGPU entry is not on the three 0.170 leg (its three/webgpu reads `self` in Node).
import { beforeAll, describe, expect, it } from 'vitest';
import { StereoReflector as WebGLStereoReflector } from 'three-local-cubemap';

const three170 = process.env.THREE_VERSION === '170';

/** Bad options both entries take the keys of. */
const BAD: object[] = [
	{ resolutionScale: 0 },
	{ resolutionScale: 0.5, textureWidth: 256 },
	{ textureWidth: 0.5, textureHeight: 2 },
	{ textureHeight: NaN },
	{ multisample: 2.5 },
	{ multisample: - 1 },
	{ blend: 'screen' },
	{ tint: 0x00ff00, blend: 'screen' },
	{ color: 0xff0000, tint: 0x00ff00 },
	{ tint: 0x00ff00, blend: 'overlay' },
	{ clipBias: NaN },
	{ layers: 3 },
	{ colour: 1 },
];

function messageOf( make: () => unknown ): string {

	try {

		make();

	} catch ( error ) {

		return ( error as Error ).message;

	}

	throw new Error( 'did not throw' );

}

describe.skipIf( three170 )( 'StereoReflector options on both entries', () => {

	let WebGPUStereoReflector: typeof import( '../../src/webgpu/xr/StereoReflector.js' ).StereoReflector;
	beforeAll( async () => {

		( { StereoReflector: WebGPUStereoReflector } = await import( '../../src/webgpu/xr/StereoReflector.js' ) );

	} );

	it( 'the same bad option, the same message (but for the prefix)', () => {

		for ( const options of BAD ) {

			const webgl = messageOf( () => new WebGLStereoReflector( undefined, options as never ) );
			const webgpu = messageOf( () => new WebGPUStereoReflector( undefined, options as never ) );
			expect( webgl.startsWith( 'three-local-cubemap: StereoReflector: ' ), webgl ).toBe( true );
			expect( webgpu.startsWith( 'three-local-cubemap: StereoReflector (WebGPU): ' ), webgpu ).toBe( true );
			// Each lists the keys it knows: the same but for the WebGL entry's samples and shader.
			const same = ( message: string ) => message.replace( 'StereoReflector (WebGPU)', 'StereoReflector' ).replace( /, samples, shader/, '' );
			expect( same( webgpu ), JSON.stringify( options ) ).toBe( same( webgl ) );

		}

		const tintScreen = messageOf( () => new WebGLStereoReflector( undefined, { tint: 0x00ff00, blend: 'screen' as never } ) );
		expect( tintScreen ).toMatch( /blend must be 'overlay' or 'multiply', got the string 'screen'/ );
		const unknown = messageOf( () => new WebGLStereoReflector( undefined, { colour: 1 } as never ) );
		expect( unknown ).toContain( '(known: color, tint, blend, textureWidth, textureHeight, resolutionScale, clipBias, multisample, samples, shader, layers, probe)' );
		// Negative control: options only one entry takes are refused by the other.
		expect( messageOf( () => new WebGPUStereoReflector( undefined, { samples: 2 } as never ) ) ).toMatch( /unknown key "samples"/ );

	} );

	it( 'keeps each entry\'s MSAA default: 4 on WebGL (three\'s Reflector), 0 on WebGPU (three\'s ReflectorNode)', () => {

		const webgl = new WebGLStereoReflector();
		const webgpu = new WebGPUStereoReflector();
		expect( webgl.getRenderTarget().samples ).toBe( 4 );
		expect( webgpu.getRenderTarget().samples ).toBe( 0 );
		webgl.dispose();
		webgpu.dispose();

	} );

} );
