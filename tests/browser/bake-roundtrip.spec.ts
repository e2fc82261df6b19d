// Bake once, ship files: a captured probe (and a group) baked to files and loaded back renders
// the same reflections, shadows and refraction, within the golden-image threshold; the same
// measure rejects a moved C, swapped faces and the wrong x flip. Bad files give named errors.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';

/** The golden images' budget: at most this fraction of pixels beyond 12 / 255. */
const BUDGET = 0.005;
/** A control must differ on clearly more pixels than that. */
const CONTROL = 0.03;

test.setTimeout( 400_000 );

test( 'bake → files → load renders as the captured probe (PNG; KTX2 above 1, where PNG does not); moved C, swapped faces and a wrong flip do not', async ( { page } ) => {

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/bake-roundtrip.html' );
	await page.waitForFunction( () => window.bakeRoundTrip !== undefined, null, { timeout: 60_000 } );
	const r = await page.evaluate( () => window.bakeRoundTrip.run() );
	console.log( `files ${r.names.join( ', ' )}: ${r.bytes} bytes; load ${r.loadMs.toFixed( 0 )} ms\n` +
		`differing pixels: round trip ${r.roundTrip}, unbound ${r.unbound}; controls ${JSON.stringify( r.controls )}\n` +
		`group: ${JSON.stringify( r.group )}\nmemory ${JSON.stringify( r.memoryBefore )} → ${JSON.stringify( r.memoryAfter )}\n` +
		`radiance ${JSON.stringify( r.json.radiance )}\n` +
		`hdr: ${JSON.stringify( { ...r.hdr, json: r.hdr.json.radiance } )}` );

	// The JSON carries the probe's settings.
	expect( r.json ).toMatchObject( {
		format: 'three-local-cubemap/probe', version: 1, position: [ 0.4, 1.3, - 0.3 ], box: { min: [ - 3, 0, - 2 ], max: [ 3, 3, 2 ] },
		influence: null, resolution: 64, near: 0.05, far: 1000, distanceRoughness: 0.5, captured: { layers: 1, bounces: 1 },
		faces: [ 'px.png', 'nx.png', 'py.png', 'ny.png', 'pz.png', 'nz.png' ], radiance: { encoding: 'srgb8', clipped: 0 },
	} );
	expect( r.names ).toEqual( [ 'probe.json', 'px.png', 'nx.png', 'py.png', 'ny.png', 'pz.png', 'nz.png' ] );
	expect( r.loadedState ).toEqual( {
		position: [ 0.4, 1.3, - 0.3 ], box: [[ - 3, 0, - 2 ], [ 3, 3, 2 ]], distanceRoughness: 0.5, flipX: - 1, maxLevel: 6,
		environmentIsPMREM: true,
	} );

	// The probe matters in the image (the comparison is not of two unbound renders) ...
	expect( r.unbound ).toBeGreaterThan( CONTROL );
	// ... the loaded one renders as the captured one ...
	expect( r.roundTrip ).toBeLessThanOrEqual( BUDGET );
	// ... and the same measure catches what a bake or a load could get wrong.
	expect( r.controls.moved ).toBeGreaterThan( CONTROL );
	expect( r.controls.swapped ).toBeGreaterThan( CONTROL );
	expect( r.controls.unflipped ).toBeGreaterThan( CONTROL );

	// A group: every probe's settings and the same image (a moved C is the single probe's control above).
	expect( r.group.state ).toEqual( [
		{ position: [ - 1.5, 1.3, 0 ], priority: 1, blendDistance: 0.8, influence: [ 0.5, 3, 2 ] },
		{ position: [ 1.5, 1.3, 0 ], priority: 0, blendDistance: 0, influence: null },
	] );
	expect( r.group.unbound ).toBeGreaterThan( CONTROL );
	expect( r.group.roundTrip ).toBeLessThanOrEqual( BUDGET );

	// dispose() frees what load() made.
	expect( r.memoryAfter ).toEqual( r.memoryBefore );

	// Radiance above 1: 'auto' bakes one KTX2 cube (linear half floats, the capture's 7 mip levels) ...
	const h = r.hdr;
	expect( h.names ).toEqual( [ 'probe.json', 'cube.ktx2' ] );
	expect( h.json ).toMatchObject( { imageFormat: 'ktx2', cube: 'cube.ktx2', levels: 7, resolution: 64,
		radiance: { encoding: 'rgba16f', clipped: 0 } } );
	expect( h.json.faces ).toBeUndefined();
	expect( h.json.radiance.max ).toBeGreaterThan( 4 );
	// 1016: HalfFloatType
	expect( h.loadedState ).toEqual( { type: 1016, isCubeTexture: true, flipX: - 1, maxLevel: 6, environmentIsPMREM: true, resolution: 64 } );
	// ... that renders as the captured probe (reflections, PMREM, refraction, soft shadow) ...
	expect( h.ktx2 ).toBeLessThanOrEqual( BUDGET );
	// ... also with the radiance rounded to 7 mantissa bits (what npm run bake writes), in smaller files.
	expect( h.ktx2Rounded ).toBeLessThanOrEqual( BUDGET );
	expect( h.roundedRadiance ).toMatchObject( { encoding: 'rgba16f', mantissaBits: 7 } );
	expect( h.bytes.ktx2Rounded ).toBeLessThan( h.bytes.ktx2 );
	// ... where the PNG bake of the same capture, clipped at 1 (and saying so), does not.
	expect( h.pngNames ).toEqual( [ 'probe.json', 'px.png', 'nx.png', 'py.png', 'ny.png', 'pz.png', 'nz.png' ] );
	expect( h.warnings.join( '\n' ) ).toMatch( /toFiles\(\): [\d.]+ % of the texels have radiance above 1 .* clipped by the 8-bit PNG faces/ );
	expect( h.png ).toBeGreaterThan( CONTROL );
	expect( h.memoryAfter ).toEqual( h.memoryBefore );
	expect( h.errors.vkFormat ).toMatch( /^three-local-cubemap: LocalCubemap\.load\(blob:.*\): cube blob:.*: vkFormat is 37, expected 97 \(VK_FORMAT_R16G16B16A16_SFLOAT/ );
	expect( h.errors.faceCount ).toMatch( /: cube blob:.*: faceCount is 1, a cubemap has 6/ );
	expect( h.errors.notKTX2 ).toMatch( /: cube blob:.*: not a KTX2 file/ );
	expect( h.errors.size ).toMatch( /cube blob:.* is 64², the file says resolution 32/ );
	expect( h.errors.levels ).toMatch( /cube blob:.* holds 7 mip levels, the file says 5/ );
	expect( h.errors.missing ).toMatch( /could not fetch the KTX2 cube .*no-such-cube\.ktx2: HTTP 404/ );

	// Bad URLs and files: named errors.
	const e = r.errors;
	expect( e.missing ).toMatch( /^three-local-cubemap: LocalCubemap\.load\(\/tests\/browser\/pages\/no-such-probe\.json\): could not fetch the probe file .*no-such-probe\.json: HTTP 404/ );
	expect( e.notJson ).toMatch( /blob:.* is not JSON; a probe file is the \.json a bake wrote/ );
	expect( e.notProbe ).toMatch( /not a probe file: format is "something"/ );
	expect( e.faceMissing ).toMatch( /could not fetch face \+y .*no-such-face\.png: HTTP 404/ );
	expect( e.faceNotImage ).toMatch( /face -x blob:.* is not an image this browser decodes/ );
	expect( e.faceSize ).toMatch( /face \+x blob:.* is 16 × 16, the file says resolution 64/ );
	expect( e.outsideBox ).toMatch( /LocalCubemap\.load\(blob:.*\): position \(0\.4, 9, -0\.3\) lies outside the box/ );
	expect( e.groupProbe ).toMatch( /LocalCubemapGroup\.load\(blob:.*\) probes\[1\]: near must be a finite number/ );

	// The browser logs the three 404s the missing files above asked for; nothing else.
	const notFound = problems.errors.filter( ( error ) => /status of 404/.test( error ) );
	expect( notFound ).toHaveLength( 3 );
	expect( problems.errors.filter( ( error ) => ! notFound.includes( error ) ) ).toEqual( [] );

} );
