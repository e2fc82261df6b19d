// Bakes each example's probes, as the example captures them (?capture: full resolution, its own capture
// settings), to public/probes/<example>/<probe>/ (probe.json or group.json beside the cube: six PNG
// faces, or one KTX2 cube where the radiance goes above 1, toFiles()' 'auto'; BAKE_FORMAT=png|ktx2
// forces one; KTX2 radiance rounded to 7 mantissa bits, within 0.4 %, files ~2.8× smaller,
// BAKE_MANTISSA=10 keeps every half-float bit; BAKE_EXAMPLES=reflections,refraction bakes only those;
// BAKE_MEASURE=0 writes the files and skips the measurement below),
// then measures in the same page: capturing again (the capture() call, GPU finished) against
// loading the written files from the server (LocalCubemap.load / LocalCubemapGroup.load with the
// renderer: fetch, decode, upload, mipmaps, PMREM; and without the PMREM). Times go to test-results/bake/times.json and
// the console; they are this machine's (a CPU rasterizer here), read them as ratios.
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { test } from '@playwright/test';

const OUT = resolve( import.meta.dirname, '../../public/probes' );
const TIMES = resolve( import.meta.dirname, '../../test-results/bake/times.json' );

/** Each example and the names its page gives its probes on window.__example (a group: its probes are baked as one group file). */
const EXAMPLES: Array<{ name: string; probes: string[]; group?: string }> = [
	{ name: 'reflections', probes: [ 'probe' ] },
	{ name: 'soft-shadows', probes: [ 'probe' ] },
	{ name: 'refraction', probes: [ 'roomProbe', 'poolProbe' ] },
	{ name: 'shader-material', probes: [ 'probe' ] },
	{ name: 'stereo-reflections', probes: [ 'probe' ] },
	{ name: 'house', probes: [], group: 'group' },
];

const REPEATS = 2;
const FORMAT = process.env.BAKE_FORMAT ?? 'auto';
const MANTISSA_BITS = Number( process.env.BAKE_MANTISSA ?? 7 );
const ONLY = process.env.BAKE_EXAMPLES ? process.env.BAKE_EXAMPLES.split( ',' ) : null;

interface Timing {
	example: string; probe: string; resolution: number; probes: number; bytes: number; captureMs: number; loadMs: number; uploadMs: number;
	maxRadiance: number; clipped: number; formats: string;
}

const timings: Timing[] = [];

test.afterAll( () => {

	mkdirSync( resolve( TIMES, '..' ), { recursive: true } );
	writeFileSync( TIMES, JSON.stringify( timings, null, '\t' ) );
	const rows = timings.map( ( t ) => `${t.example.padEnd( 12 )} ${t.probe.padEnd( 10 )} ${String( t.probes ).padStart( 2 )} × ` +
		`${String( t.resolution ).padStart( 4 )}²  ${t.formats.padEnd( 4 )} ${( t.bytes / 1024 ).toFixed( 0 ).padStart( 6 )} KiB  capture ` +
			`${t.captureMs.toFixed( 0 ).padStart( 6 )} ms  load ${t.loadMs.toFixed( 0 ).padStart( 6 )} ms  ` +
				`(${( t.captureMs / t.loadMs ).toFixed( 1 )}×; without the PMREM ${t.uploadMs.toFixed( 0 )} ms)  max radiance ` +
					`${t.maxRadiance.toFixed( 2 )}, clipped ${( t.clipped * 100 ).toFixed( 2 )} %` );
	console.log( `\nexample      probe      probes         files        capture            load\n${rows.join( '\n' )}` );

} );

for ( const example of EXAMPLES.filter( ( e ) => ! ONLY || ONLY.includes( e.name ) ) ) {

	test( `bake ${example.name}`, async ( { page } ) => {

		page.on( 'pageerror', ( error ) => console.log( `${example.name}: ${error.message}` ) );
		page.on( 'console', ( message ) => {

			if ( message.type() === 'warning' || message.type() === 'error' ) console.log( `${example.name}: ${message.text()}` );

		} );
		// The test server reads public/ once at start: the files written here are served from disk by the route.
		await page.route( '**/probes/**', ( route ) => route.fulfill( { path: resolve( OUT,
			decodeURIComponent( new URL( route.request().url() ).pathname ).replace( /^\/probes\//, '' ) ) } ) );
		// ?capture: the example captures its probes live (by default it loads the files written here).
		await page.goto( `/examples/${example.name}/?capture`, { waitUntil: 'commit' } );
		await page.waitForFunction( () => window.__example !== undefined, null, { timeout: 10 * 60_000 } );

		const entries = example.group ? [ example.group ] : example.probes;
		const dir = resolve( OUT, example.name );
		rmSync( dir, { recursive: true, force: true } );
		for ( const key of entries ) {

			const isGroup = key === example.group;
			const probeName = isGroup ? 'group' : key.replace( /Probe$/, '' ).replace( /^probe$/, 'probe' );
			// Bake: the files, base64, back to Node.
			const baked = await page.evaluate( async ( { key, format, mantissaBits } ) => {

				// eslint-disable-next-line @typescript-eslint/no-explicit-any -- any example's probes and renderer, typed in the example itself
				const e = window.__example as Record<string, any>;
				e.renderer.setAnimationLoop( null ); // nothing else drawing meanwhile
				const files = await e[ key ].toFiles( e.renderer, { format, mantissaBits } ) as Array<{ name: string; data: Blob }>;
				const encoded = await Promise.all( files.map( async ( f ) => {

					const bytes = new Uint8Array( await f.data.arrayBuffer() );
					let binary = '';
					for ( let i = 0; i < bytes.length; i += 0x8000 ) binary += String.fromCharCode( ...bytes.subarray( i, i + 0x8000 ) );
					return { name: f.name, base64: btoa( binary ) };

				} ) );
				return encoded;

			}, { key, format: FORMAT, mantissaBits: MANTISSA_BITS } );

			const probeDir = resolve( dir, probeName );
			mkdirSync( probeDir, { recursive: true } );
			let bytes = 0;
			for ( const file of baked ) {

				const data = Buffer.from( file.base64, 'base64' );
				bytes += data.length;
				writeFileSync( resolve( probeDir, file.name ), data );

			}

			if ( process.env.BAKE_MEASURE === '0' ) continue; // the files only
			const url = `/probes/${example.name}/${probeName}/${isGroup ? 'group' : 'probe'}.json`;
			const measured = await page.evaluate( async ( { key, url, isGroup, repeats } ) => {

				// eslint-disable-next-line @typescript-eslint/no-explicit-any -- any example's probes and renderer, typed in the example itself
				const e = window.__example as Record<string, any>;
				const renderer = e.renderer;
				const gl = renderer.getContext() as WebGL2RenderingContext;
				const pixel = new Uint8Array( 4 );
				// readPixels waits for the GPU: the times include the work, not just its queuing.
				const finish = () => {

					renderer.setRenderTarget( null ); gl.readPixels( 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel );

				};

				const source = e[ key ];
				const probes = isGroup ? source.probes : [ source ];
				const json = isGroup ? source.toJSON() : source.toJSON();
				const settings = ( isGroup ? json.probes[ 0 ] : json ).captured ?? { layers: 1, bounces: 1 };
				const layers = new ( e.camera.layers.constructor )();
				layers.mask = settings.layers;
				let captureMs = Infinity, loadMs = Infinity, uploadMs = Infinity;
				for ( let i = 0; i < repeats; i ++ ) {

					finish();
					let start = performance.now();
					source.capture( renderer, e.scene, { layers, bounces: settings.bounces } );
					finish();
					captureMs = Math.min( captureMs, performance.now() - start );

					start = performance.now();
					const loaded = await source.constructor.load( url, { renderer } );
					finish();
					loadMs = Math.min( loadMs, performance.now() - start );
					loaded.dispose();

					// Without the PMREM: fetch, decode, upload and mipmaps only (what a GPU does fast, the PMREM aside).
					start = performance.now();
					const bare = await source.constructor.load( url );
					for ( const probe of isGroup ? bare.probes : [ bare ] ) renderer.initTexture( probe.texture );
					finish();
					uploadMs = Math.min( uploadMs, performance.now() - start );
					bare.dispose();

				}

				const file = await ( await fetch( url ) ).json();
				type ProbeEntry = { resolution: number; radiance: { max: number; clipped: number }; imageFormat?: string };
				const entries: ProbeEntry[] = isGroup ? file.probes : [ file ];
				return {
					captureMs, loadMs, uploadMs, probes: probes.length, resolution: entries[ 0 ].resolution, bounces: settings.bounces,
					maxRadiance: Math.max( ...entries.map( ( p ) => p.radiance.max ) ),
					clipped: Math.max( ...entries.map( ( p ) => p.radiance.clipped ) ),
					formats: [ ...new Set( entries.map( ( p ) => p.imageFormat ?? 'png' ) ) ].join( '+' ),
				};

			}, { key, url, isGroup, repeats: REPEATS } );

			timings.push( { example: example.name, probe: probeName, bytes, ...measured } );
			console.log( `${example.name}/${probeName}: ${JSON.stringify( { bytes, ...measured } )}` );

		}

	} );

}
