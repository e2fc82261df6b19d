// MX_reflection_probes (Third Room's extension) loaded by LocalCubemapGLTFPlugin: a hand-made file
// with a known equirectangular texture and size; a mirror ball inside reflects the room with the
// local correction (the reflection oracle's CPU trace), and the uncorrected lookup is rejected.
import { expect, test } from '@playwright/test';
import { watchPage } from './support/page.js';
import type { MXResult, MXVariant } from './pages/gltf-mx-probes.js';

test( 'MX_reflection_probes: the loaded probe reflects its texture with the local correction', async ( { page } ) => {

	test.setTimeout( 240_000 );

	const problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/gltf-mx-probes.html' );
	await page.waitForFunction( () => typeof window.runMXOracle === 'function' );
	const run = ( v: MXVariant ) => page.evaluate( ( variant ) => window.runMXOracle( variant ), v ) as Promise<MXResult>;

	for ( const [ material, oriented ] of [[ 'basic', false ], [ 'standard', true ]] as const ) {

		const corrected = await run( { material, oriented, correction: true } );
		const plain = await run( { material, oriented, correction: false } );
		console.log( `${material}${oriented ? ', oriented node' : ''}: corrected ${( corrected.fraction * 100 ).toFixed( 1 )}% of ` +
			`${corrected.considered}, plain envMap ${( plain.fraction * 100 ).toFixed( 1 )}%; face ${corrected.faceSize}²` );

		// The file: one probe, a 256² face from the 1024 × 512 panorama, C at the node (the room's centre).
		expect( corrected.probes ).toBe( 1 );
		expect( corrected.faceSize ).toBe( 256 );
		if ( ! oriented ) {

			// The room (-2.1, -1.3, -1.9)…(2.3, 1.4, 2.0) moved by (1.3, 0.9, -0.6): C its centre, the box the size about it.
			corrected.position.forEach( ( v, i ) => expect( v ).toBeCloseTo( [ 1.4, 0.95, - 0.55 ][ i ], 5 ) );
			corrected.box.forEach( ( v, i ) => expect( v ).toBeCloseTo( [ - 0.8, - 0.4, - 2.5, 3.6, 2.3, 1.4 ][ i ], 5 ) );

		}

		expect( corrected.considered, 'enough sphere pixels away from edges' ).toBeGreaterThan( 3000 );
		expect( corrected.fraction ).toBeGreaterThanOrEqual( 0.95 );
		// Negative control: the same cube without the correction must fail the same oracle.
		expect( plain.fraction ).toBeLessThan( 0.7 );
		expect( corrected.fraction - plain.fraction ).toBeGreaterThan( 0.25 );

	}

	// Memory: loading the file, drawing with its probe and disposing it 20 times leaves renderer.info where it was.
	const life = await page.evaluate( () => window.runMXLifecycle( 20 ) );
	console.log( `20 loads and disposals: geometries, textures ${life.before} → ${life.after}; held while bound in ${life.bound} of 20` );
	expect( life.bound, 'each load held its cube while bound (the measure sees it)' ).toBe( 20 );
	expect( life.after ).toEqual( life.before );
	expect( problems.errors ).toEqual( [] );

} );
