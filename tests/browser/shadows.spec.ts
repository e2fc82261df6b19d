// Soft shadows from the local cubemap, against analytic visibility through a rectangular window.
import { expect, test } from '@playwright/test';
import {
	GROUP_SHADOW_ROOMS, ORACLE_ROOM, SOFTNESS_ROOM, compareLitDark, floorPixel, floorPoint, windowCrossing,
	type ShadowRoom, type Vec3,
} from '../oracle/shadowRoom.js';
import { watchPage, type PageProblems } from './support/page.js';
import { ORACLE_LIGHT, ORACLE_MOVED_LIGHT, ORACLE_SOFTNESS, judgeShadowOracle } from './shadowOracleJudge.js';

let problems: PageProblems;

test.beforeEach( async ( { page } ) => {

	problems = await watchPage( page );
	await page.goto( '/tests/browser/pages/shadows.html' );
	await page.waitForFunction( () => window.shadowLab !== undefined );

} );

test.afterEach( () => {

	expect( problems.errors ).toEqual( [] );

} );

// The window oracle's lights and verdict: shared with the WebGPU entry's spec.
const LIGHT = ORACLE_LIGHT;
const MOVED_LIGHT = ORACLE_MOVED_LIGHT;

/** Mean visibility over the 3×3 pixels around a floor point. */
function at( room: ShadowRoom, image: number[], x: number, z: number ): number {

	const [ i, j ] = floorPixel( room, x, z );
	let sum = 0;
	for ( let dj = - 1; dj <= 1; dj ++ ) for ( let di = - 1; di <= 1; di ++ ) sum += image[ ( j + dj ) * room.size + i + di ];
	return sum / 9;

}

/** The floor point whose segment to a point light crosses the wall plane at (wallX, y, z). */
function floorBehind( light: Vec3, y: number, z: number, wallX = ORACLE_ROOM.window.wallX ): Vec3 {

	const t = y / light[ 1 ]; // floor at y = 0
	return [ ( wallX - t * light[ 0 ] ) / ( 1 - t ), 0, ( z - t * light[ 2 ] ) / ( 1 - t ) ];

}

test( 'oracle: the floor is lit exactly where the segment to the light passes the window; the uncorrected lookup is not', async ( { page } ) => {

	const result = await page.evaluate( ( [ a, b, s ] ) => window.shadowLab.oracle( [ a, b ], s ),
		[ LIGHT, MOVED_LIGHT, ORACLE_SOFTNESS ] as [ Vec3, Vec3, number ] );
	expect( result.captureErrors, 'capturing a scene whose floor samples the cubemap' ).toEqual( [] );
	expect( result.errors ).toEqual( [] );
	judgeShadowOracle( result, 'WebGL' );

} );

/** 10–90 % width of the shadow's side edge at z = window.z[1], along z, averaged over 5 columns at x. */
function penumbraWidth( room: ShadowRoom, image: number[], x: number ): number {

	const edge = room.window.z[ 1 ];
	const [ i0 ] = floorPixel( room, x, edge );
	const widths: number[] = [];
	for ( let i = i0 - 2; i <= i0 + 2; i ++ ) {

		const zs: number[] = [], vs: number[] = [];
		for ( let j = 0; j < room.size; j ++ ) {

			const z = floorPoint( room, i, j )[ 2 ];
			if ( Math.abs( z - edge ) < 0.45 ) {

				zs.push( z );
				vs.push( image[ j * room.size + i ] );

			}

		}

		const crossing = ( level: number ) => {

			for ( let k = 1; k < vs.length; k ++ ) {

				if ( vs[ k - 1 ] >= level && vs[ k ] < level ) return zs[ k - 1 ]
					+ ( vs[ k - 1 ] - level ) / ( vs[ k - 1 ] - vs[ k ] ) * ( zs[ k ] - zs[ k - 1 ] );

			}

			return NaN;

		};

		widths.push( crossing( 0.1 ) - crossing( 0.9 ) );

	}

	return widths.reduce( ( s, w ) => s + w, 0 ) / widths.length;

}

test( 'softness: the penumbra widens with the distance from the opening, and is ~0 at softness 0', async ( { page } ) => {

	const toLight: Vec3 = [ 1 / Math.hypot( 1, 0.7 ), 0.7 / Math.hypot( 1, 0.7 ), 0 ];
	const result = await page.evaluate( ( [ d, s ] ) => window.shadowLab.softness( d, s ), [ toLight, [ 1, 0 ]] as [ Vec3, number[] ] );
	expect( result.errors ).toEqual( [] );

	const columns = [ 1.0, 0.0, - 1.0 ]; // distances to the opening 1.22, 2.44, 3.66
	for ( const x of columns ) expect( windowCrossing( SOFTNESS_ROOM, [ x, 0, 0 ], toLight, true ).lit, `x = ${x} lies in the lit band` )
		.toBe( true );

	const soft = columns.map( ( x ) => penumbraWidth( SOFTNESS_ROOM, result.images[ 0 ], x ) );
	const sharp = columns.map( ( x ) => penumbraWidth( SOFTNESS_ROOM, result.images[ 1 ], x ) );
	console.log( `penumbra widths (m) at distances 1.22, 2.44, 3.66: softness 1 → ${soft.map( ( w ) => w.toFixed( 4 ) ).join( ', ' )}; ` +
		`softness 0 → ${sharp.map( ( w ) => w.toFixed( 4 ) ).join( ', ' )}` );

	for ( const w of [ ...soft, ...sharp ] ) expect( Number.isFinite( w ) ).toBe( true );
	expect( soft[ 1 ] ).toBeGreaterThan( soft[ 0 ] * 1.3 );
	expect( soft[ 2 ] ).toBeGreaterThan( soft[ 1 ] * 1.3 );
	for ( const w of sharp ) {

		expect( w ).toBeLessThan( 0.035 ); // about two floor pixels
		expect( w ).toBeLessThan( 0.3 * soft[ 2 ] );

	}

} );

test( 'combined with a shadow map: a dynamic object\'s shadow inside the lit patch, the cubemap\'s shadow kept, static geometry not shadowed twice', async ( { page } ) => {

	const room = ORACLE_ROOM;
	const B = floorBehind( LIGHT, 1.8, 0.2 ); // where the box's shadow falls: its centre is on the segment B → light
	const boxCentre: Vec3 = [ B[ 0 ] + 0.12 * ( LIGHT[ 0 ] - B[ 0 ] ), 0.12 * LIGHT[ 1 ], B[ 2 ] + 0.12 * ( LIGHT[ 2 ] - B[ 2 ] ) ];
	const A = floorBehind( LIGHT, 1.5, - 0.45 ); // lit through the window, far from the box's shadow
	const C: Vec3 = [ 0.5, 0, - 1.8 ]; // its segment meets the wall 0.8 beside the window: the cubemap's shadow
	expect( windowCrossing( room, A, LIGHT ).lit && windowCrossing( room, B, LIGHT ).lit ).toBe( true );
	expect( windowCrossing( room, C, LIGHT ).lit ).toBe( false );

	const softness = 1;
	const r = await page.evaluate( ( [ l, c, s ] ) => window.shadowLab.combined( l, [ 0, 0, 0 ], c, 0.3, s ),
		[ LIGHT, boxCentre, softness ] as [ Vec3, Vec3, number ] );
	expect( r.errors ).toEqual( [] );

	const v = ( image: number[], p: Vec3 ) => at( room, image, p[ 0 ], p[ 2 ] );
	const report = ( name: string, image: number[] ) => `${name}: A ${v( image, A ).toFixed( 3 )} B ${v( image, B ).toFixed( 3 )} C ` +
		`${v( image, C ).toFixed( 3 )}`;
	console.log( [ report( 'cubemap only', r.cubemapOnly ), report( 'shadow map only', r.shadowMapOnly ),
		report( 'both', r.both ) ].join( '; ' ) );

	// Both at once on the same floor.
	expect( v( r.both, A ) ).toBeGreaterThan( 0.85 );
	expect( v( r.both, B ) ).toBeLessThan( 0.15 );
	expect( v( r.both, C ) ).toBeLessThan( 0.1 );
	// Each shadow is the technique's it is said to be: without the shadow map B is lit, without the cubemap C is.
	expect( v( r.cubemapOnly, B ) ).toBeGreaterThan( 0.85 );
	expect( v( r.shadowMapOnly, C ) ).toBeGreaterThan( 0.85 );
	expect( v( r.shadowMapOnly, B ) ).toBeLessThan( 0.15 );

	// Not shadowed twice: on the dark side of the window's outline the cubemap's soft penumbra
	// survives the shadow map unchanged; with the walls in the shadow map too it is cut off hard.
	let count = 0, keptDiff = 0, twiceSum = 0, softSum = 0;
	for ( let j = 0; j < room.size; j ++ ) for ( let i = 0; i < room.size; i ++ ) {

		const from = floorPoint( room, i, j );
		const crossing = windowCrossing( room, from, LIGHT );
		const k = j * room.size + i;
		if ( ! crossing.point || crossing.lit || crossing.edgeDistance < 0.03 ) continue;
		if ( Math.hypot( from[ 0 ] - B[ 0 ], from[ 2 ] - B[ 2 ] ) < 0.5 ) continue;
		if ( r.cubemapOnly[ k ] < 0.15 || r.cubemapOnly[ k ] > 0.6 ) continue;
		count ++;
		softSum += r.cubemapOnly[ k ];
		keptDiff += Math.abs( r.both[ k ] - r.cubemapOnly[ k ] );
		twiceSum += r.twice[ k ];

	}

	console.log( `penumbra pixels on the dark side: ${count}, mean cubemap ${( softSum / count ).toFixed( 3 )}, mean |both - cubemap| ` +
		`${( keptDiff / count ).toFixed( 4 )}, mean with walls in the shadow map ${( twiceSum / count ).toFixed( 3 )}` );
	expect( count ).toBeGreaterThan( 100 );
	expect( keptDiff / count ).toBeLessThan( 0.02 );
	expect( twiceSum / count, 'negative control: walls in the shadow map shadow the penumbra twice' ).toBeLessThan( 0.05 );

} );

test( 'only the named lights are shadowed', async ( { page } ) => {

	const r = await page.evaluate( ( [ a, b ] ) => window.shadowLab.onlyNamed( a, b ), [ LIGHT, [ - 4.5, 3.5, 0.5 ]] as [ Vec3, Vec3 ] );
	expect( r.errors ).toEqual( [] );
	console.log( `light behind the solid wall: mean visibility ${r.otherWhenUnnamed.toFixed( 4 )} unnamed, ` +
		`${r.otherWhenNamed.toFixed( 4 )} named` );
	expect( r.otherWhenUnnamed ).toBeGreaterThan( 0.99 );
	expect( r.otherWhenNamed, 'control: the same light named is blocked by the wall' ).toBeLessThan( 0.02 );

} );

test( 'capture stores exact alpha (background 0, opaque 1, transparent its opacity), rebuilds the mipmaps and restores the renderer', async ( { page } ) => {

	const r = await page.evaluate( () => window.shadowLab.captureAlpha() );
	expect( r.errors ).toEqual( [] );
	const alpha = r.samples.map( ( s ) => s[ 3 ] );
	console.log( `captured alpha +x ${alpha[ 0 ]}, +z ${alpha[ 1 ]}, -z ${alpha[ 2 ]}, +y ${alpha[ 3 ]}, -y ${alpha[ 4 ]}, -x ` +
		`${alpha[ 5 ]}, -x last mip ${alpha[ 6 ]}` );
	const close = ( value: number, expected: number, what: string ) => expect( Math.abs( value - expected ), `${what}: ${value}` )
		.toBeLessThan( 0.005 );
	close( alpha[ 0 ], 1, 'opaque material (transparent: false, opacity 0.5)' );
	close( alpha[ 1 ], 0.3, 'pane of opacity 0.3' );
	close( alpha[ 2 ], 0, 'fully transparent pane' );
	close( alpha[ 3 ], 1, 'pane before an opaque plane' );
	close( alpha[ 4 ], 0.75, 'two panes of 0.5' );
	close( alpha[ 5 ], 0, 'background' );
	close( alpha[ 6 ], 0, 'background at the last mip level (mipmaps rebuilt after the alpha pass)' );

	// rgb is still the radiance reflections need.
	const [ red, , , ] = r.samples;
	expect( red[ 0 ] ).toBeGreaterThan( 0.99 );
	expect( red[ 1 ] + red[ 2 ] ).toBeLessThan( 0.01 );
	for ( let c = 0; c < 3; c ++ ) expect( Math.abs( r.samples[ 5 ][ c ] - r.background[ c ] ) ).toBeLessThan( 0.01 );

	expect( r.after ).toEqual( r.before );
	expect( r.canvasPixel.slice( 0, 3 ) ).toEqual( [ 255, 0, 0 ] );

} );

for ( const floorType of [ 'phong', 'standard', 'physical' ] as const ) {

	test( `oracle on a ${floorType} floor`, async ( { page } ) => {

		const softness = 0.25;
		const result = await page.evaluate( ( [ a, s, t ] ) => window.shadowLab.oracle( [ a ], s, t ),
			[ LIGHT, softness, floorType ] as [ Vec3, number, typeof floorType ] );
		expect( result.errors ).toEqual( [] );
		const corrected = compareLitDark( ORACLE_ROOM, result.corrected[ 0 ], LIGHT, softness );
		const uncorrected = compareLitDark( ORACLE_ROOM, result.uncorrected, LIGHT, softness );
		console.log( `${floorType}: corrected ${( 100 * corrected.agreement ).toFixed( 2 )}%, uncorrected ` +
			`${( 100 * uncorrected.agreement ).toFixed( 2 )}%` );
		expect( corrected.agreement ).toBeGreaterThanOrEqual( 0.97 );
		expect( uncorrected.agreement ).toBeLessThan( 0.85 );

	} );

}

test( 'rebinding: shadows off and on again, or another light of the same count, sample the binding in force', async ( { page } ) => {

	const other: Vec3 = [ - 4.5, 3.5, 0.5 ];
	const r = await page.evaluate( ( [ a, b ] ) => window.shadowLab.rebinding( a, b ), [ LIGHT, other ] as [ Vec3, Vec3 ] );
	expect( r.errorsAfterAgain, 'WebGL errors after shadows on → off → on' ).toEqual( [] );
	expect( r.errors ).toEqual( [] );
	const mean = ( v: number[] ) => v.reduce( ( s, x ) => s + x, 0 ) / v.length;
	const maxDiff = ( p: number[], q: number[] ) => Math.max( ...p.map( ( x, k ) => Math.abs( x - q[ k ] ) ) );

	expect( compareLitDark( ORACLE_ROOM, r.first, LIGHT, 0.25 ).agreement ).toBeGreaterThanOrEqual( 0.97 );
	expect( mean( r.unbound ), 'unbound: no cubemap shadow' ).toBeGreaterThan( 0.99 );
	expect( maxDiff( r.again, r.first ), 'bound again: the same shadow' ).toBeLessThan( 1e-3 );
	expect( mean( r.aWhenBNamed ), 'the window light, no longer named, is unshadowed' ).toBeGreaterThan( 0.99 );
	expect( mean( r.bWhenBNamed ), 'the newly named light behind the wall is blocked' ).toBeLessThan( 0.02 );

} );

test( 'a probe on a CubeTexture made elsewhere: the shadow lookup reads the face three shows in that direction', async ( { page } ) => {

	const r = await page.evaluate( () => window.shadowLab.loadedCubeTexture() );
	expect( r.errors ).toEqual( [] );
	console.log( `background shows images ${r.shown.join( ', ' )} toward +x -x +y -y +z -z; shadow visibility ` +
		`${r.visibility.map( ( v ) => v.toFixed( 3 ) ).join( ', ' )}` );
	for ( const k of r.shown ) expect( k ).toBeGreaterThanOrEqual( 0 );
	// The test can tell a mirrored lookup: opposite directions show images of different alpha.
	expect( r.alphas[ r.shown[ 0 ] ] ).not.toBe( r.alphas[ r.shown[ 1 ] ] );
	expect( r.alphas[ r.shown[ 2 ] ] ).not.toBe( r.alphas[ r.shown[ 3 ] ] );
	r.visibility.forEach( ( v, k ) => expect( Math.abs( v - ( 1 - r.alphas[ r.shown[ k ] ] ) ), `direction ${k}` ).toBeLessThan( 0.02 ) );

} );

test( 'the chunk in a hand-written ShaderMaterial gives the same oracle-exact shadow', async ( { page } ) => {

	const r = await page.evaluate( ( [ l ] ) => window.shadowLab.shaderMaterial( l, 0.25 ), [ LIGHT ] as [ Vec3 ] );
	expect( r.errors ).toEqual( [] );
	const agreement = compareLitDark( ORACLE_ROOM, r.visibility, LIGHT, 0.25 );
	console.log( `ShaderMaterial: ${( 100 * agreement.agreement ).toFixed( 2 )}%` );
	expect( agreement.agreement ).toBeGreaterThanOrEqual( 0.97 );
	expect( agreement.litFraction ).toBeGreaterThan( 0.15 );

} );

test( 'a probe group: deep in each room the room\'s own truth (the other room\'s probe fails); elsewhere exactly the renormalized mix of the single-probe shadows', async ( { page } ) => {

	test.setTimeout( 300_000 );
	const softness = 0.25;
	const r = await page.evaluate( ( s ) => window.shadowLab.groupShadows( s ), softness );
	expect( r.errors ).toEqual( [] );
	const { rooms: [ west, east ], light } = GROUP_SHADOW_ROOMS;
	const deepWest = ( from: Vec3 ) => from[ 2 ] < 0.5; // the east probe's influence starts at z = 0.5

	const agreement = ( room: ShadowRoom, image: number[], include?: ( from: Vec3 ) => boolean ) => compareLitDark( room, image, light,
		softness, 1, include );
	const westGroup = agreement( west, r.rooms[ 0 ].group, deepWest );
	const westOther = agreement( west, r.rooms[ 0 ].alone[ 1 ], deepWest );
	const eastGroup = agreement( east, r.rooms[ 1 ].group );
	const eastOther = agreement( east, r.rooms[ 1 ].alone[ 0 ] );
	console.log( `group shadows: deep west ${( 100 * westGroup.agreement ).toFixed( 2 )}% of ${westGroup.compared} (lit ` +
		`${( 100 * westGroup.litFraction ).toFixed( 1 )}%), east probe alone there ${( 100 * westOther.agreement ).toFixed( 2 )}%; ` +
		`east room ${( 100 * eastGroup.agreement ).toFixed( 2 )}% of ${eastGroup.compared} (lit ` +
			`${( 100 * eastGroup.litFraction ).toFixed( 1 )}%), west probe alone there ${( 100 * eastOther.agreement ).toFixed( 2 )}%` );
	for ( const a of [ westGroup, eastGroup ] ) {

		expect( a.litFraction ).toBeGreaterThan( 0.1 );
		expect( a.agreement ).toBeGreaterThanOrEqual( 0.97 );

	}

	// Negative controls: the other room's probe alone (the front, unblended probe in the west).
	expect( westOther.agreement ).toBeLessThan( 0.85 );
	expect( eastOther.agreement ).toBeLessThan( 0.85 );

	// Every pixel of both rooms: the documented mix (groupShadowWeights) of the single-probe images,
	// against the plain share-weighted mix that lets a probe whose box misses the floor light it.
	let maxError = 0, naiveError = 0, mixed = 0, contrast = 0, renormalized = 0;
	for ( const room of r.rooms ) room.group.forEach( ( v, k ) => {

		const w = [ room.weights[ 0 ][ k ], room.weights[ 1 ][ k ] ];
		const s = [ room.shares[ 0 ][ k ], room.shares[ 1 ][ k ] ];
		const alone = [ room.alone[ 0 ][ k ], room.alone[ 1 ][ k ] ];
		const expected = w[ 0 ] + w[ 1 ] > 0 ? w[ 0 ] * alone[ 0 ] + w[ 1 ] * alone[ 1 ] : 1;
		const naive = s[ 0 ] * alone[ 0 ] + s[ 1 ] * alone[ 1 ] + ( 1 - s[ 0 ] - s[ 1 ] );
		maxError = Math.max( maxError, Math.abs( v - expected ) );
		naiveError = Math.max( naiveError, Math.abs( v - naive ) );
		if ( w.every( ( x ) => x > 0.05 && x < 0.95 ) ) {

			mixed ++;
			contrast = Math.max( contrast, Math.abs( alone[ 0 ] - alone[ 1 ] ) );

		}

		if ( s.every( ( x ) => x > 0.05 ) && w.some( ( x ) => x === 0 ) ) renormalized ++;

	} );

	console.log( `group shadows mix: max error ${( 255 * maxError ).toFixed( 3 )}/255 over ${2 * west.size * west.size} px; ${mixed} px ` +
		`mix both probes (their shadows differ by up to ${contrast.toFixed( 2 )}), ` +
		`${renormalized} px where a probe with a share does not contain the floor; plain share-weighted mix off by up to ` +
			`${( 255 * naiveError ).toFixed( 1 )}/255` );
	expect( mixed ).toBeGreaterThan( 2000 );
	expect( renormalized ).toBeGreaterThan( 2000 );
	expect( contrast ).toBeGreaterThan( 0.5 );
	expect( maxError ).toBeLessThanOrEqual( 2 / 255 );
	// Negative control: the mix that ignores the boxes is rejected by the same comparison.
	expect( naiveError ).toBeGreaterThan( 0.1 );

} );
