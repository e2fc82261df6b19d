// Parallax-corrected reflections against a CPU ray trace, with three.js's plain envMap as the
// negative control in the same test.
import { expect, test as base, type Page } from '@playwright/test';
import { watchPage, type PageProblems } from './support/page.js';
import type { OracleResult, ReflectionVariant } from './pages/reflection-oracle.js';

/** One page per worker: the CPU trace of a camera and room is made once and judges every variant. */
const test = base.extend<object, { oracle: { page: Page; problems: PageProblems } }>( {
	oracle: [ async ( { browser }, use, workerInfo ) => {

		const page = await browser.newPage( { baseURL: workerInfo.project.use.baseURL, viewport: workerInfo.project.use.viewport } );
		const problems = await watchPage( page );
		await page.goto( '/tests/browser/pages/reflection-oracle.html' );
		await page.waitForFunction( () => typeof window.runReflectionOracle === 'function' );
		await use( { page, problems } );
		await page.close();

	}, { scope: 'worker' } ],
} );

const CASES: Array<Omit<ReflectionVariant, 'correction'>> = [
	{ material: 'basic', source: 'capture', oriented: false },
	{ material: 'standard', source: 'capture', oriented: false },
	{ material: 'basic', source: 'cubeTexture', oriented: false },
	{ material: 'standard', source: 'cubeTexture', oriented: false },
	{ material: 'basic', source: 'capture', oriented: true },
	{ material: 'standard', source: 'cubeTexture', oriented: true },
	{ material: 'lambert', source: 'capture', oriented: false },
	{ material: 'phong', source: 'capture', oriented: true },
	{ material: 'physical', source: 'capture', oriented: false },
];

for ( const c of CASES ) {

	const name = `${c.material}, ` +
		`${c.source === 'capture' ? 'captured render target' : 'loaded CubeTexture'}${c.oriented ? ', oriented box' : ''}`;
	test( `reflection oracle: ${name}`, async ( { oracle } ) => {

		const { page, problems } = oracle;

		const run = ( correction: boolean ) => page.evaluate( ( v ) => window.runReflectionOracle( v ),
			{ ...c, correction } ) as Promise<OracleResult>;
		const corrected = await run( true );
		const plain = await run( false );
		console.log( `${name}: corrected ${( corrected.fraction * 100 ).toFixed( 1 )}% of ${corrected.considered}, plain envMap ` +
			`${( plain.fraction * 100 ).toFixed( 1 )}%` );

		expect( problems.errors ).toEqual( [] );
		expect( corrected.considered, 'enough sphere pixels away from edges' ).toBeGreaterThan( 3000 );
		expect( corrected.fraction ).toBeGreaterThanOrEqual( 0.95 );
		// Negative control: without the correction the same oracle must reject the image.
		expect( plain.fraction ).toBeLessThan( 0.7 );
		expect( corrected.fraction - plain.fraction ).toBeGreaterThan( 0.25 );

	} );

}

test( 'roughness still selects the blur of the corrected PBR lookup', async ( { oracle } ) => {

	const { page, problems } = oracle;
	const run = ( roughness: number ) => page.evaluate( ( v ) => window.runReflectionOracle( v ),
		{ material: 'standard', source: 'capture', oriented: false, correction: true, roughness } as ReflectionVariant ) as Promise<OracleResult>;
	const sharp = await run( 0 );
	const rough = await run( 0.6 );
	console.log( `neighbour contrast: roughness 0 ${sharp.sharpness.toFixed( 2 )}, roughness 0.6 ${rough.sharpness.toFixed( 2 )}; cells ` +
		`matched ${( rough.fraction * 100 ).toFixed( 1 )}%` );
	expect( problems.errors ).toEqual( [] );
	expect( sharp.fraction ).toBeGreaterThanOrEqual( 0.95 );
	// The checker's edges wash out: far less contrast between neighbours, and the cells blur together.
	expect( rough.sharpness ).toBeLessThan( 0.5 * sharp.sharpness );
	expect( rough.fraction ).toBeLessThan( sharp.fraction );

} );

// The filtering: against a 4×4 supersampled trace of every sphere pixel (edges and silhouette
// included), the default mipmapped probe must be at least as close as a cube target without
// mipmaps (no blur, but aliasing where the mirror minifies the room), for every material.
for ( const material of [ 'basic', 'lambert', 'phong', 'standard', 'physical' ] as const ) {

	test( `mirror filtering matches a supersampled trace: ${material}`, async ( { oracle } ) => {

		test.setTimeout( 300_000 );
		const pbr = material === 'standard' || material === 'physical';
		const { page, problems } = oracle;
		const run = ( v: Partial<ReflectionVariant> ) => page.evaluate( ( variant ) => window.runReflectionOracle( variant ),
			{ material, source: 'capture', oriented: false, correction: true, ...v } as ReflectionVariant ) as Promise<OracleResult>;
		const mipmapped = await run( {} );
		const flat = await run( { mipmaps: false } );
		const plain = await run( { correction: false } );
		// The GPU's own level (implicit derivatives), the lookup before this fix: blurrier than the truth.
		// (PBR materials read the PMREM instead, which this lookup does not touch.)
		const implicit = pbr ? mipmapped : await run( { mirrorLookup: 'return textureCube( envMap, environmentDirection );' } );
		const f = ( r: OracleResult ) => `${r.supersampledError.toFixed( 2 )}/255 (silhouette ${r.silhouetteError.toFixed( 2 )}, cells ` +
			`${( r.fraction * 100 ).toFixed( 1 )}%)`;
		console.log( `${material}: default probe ${f( mipmapped )}; no-mipmap target ${f( flat )}; plain envMap ${f( plain )}; implicit level ` +
			`${f( implicit )}` );

		expect( problems.errors ).toEqual( [] );
		expect( mipmapped.supersampledError ).toBeLessThanOrEqual( flat.supersampledError + 0.05 );
		// No aliasing traded for the sharpness: the minified band is no worse than the no-mipmap target's either.
		expect( mipmapped.silhouetteError ).toBeLessThanOrEqual( flat.silhouetteError + 0.05 );
		// Negative control: the uncorrected envMap is far from the truth by the same measure.
		expect( plain.supersampledError ).toBeGreaterThan( 2 * mipmapped.supersampledError );
		if ( ! pbr ) {

			// Negative control of the filtering itself: the implicit level must fail the first bound.
			expect( implicit.supersampledError ).toBeGreaterThan( flat.supersampledError + 1 );

		}

	} );

}
