// Every snippet of the README and docs/ (tests/snippets/*.ts, shown there verbatim) runs as written and
// renders what its text says; each check has a negative control the same test must reject.
import { expect, test, type Page } from '@playwright/test';
import { watchPage } from './support/page.js';
import { watchLibraryWarnings } from './support/warnings.js';

type Vec3 = [ number, number, number ];
type RGB = [ number, number, number ];

const luminance = ( [ r, g, b ]: RGB ) => 0.2126 * r + 0.7152 * g + 0.0722 * b;
/** Where the ray from `from` through `through` meets the floor plane y = `y`. */
const onPlaneY = ( from: Vec3, through: Vec3, y = 0 ): Vec3 => {

	const t = ( from[ 1 ] - y ) / ( from[ 1 ] - through[ 1 ] );
	return [ from[ 0 ] + t * ( through[ 0 ] - from[ 0 ] ), y, from[ 2 ] + t * ( through[ 2 ] - from[ 2 ] ) ];

};

async function openSnippet( page: Page, name: string ): Promise<{ errors: string[]; warnings: string[] }> {

	const warnings = watchLibraryWarnings( page );
	const problems = await watchPage( page );
	await page.goto( `/tests/browser/pages/snippet.html?name=${name}` );
	await page.waitForFunction( () => window.__snippet && ( window.__snippet.frames >= 3 || window.__snippet.error !== null ), null,
		{ timeout: 90_000 } );
	return { errors: problems.errors, warnings };

}

const colourAt = ( page: Page, point: Vec3 ) => page.evaluate( ( p ) => window.__snippet!.colourAt( p ), point );
const positionOf = ( page: Page, kind: string ) => page.evaluate( ( k ) => window.__snippet!.find( k )!.position.toArray(),
	kind ) as Promise<Vec3>;
const waitFrames = ( page: Page, count = 2 ) => page.evaluate( ( n ) => window.__snippet!.waitFrames( n ), count );

test( 'quick start: the mirror ball reflects the walls the probe baked (behind the camera blue, left green, right red)', async ( { page } ) => {

	const problems = await openSnippet( page, 'quick-start' );
	// Points on the ball (centre (0, 1.4, 0), radius 0.8) facing the camera, and 60° to each side.
	const front: Vec3 = [ 0, 1.4, 0.8 ];
	const left: Vec3 = [ - 0.8 * Math.sin( Math.PI / 3 ), 1.4, 0.8 * Math.cos( Math.PI / 3 ) ];
	const right: Vec3 = [ 0.8 * Math.sin( Math.PI / 3 ), 1.4, 0.8 * Math.cos( Math.PI / 3 ) ];
	const [ f, l, r ] = [ await colourAt( page, front ), await colourAt( page, left ), await colourAt( page, right ) ];
	console.log( `quick start: front ${f}, left ${l}, right ${r}` );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	expect( f[ 2 ] - Math.max( f[ 0 ], f[ 1 ] ), 'front reflects the blue +z wall' ).toBeGreaterThan( 40 );
	expect( l[ 1 ] - Math.max( l[ 0 ], l[ 2 ] ), 'left reflects the green -x wall' ).toBeGreaterThan( 40 );
	expect( r[ 0 ] - Math.max( r[ 1 ], r[ 2 ] ), 'right reflects the red +x wall' ).toBeGreaterThan( 40 );

	// Control: without the probe the metal ball reflects nothing.
	expect( await page.evaluate( () => window.__snippet!.removeProbes() ) ).toBe( 1 );
	await waitFrames( page );
	const bare = await colourAt( page, front );
	console.log( `quick start without the probe: front ${bare}` );
	expect( bare[ 2 ] - Math.max( bare[ 0 ], bare[ 1 ] ) ).toBeLessThan( 20 );

} );

/** The floor under the window's light (the ray through the window's centre) and in the sill's shadow. */
async function windowFloorPoints( page: Page ): Promise<{ sun: Vec3; lit: Vec3; sill: Vec3 }> {

	const sun = await positionOf( page, 'PointLight' );
	// The sill is at y = 1 in the x = 3 wall: from a sun at y 5, x 7 the floor within 1 of the
	// wall (x > 2) is behind the wall below the window, whatever the sun's z.
	return { sun, lit: onPlaneY( sun, [ 3, 1.6, 0 ] ), sill: [ 2.6, 0, 0 ] };

}

test( 'soft shadows: the window\'s light on the floor, the wall below the sill in shadow', async ( { page } ) => {

	const problems = await openSnippet( page, 'soft-shadows' );
	const { sun, lit, sill } = await windowFloorPoints( page );
	const [ l, s ] = [ luminance( await colourAt( page, lit ) ), luminance( await colourAt( page, sill ) ) ];
	console.log( `soft shadows: sun z ${sun[ 2 ].toFixed( 2 )}, lit patch ${l.toFixed( 0 )}, below the sill ${s.toFixed( 0 )}` );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	expect( l - s ).toBeGreaterThan( 60 );

	// Control: without the cubemap's shadow the floor by the wall (nearer the sun) is at least as bright.
	expect( await page.evaluate( () => window.__snippet!.removeProbes() ) ).toBe( 2 );
	await waitFrames( page );
	const after = await windowFloorPoints( page );
	const [ l2, s2 ] = [ luminance( await colourAt( page, after.lit ) ), luminance( await colourAt( page, after.sill ) ) ];
	console.log( `soft shadows without the probe: lit patch ${l2.toFixed( 0 )}, below the sill ${s2.toFixed( 0 )}` );
	expect( s2 ).toBeGreaterThan( l2 - 15 );

} );

test( 'together with shadow maps: the ball\'s shadow-map shadow lies inside the window\'s patch of light', async ( { page } ) => {

	const problems = await openSnippet( page, 'shadow-maps' );
	await waitFrames( page );
	const measure = async () => {

		const { sun } = await windowFloorPoints( page );
		// Lit reference: the floor under the window's side away from the sun's z (the window's
		// centre lies almost on the ball's own shadow line).
		const lit = onPlaneY( sun, [ 3, 1.6, sun[ 2 ] >= 0 ? - 0.8 : 0.8 ] );
		const ball = await positionOf( page, 'SphereGeometry' );
		const shadow = onPlaneY( sun, ball );
		return { sun, lit: luminance( await colourAt( page, lit ) ), shadow: luminance( await colourAt( page, shadow ) ) };

	};

	const m = await measure();
	console.log( `shadow maps: sun z ${m.sun[ 2 ].toFixed( 2 )}, lit patch ${m.lit.toFixed( 0 )}, ball's shadow ${m.shadow.toFixed( 0 )}` );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	expect( m.lit - m.shadow ).toBeGreaterThan( 60 );

	// Control: the ball casting no shadow, the same point is in the light.
	await page.evaluate( () => {

		window.__snippet!.find( 'SphereGeometry' )!.castShadow = false;

	} );
	await waitFrames( page );
	const c = await measure();
	console.log( `shadow maps, ball casting none: lit patch ${c.lit.toFixed( 0 )}, ball's shadow point ${c.shadow.toFixed( 0 )}` );
	expect( c.lit - c.shadow ).toBeLessThan( 25 );

} );

test( 'StereoReflector: the red ball shows in the mirror where its mirror image projects', async ( { page } ) => {

	const problems = await openSnippet( page, 'mirror' );
	const ball = await positionOf( page, 'SphereGeometry' );
	const image: Vec3 = [ ball[ 0 ], ball[ 1 ], - 4 - ball[ 2 ] ]; // mirrored in the plane z = -2
	const seen = await colourAt( page, image );
	console.log( `mirror: at the ball's mirror image ${seen}` );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	expect( seen[ 0 ] - Math.max( seen[ 1 ], seen[ 2 ] ) ).toBeGreaterThan( 50 );

	await page.evaluate( () => {

		window.__snippet!.find( 'PlaneGeometry' )!.visible = false;

	} );
	await waitFrames( page );
	const control = await colourAt( page, image );
	console.log( `mirror hidden: ${control}` );
	expect( control[ 0 ] - Math.max( control[ 1 ], control[ 2 ] ) ).toBeLessThan( 20 );

} );

test( 'StereoReflector as a drop-in: the same options give three\'s Reflector\'s pixels', async ( { page } ) => {

	const sample = async ( query: string ) => {

		const problems = await openSnippet( page, `reflector-swap${query}` );
		const ball = await positionOf( page, 'SphereGeometry' );
		const image: Vec3 = [ ball[ 0 ], ball[ 1 ], - 4 - ball[ 2 ] ]; // mirrored in the plane z = -2
		const beside: Vec3 = [ - 1, 1.5, - 2 ]; // the mirror away from the ball's image
		return { problems, image: await colourAt( page, image ), beside: await colourAt( page, beside ) };

	};

	const ours = await sample( '' );
	const three = await sample( '&three' );
	console.log( `reflector swap: StereoReflector ${ours.image} / ${ours.beside}, three's Reflector ${three.image} / ${three.beside}` );
	expect( ours.problems.errors ).toEqual( [] );
	expect( ours.problems.warnings ).toEqual( [] );
	expect( ours.image[ 0 ] - Math.max( ours.image[ 1 ], ours.image[ 2 ] ), 'the ball shows in the mirror' ).toBeGreaterThan( 40 );
	for ( let c = 0; c < 3; c ++ ) {

		expect( Math.abs( ours.image[ c ] - three.image[ c ] ), `channel ${c} at the ball's image` ).toBeLessThanOrEqual( 2 );
		expect( Math.abs( ours.beside[ c ] - three.beside[ c ] ), `channel ${c} beside it` ).toBeLessThanOrEqual( 2 );

	}

	// Control: the ball's image is not the mirror's colour elsewhere (the comparison can see a difference).
	expect( Math.abs( ours.image[ 0 ] - ours.beside[ 0 ] ) ).toBeGreaterThan( 40 );

} );

test( 'combined mode: the moving ball\'s reflection in the lake is lit on its underside (the ambient shares its layer)', async ( { page } ) => {

	const problems = await openSnippet( page, 'combined' );
	const reflected = async () => {

		const ball = await positionOf( page, 'SphereGeometry' );
		const image: Vec3 = [ ball[ 0 ], 2 * 0.01 - ball[ 1 ] + 0.3, ball[ 2 ] ]; // near the bottom of the ball's image
		return colourAt( page, image );

	};

	const seen = await reflected();
	console.log( `combined: reflected underside ${seen}` );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	expect( seen[ 0 ] - seen[ 2 ], 'orange, not the room behind' ).toBeGreaterThan( 40 );
	expect( luminance( seen ) ).toBeGreaterThan( 60 );

	// Control: the ambient light off the dynamic layer leaves the reflected underside black.
	await page.evaluate( () => {

		window.__snippet!.find( 'AmbientLight' )!.layers.disable( 3 );

	} );
	await waitFrames( page );
	const dark = await reflected();
	console.log( `combined, ambient on layer 0 only: ${dark}` );
	expect( luminance( dark ) ).toBeLessThan( 0.5 * luminance( seen ) );

} );

test( 'onEyeCameras: the portal shows the other world, drawn into the eye\'s own texture by the hook', async ( { page } ) => {

	const problems = await openSnippet( page, 'eye-cameras' );
	const corner = await colourAt( page, [ 0.45, 2.05, - 1 ] ); // the other world's blue background
	const centre = await colourAt( page, [ 0, 1.6, - 1 ] ); // its cube, seen face on by the eye
	console.log( `eye cameras: portal corner ${corner}, centre ${centre}` );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	// An empty target would be black, this world's background is grey (0x222222).
	expect( corner[ 2 ] - Math.max( corner[ 0 ], corner[ 1 ] ) ).toBeGreaterThan( 40 );
	expect( centre[ 2 ] ).toBeGreaterThan( 150 );
	expect( Math.abs( centre[ 0 ] - corner[ 0 ] ) + Math.abs( centre[ 1 ] - corner[ 1 ] ), 'the cube differs from the background' )
		.toBeGreaterThan( 60 );

} );

test( 'probe group: one mirror material reflects the warm room in the warm room and the cool room in the cool one', async ( { page } ) => {

	const problems = await openSnippet( page, 'probe-group' );
	// Each ball's point 30° below its front reflects its own room's floor, straight down.
	const [ warm, cool ] = [ await colourAt( page, [ - 3, 0.35, 1.106 ] ), await colourAt( page, [ 3, 0.35, 1.106 ] ) ];
	console.log( `probe group: warm ball ${warm}, cool ball ${cool}` );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	expect( warm[ 0 ] - warm[ 2 ], 'the warm ball reflects the warm floor' ).toBeGreaterThan( 40 );
	expect( cool[ 2 ] - cool[ 0 ], 'the cool ball reflects the cool floor' ).toBeGreaterThan( 40 );

	// Control: without the group the metal balls reflect nothing.
	expect( await page.evaluate( () => window.__snippet!.removeProbes() ) ).toBe( 1 );
	await waitFrames( page );
	const [ bareWarm, bareCool ] = [ await colourAt( page, [ - 3, 0.35, 1.106 ] ), await colourAt( page, [ 3, 0.35, 1.106 ] ) ];
	console.log( `probe group without the group: ${bareWarm}, ${bareCool}` );
	expect( bareWarm[ 0 ] - bareWarm[ 2 ] ).toBeLessThan( 20 );
	expect( bareCool[ 2 ] - bareCool[ 0 ] ).toBeLessThan( 20 );

} );

/** The wall (0 +x red, 1 −x green, 4 +z blue; −1 another or too near an edge) the ray leaves the quick start's room by. */
function wallHit( origin: Vec3, dir: Vec3 ): number {

	const min = [ - 5, 0, - 4 ], max = [ 5, 4, 4 ];
	let best = Infinity, axis = 0;
	for ( let k = 0; k < 3; k ++ ) {

		if ( dir[ k ] === 0 ) continue;
		const t = ( ( dir[ k ] > 0 ? max[ k ] : min[ k ] ) - origin[ k ] ) / dir[ k ];
		if ( t < best ) [ best, axis ] = [ t, k ];

	}

	const hit = origin.map( ( o, k ) => o + best * dir[ k ] );
	const nearEdge = [ 0, 1, 2 ].some( ( k ) => k !== axis && ( hit[ k ] - min[ k ] < 0.4 || max[ k ] - hit[ k ] < 0.4 ) );
	const face = axis * 2 + ( dir[ axis ] > 0 ? 0 : 1 );
	return nearEdge || ! [ 0, 1, 4 ].includes( face ) ? - 1 : face;

}

/** Where the corrected and the uncorrected lookup of a ball (radius 0.6) see different coloured walls, seen from the camera. */
function disagreeingPoints( centre: Vec3, eye: Vec3, probe: Vec3 ): Array<{ point: Vec3; fromSurface: number; fromProbe: number }> {

	const points: Array<{ point: Vec3; fromSurface: number; fromProbe: number }> = [];
	for ( let degrees = - 60; degrees <= 60; degrees += 2 ) {

		const n: Vec3 = [ Math.sin( degrees * Math.PI / 180 ), 0, Math.cos( degrees * Math.PI / 180 ) ];
		const point = centre.map( ( c, k ) => c + 0.6 * n[ k ] ) as Vec3;
		const view = point.map( ( p, k ) => p - eye[ k ] );
		const length = Math.hypot( ...view );
		const v = view.map( ( x ) => x / length );
		const vn = v[ 0 ] * n[ 0 ] + v[ 1 ] * n[ 1 ] + v[ 2 ] * n[ 2 ];
		const r = v.map( ( x, k ) => x - 2 * vn * n[ k ] ) as Vec3;
		const fromSurface = wallHit( point, r ), fromProbe = wallHit( probe, r );
		if ( fromSurface >= 0 && fromProbe >= 0 && fromSurface !== fromProbe ) points.push( { point, fromSurface, fromProbe } );

	}

	return points;

}

test( 'the uncorrected lookup for comparison: the plain envMap ball shows the wall seen from C, the bound ball the wall its own ray meets', async ( { page } ) => {

	test.setTimeout( 240_000 ); // two PBR balls at full size on SwiftShader
	const problems = await openSnippet( page, 'uncorrected-comparison' );
	const eye: Vec3 = [ 0, 1.4, 3.5 ], probe: Vec3 = [ 0.5, 1.4, 0.3 ];
	const channel = ( face: number ) => ( { 0: 0, 1: 1, 4: 2 } as Record<number, number> )[ face ];
	const dominates = ( c: RGB, k: number ) => c[ k ] - Math.max( ...c.filter( ( _, j ) => j !== k ) );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	const balls = [ { name: 'bound', centre: [ - 1.2, 1.4, 1 ] as Vec3, corrected: true }, { name: 'plain envMap', centre: [ 1, 1.4, 1 ] as Vec3, corrected: false } ];
	const cases = balls.flatMap( ( ball ) => disagreeingPoints( ball.centre, eye, probe ).map( ( point ) => ( { ...ball, ...point } ) ) );
	for ( const ball of balls ) expect( cases.filter( ( c ) => c.name === ball.name ).length, `${ball.name}: points where the two lookups disagree` ).toBeGreaterThan( 0 );
	// All points from one frame, in one call (each read copies the canvas).
	const seen = await page.evaluate( ( points ) => points.map( ( p ) => window.__snippet!.colourAt( p ) ), cases.map( ( c ) => c.point ) );
	cases.forEach( ( { name, point, corrected, fromSurface, fromProbe }, i ) => {

		const expected = corrected ? fromSurface : fromProbe, other = corrected ? fromProbe : fromSurface;
		console.log( `${name} at ${point.map( ( x ) => x.toFixed( 2 ) )}: ${seen[ i ]}, expects wall ${expected}, the other lookup's ${other}` );
		expect( dominates( seen[ i ], channel( expected ) ), `${name}: the wall its lookup sees` ).toBeGreaterThan( 30 );
		// Control: the other lookup's wall is not what shows.
		expect( dominates( seen[ i ], channel( other ) ), `${name}: not the other lookup's wall` ).toBeLessThan( 0 );

	} );

} );

test( 'refraction: through the middle of the glass ball the yellow wall behind it shows, not the blue one behind the camera', async ( { page } ) => {

	test.setTimeout( 180_000 );
	const problems = await openSnippet( page, 'refraction' );
	const middle: Vec3 = [ 0, 1.4, 0.8 ]; // the ball's point facing the camera: the ray goes straight through to −z
	const seen = await colourAt( page, middle );
	console.log( `refraction: the ball's middle ${seen}` );
	expect( problems.errors ).toEqual( [] );
	expect( problems.warnings ).toEqual( [] );
	expect( Math.min( seen[ 0 ], seen[ 1 ] ) - seen[ 2 ], 'the yellow −z wall (red and green, little blue)' ).toBeGreaterThan( 50 );

	// Control: unbound, the white ball shows no wall through it.
	expect( await page.evaluate( () => window.__snippet!.removeProbes() ) ).toBe( 1 );
	await waitFrames( page );
	const bare = await colourAt( page, middle );
	console.log( `refraction without the probe: ${bare}` );
	expect( Math.min( bare[ 0 ], bare[ 1 ] ) - bare[ 2 ] ).toBeLessThan( 20 );

} );
