// The reflection oracle of the WebGL entry, run against three-local-cubemap/webgpu on
// WebGPURenderer (WebGL2 backend): the same scene, trace, judge and thresholds; the plain envMap
// and three's getParallaxCorrectNormal (C at the box centre) are the negative controls.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { OracleResult } from './pages/reflectionOracleScene.js';
import type { NodeReflectionVariant } from './pages/webgpu-reflection-oracle.js';

const CASES: Array<Omit<NodeReflectionVariant, 'correction'>> = [
	{ material: 'basic', source: 'capture', oriented: false },
	{ material: 'standard', source: 'capture', oriented: false },
	{ material: 'basic', source: 'cubeTexture', oriented: false },
	{ material: 'standard', source: 'cubeTexture', oriented: true },
	{ material: 'lambert', source: 'capture', oriented: false },
	{ material: 'phong', source: 'capture', oriented: true },
	{ material: 'physical', source: 'capture', oriented: false },
	// Plain three.js materials, which WebGPURenderer converts to node materials at each build.
	{ material: 'basic', source: 'capture', oriented: true, converted: true },
	{ material: 'standard', source: 'capture', oriented: false, converted: true },
];

test( 'reflection oracle on WebGPURenderer: node materials, captured and loaded cubemaps, oriented boxes', async ( { page } ) => {

	test.setTimeout( 400_000 );
	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/webgpu-reflection-oracle.html' );
	await page.waitForFunction( () => document.title === 'ready' );
	const run = ( v: NodeReflectionVariant ) => page.evaluate( ( variant ) => window.runNodeReflectionOracle( variant ),
		v ) as Promise<OracleResult>;

	for ( const c of CASES ) {

		const name = `${c.converted ? 'plain ' : ''}${c.material}, ` +
			`${c.source === 'capture' ? 'captured render target' : 'loaded CubeTexture'}${c.oriented ? ', oriented box' : ''}`;
		const corrected = await run( { ...c, correction: 'package' } );
		const plain = await run( { ...c, correction: 'plain' } );
		// The extra controls where they say something new (Lambert and Physical share Basic's and Standard's lookups).
		const three = c.oriented || c.converted
			|| [ 'lambert', 'physical' ].includes( c.material ) ? null : await run( { ...c, correction: 'threeParallax' } );
		const mirror = c.source === 'capture' && ! c.converted && [ 'basic', 'phong' ].includes( c.material );
		const implicit = mirror ? await run( { ...c, correction: 'implicitLevel' } ) : null;
		const error = ( r: OracleResult ) => `${r.supersampledError.toFixed( 2 )}/255`;
		console.log( `${name}: corrected ${( corrected.fraction * 100 ).toFixed( 1 )}% of ${corrected.considered} (supersampled error ` +
			`${error( corrected )}), plain envMap ${( plain.fraction * 100 ).toFixed( 1 )}% (${error( plain )})` +
			( three ? `, getParallaxCorrectNormal ${( three.fraction * 100 ).toFixed( 1 )}%` : '' ) +
			( implicit ? `, the GPU's own mip level ${error( implicit )}` : '' ) );

		expect.soft( corrected.considered, `${name}: enough sphere pixels away from edges` ).toBeGreaterThan( 3000 );
		expect.soft( corrected.fraction, name ).toBeGreaterThanOrEqual( 0.95 );
		expect.soft( plain.fraction, `${name}: plain envMap (negative control)` ).toBeLessThan( 0.7 );
		expect.soft( corrected.fraction - plain.fraction, name ).toBeGreaterThan( 0.25 );
		if ( three ) expect.soft( three.fraction, `${name}: getParallaxCorrectNormal (negative control)` ).toBeLessThan( 0.8 );
		expect.soft( plain.supersampledError, `${name}: the plain envMap is far from the supersampled truth` )
			.toBeGreaterThan( 2 * corrected.supersampledError );
		// The mirror level against the GPU's own (the lookup before it): nearer the supersampled trace.
		if ( implicit ) expect.soft( implicit.supersampledError, `${name}: the GPU's own level (negative control of the mirror level)` )
			.toBeGreaterThan( corrected.supersampledError + 1 );

	}

	expect( problems.errors ).toEqual( [] );

} );
