// StereoReflector in emulated WebXR (iwer, Quest 3 profile, stereo, IPD 0.3 m, fixed pose): each
// eye's reflection where the mirrored, projected marker says, no framebuffer switch inside the eye
// pass, no passes for a mirror no eye sees, combined mode against a CPU computation, and no
// leaks over 20 sessions. Every check has a variant it must reject.
import { expect, test, type Page } from '@playwright/test';
import {
	CANVAS, centroid, decodeCanvas, isGreen, isRed, mirrorAcross, openStereoPage, projectToCanvas, type EyeCamera,
} from './support/xrStereo.js';

const HALF = CANVAS.width / 2;

type XRTest = Window[ '__xrTest' ];
type Build = Parameters<XRTest[ 'build' ]>;

async function build( page: Page, ...args: Build ): Promise<void> {

	await page.evaluate( ( a ) => window.__xrTest.build( ...( a as Build ) ), args );

}

const frames = ( page: Page, n: number ) => page.evaluate( ( count ) => window.__xrTest.frames( count ), n );
const enter = ( page: Page ) => page.evaluate( () => window.__xrTest.enter() );
const exit = ( page: Page ) => page.evaluate( () => window.__xrTest.exit() );
const eyes = ( page: Page ) => page.evaluate( () => window.__xrTest.eyes() ) as Promise<EyeCamera[]>;
const canvas = async ( page: Page ) => decodeCanvas( await page.evaluate( () => window.__xrTest.canvas() ) );

test.describe( 'StereoReflector in WebXR', () => {

	test( 'per eye: the marker\'s reflection is where its mirror image projects in each eye; one shared texture misses in the right eye', async ( { page } ) => {

		const problems = await openStereoPage( page );
		await build( page, 'mirror' );
		await enter( page );
		await frames( page, 3 );

		const cameras = await eyes( page );
		expect( cameras ).toHaveLength( 2 );
		const plane = await page.evaluate( () => window.__xrTest.mirrorPlane() );
		const image = mirrorAcross( await page.evaluate( () => window.__xrTest.markerPosition() ), plane );
		const expected = cameras.map( ( eye ) => projectToCanvas( image, eye ) );

		const measure = async () => {

			const png = await canvas( page );
			return [ 0, 1 ].map( ( i ) => centroid( png, { x0: i * HALF, x1: ( i + 1 ) * HALF, y0: 0, y1: CANVAS.height }, isRed ) );

		};

		const own = await measure();
		const ownErrors = own.map( ( blob, i ) => Math.abs( blob.x - expected[ i ].x ) );
		for ( const blob of own ) expect( blob.count, 'the reflection shows in both eyes' ).toBeGreaterThan( 4 );
		// Columns within each eye's half: the eyes see the reflection in different places.
		const columns = expected.map( ( e, i ) => e.x - i * HALF );
		expect( Math.abs( columns[ 0 ] - columns[ 1 ] ), 'the two eyes\' expected columns differ' ).toBeGreaterThan( 5 );

		await page.evaluate( () => window.__xrTest.shareLeftTexture( true ) );
		await frames( page, 2 );
		const shared = await measure();
		const sharedErrors = shared.map( ( blob, i ) => Math.abs( blob.x - expected[ i ].x ) );

		test.info().annotations.push( { type: 'measured',
			description: `per-eye column error L ${ownErrors[ 0 ].toFixed( 2 )} px, R ${ownErrors[ 1 ].toFixed( 2 )} px; shared left texture: L ` +
				`${sharedErrors[ 0 ].toFixed( 2 )} px, R ${sharedErrors[ 1 ].toFixed( 2 )} px; expected columns L ${columns[ 0 ].toFixed( 2 )}, R ` +
					`${columns[ 1 ].toFixed( 2 )}` } );
		console.log( test.info().annotations.at( - 1 )?.description );

		expect( ownErrors[ 0 ], 'left eye' ).toBeLessThan( 1.5 );
		expect( ownErrors[ 1 ], 'right eye' ).toBeLessThan( 1.5 );
		expect( sharedErrors[ 0 ], 'shared texture: the left eye is still right' ).toBeLessThan( 1.5 );
		expect( shared[ 1 ].count, 'shared texture: the right eye shows a marker' ).toBeGreaterThan( 4 );
		expect( sharedErrors[ 1 ], 'shared texture: the right eye misses' ).toBeGreaterThan( 1.5 );
		expect( problems.errors ).toEqual( [] );

	} );

	test( 'no framebuffer switch between the first and the last eye draw of the main pass; three\'s Reflector has one', async ( { page } ) => {

		const problems = await openStereoPage( page );

		const switchesInsideEyePass = async ( threeReflector: boolean ) => {

			await build( page, 'mirror', { threeReflector } );
			await enter( page );
			const log = await page.evaluate( () => window.__xrTest.record( 3 ) );
			await exit( page );

			// The main pass draws into the XR layer's framebuffer: iwer's is the default one (0).
			const main = log.map( ( e, i ) => ( e.kind === 'draw' && e.framebuffer === 0 ? i : - 1 ) ).filter( ( i ) => i >= 0 );
			expect( main.length, 'main-pass draws' ).toBeGreaterThan( 0 );
			const first = main[ 0 ], last = main[ main.length - 1 ];
			const eyesDrawn = new Set( main.map( ( i ) => log[ i ].viewport?.[ 0 ] ) );
			expect( [ ...eyesDrawn ].sort( ( a, b ) => ( a ?? 0 ) - ( b ?? 0 ) ), 'both eyes are drawn in the main pass' ).toEqual( [ 0, HALF ] );
			const reflectionDraws = log.filter( ( e ) => e.kind === 'draw' && e.framebuffer !== 0 ).length;
			const switches = log.slice( first, last + 1 ).filter( ( e ) => e.kind === 'bind' && e.framebuffer !== 0 ).length;
			const reflectionDrawsBefore = log.slice( 0, first ).filter( ( e ) => e.kind === 'draw' && e.framebuffer !== 0 ).length;
			return { switches, reflectionDraws, reflectionDrawsBefore };

		};

		const ours = await switchesInsideEyePass( false );
		expect( ours.reflectionDrawsBefore, 'the reflection passes ran, before the main pass' ).toBeGreaterThan( 0 );
		expect( ours.reflectionDraws ).toBe( ours.reflectionDrawsBefore );
		expect( ours.switches, 'framebuffer switches inside the eye pass' ).toBe( 0 );

		const nested = await switchesInsideEyePass( true );
		expect( nested.reflectionDraws, 'three\'s Reflector rendered its reflection' ).toBeGreaterThan( 0 );
		expect( nested.switches, 'three\'s Reflector switches framebuffers inside the eye pass' ).toBeGreaterThan( 0 );
		expect( problems.errors ).toEqual( [] );

	} );

	test( 'a mirror no eye sees (behind the viewer, or seen from behind) gets zero reflection passes', async ( { page } ) => {

		const problems = await openStereoPage( page );
		const passesFor = async ( placement: 'front' | 'behind' | 'backfacing' | 'rightEyeOnly' ) => {

			await build( page, 'mirror', { placement } );
			await enter( page );
			const log = await page.evaluate( () => window.__xrTest.record( 3 ) );
			const info = await page.evaluate( () => window.__xrTest.info() );
			await exit( page );
			const offscreenDraws = log.filter( ( e ) => e.kind === 'draw' && e.framebuffer !== 0 ).length;
			return { passes: info?.passes, skipped: info?.skipped, offscreenDraws };

		};

		const front = await passesFor( 'front' );
		expect( front, 'in front of both eyes: a pass per eye (the counter counts)' ).toMatchObject( { passes: 2, skipped: 0 } );
		expect( front.offscreenDraws ).toBeGreaterThan( 0 );

		const one = await passesFor( 'rightEyeOnly' );
		expect( one, 'seen by the right eye only: one pass' ).toMatchObject( { passes: 1, skipped: 1 } );
		expect( one.offscreenDraws ).toBeGreaterThan( 0 );

		for ( const placement of [ 'behind', 'backfacing' ] as const ) {

			const culled = await passesFor( placement );
			expect( culled, placement ).toEqual( { passes: 0, skipped: 2, offscreenDraws: 0 } );

		}

		expect( problems.errors ).toEqual( [] );

	} );

	test( 'a mirror seen in another mirror renders its pass inside that mirror\'s pass, not inside the eye pass', async ( { page } ) => {

		const problems = await openStereoPage( page );
		await build( page, 'mirror', { facingMirror: true } );
		await enter( page );
		const log = await page.evaluate( () => window.__xrTest.record( 3 ) );
		const first = await page.evaluate( () => window.__xrTest.info() );
		const second = await page.evaluate( () => window.__xrTest.info( 'second mirror' ) );
		await exit( page );

		expect( first ).toMatchObject( { passes: 2, nested: 0 } );
		// Behind the viewer: no pass of its own; one nested pass in each of the first mirror's eye passes.
		expect( second ).toEqual( { passes: 0, skipped: 2, nested: 2 } );
		const main = log.map( ( e, i ) => ( e.kind === 'draw' && e.framebuffer === 0 ? i : - 1 ) ).filter( ( i ) => i >= 0 );
		const inside = log.slice( main[ 0 ], main[ main.length - 1 ] + 1 ).filter( ( e ) => e.kind === 'bind' && e.framebuffer !== 0 ).length;
		expect( inside, 'framebuffer switches inside the eye pass' ).toBe( 0 );
		expect( problems.errors, 'no feedback loop, no recursion' ).toEqual( [] );

	} );

	test( 'combined: the dynamic sphere\'s and the static room\'s reflections are where the mirror and the projection put them; the uncorrected probe and the probe alone miss', async ( { page } ) => {

		const problems = await openStereoPage( page );
		await build( page, 'combined' );
		await enter( page );
		await frames( page, 3 );
		const cameras = await eyes( page );
		const plane = await page.evaluate( () => window.__xrTest.mirrorPlane() );
		const { STATIC_MARKER, DYNAMIC_MARKER } = await page.evaluate( () => window.__xrTest.markers() );

		/** Where each eye sees the reflection of `point`, and the row of its foot on the mirror (reflections lie below it). */
		const expectations = ( point: number[] ) => cameras.map( ( eye ) => ( {
			at: projectToCanvas( mirrorAcross( point, plane ), eye ),
			foot: projectToCanvas( [ point[ 0 ], - plane[ 3 ], point[ 2 ] ], eye ).y,
		} ) );

		const find = ( png: ReturnType<typeof decodeCanvas>, point: number[], match: ( r: number, g: number, b: number ) => boolean ) =>
			expectations( point ).map( ( e, i ) => {

				const blob = centroid( png, { x0: i * HALF, x1: ( i + 1 ) * HALF, y0: e.foot + 1, y1: CANVAS.height }, match );
				return { blob, error: Math.hypot( blob.x - e.at.x, blob.y - e.at.y ) };

			} );

		const png = await canvas( page );
		const dynamic = find( png, DYNAMIC_MARKER, isRed );
		const staticRoom = find( png, STATIC_MARKER, isGreen );

		await page.evaluate( () => window.__xrTest.setProbeCorrection( false ) );
		await frames( page, 2 );
		const uncorrected = find( await canvas( page ), STATIC_MARKER, isGreen );

		// Without the planar pass, the sphere baked into the probe: the cubemap alone cannot place it.
		await page.evaluate( () => window.__xrTest.dynamicFromProbe() );
		await frames( page, 2 );
		const probeOnly = find( await canvas( page ), DYNAMIC_MARKER, isRed );

		const fmt = ( r: Array<{ error: number }> ) => r.map( ( e ) => e.error.toFixed( 2 ) ).join( ' / ' );
		test.info().annotations.push( { type: 'measured',
			description: `combined, error L / R in px: dynamic (planar) ${fmt( dynamic )}, static (local cubemap) ${fmt( staticRoom )}; ` +
				`controls: static uncorrected ${fmt( uncorrected )}, dynamic from the probe alone ${fmt( probeOnly )}` } );
		console.log( test.info().annotations.at( - 1 )?.description );

		for ( const r of [ ...dynamic, ...staticRoom ] ) {

			expect( r.blob.count ).toBeGreaterThan( 4 );
			expect( r.error ).toBeLessThan( 1.5 );

		}

		// The controls show the markers in the mirror, in the wrong place.
		for ( const r of [ ...uncorrected, ...probeOnly ] ) {

			expect( r.blob.count ).toBeGreaterThan( 4 );
			expect( r.error ).toBeGreaterThan( 3 );

		}

		// A group in combined mode (on the desktop camera): a group of one is its probe, pixel for
		// pixel; a two-probe group is, on every mirror pixel, the mix of the two alone by their shares.
		await exit( page );
		const { images, shares } = await page.evaluate( () => window.__xrTest.groupCombined() );
		let oneDiffers = 0, mirrorPixels = 0, mixed = 0, maxError = 0, maxFromWest = 0, maxFromEast = 0, contrast = 0;
		shares.forEach( ( s, p ) => {

			for ( let c = 0; c < 3; c ++ ) if ( images.one[ p * 4 + c ] !== images.probe[ p * 4 + c ] ) oneDiffers ++;
			if ( ! s ) return;
			mirrorPixels ++;
			if ( s.every( ( x ) => x > 0.05 && x < 0.95 ) ) mixed ++;
			for ( let c = 0; c < 3; c ++ ) {

				const k = p * 4 + c;
				maxError = Math.max( maxError, Math.abs( images.two[ k ] - ( s[ 0 ] * images.west[ k ] + s[ 1 ] * images.east[ k ] ) ) );
				maxFromWest = Math.max( maxFromWest, Math.abs( images.two[ k ] - images.west[ k ] ) );
				maxFromEast = Math.max( maxFromEast, Math.abs( images.two[ k ] - images.east[ k ] ) );
				contrast = Math.max( contrast, Math.abs( images.west[ k ] - images.east[ k ] ) );

			}

		} );
		console.log( `combined with a group: group of one differs from its probe in ${oneDiffers} values; two probes: ${mirrorPixels} mirror ` +
			`px, ${mixed} mixing both, max error ${maxError.toFixed( 2 )}/255 from the mix; ${maxFromWest}/255 from the front probe alone, ` +
				`${maxFromEast}/255 from the other alone (they differ by up to ${contrast})` );
		expect( oneDiffers ).toBe( 0 );
		expect( mirrorPixels ).toBeGreaterThan( 5000 );
		expect( mixed ).toBeGreaterThan( 2000 );
		expect( contrast ).toBeGreaterThan( 50 );
		expect( maxError ).toBeLessThanOrEqual( 2 );
		// Negative controls: either probe alone, unblended, is rejected.
		expect( maxFromWest ).toBeGreaterThan( 20 );
		expect( maxFromEast ).toBeGreaterThan( 20 );
		expect( problems.errors ).toEqual( [] );

	} );

	test( 'the passes leave the renderer as they found it: target, viewport, scissor, clear colour, autoClear, xr, shadows, background', async ( { page } ) => {

		const problems = await openStereoPage( page );
		await build( page, 'combined' ); // the mode that changes the clear colour and hides the background
		await frames( page, 2 );
		for ( const intoTarget of [ false, true ] ) {

			const { withPasses, passes, without, leaky } = await page.evaluate( ( t ) => window.__xrTest.stateAroundRender( t ), intoTarget );
			expect( passes, 'the passes ran' ).toBe( 1 );
			expect( withPasses ).toEqual( without );
			expect( withPasses.renderTarget ).toBe( intoTarget ? 'user target' : 'canvas' );
			expect( withPasses.viewport ).toEqual( [ 10, 20, 120, 60 ] );
			// The control: a per-eye hook that forgets to restore the clear colour is caught.
			expect( leaky.clearColor ).not.toBe( without.clearColor );

		}

		expect( problems.errors ).toEqual( [] );

	} );

	test( '20 sessions entered and left: GPU memory, programs and renderer state back where they started', async ( { page } ) => {

		test.setTimeout( 240_000 );
		const problems = await openStereoPage( page );
		await build( page, 'mirror' );
		await frames( page, 6 );
		const state = () => page.evaluate( () => window.__xrTest.state() );
		const before = await state();

		let inXR = before;
		for ( let cycle = 0; cycle < 20; cycle ++ ) {

			await enter( page );
			await frames( page, 2 );
			if ( cycle === 0 ) inXR = await state();
			await exit( page );
			await frames( page, 2 );

		}

		const after = await state();
		// The counter sees the reflector's textures: the right eye's exists only in XR.
		expect( inXR.memory.textures, 'textures in XR' ).toBe( before.memory.textures + 1 );
		expect( inXR.presenting ).toBe( true );
		expect( after.memory ).toEqual( before.memory );
		expect( after.programs ).toBe( before.programs );
		expect( after ).toEqual( before );
		expect( await page.evaluate( () => window.__xrTest.info() ) ).toEqual( { passes: 1, skipped: 0, nested: 0 } );
		expect( problems.errors ).toEqual( [] );

	} );

} );
