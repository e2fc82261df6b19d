// Every README snippet (tests/snippets/*.ts, the README shows them verbatim) runs as written and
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
