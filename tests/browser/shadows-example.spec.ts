// The soft-shadows example beyond its golden image: its shadows are where geometry puts them,
// each panel toggle removes its own technique's shadow, moving the light recompiles nothing.
import { expect, test } from '@playwright/test';
import type { Box3, Camera, Light, Object3D, Scene, Vector3, WebGLRenderer } from 'three';
import { openExample } from './support/page.js';

test( 'soft-shadows example: window patch, wall shadow and object shadow at computed points; toggles; no recompile', async ( { page } ) => {

	const problems = await openExample( page, 'soft-shadows' );
	const r = await page.evaluate( () => {

		const e = window.__example as {
			renderer: WebGLRenderer; scene: Scene; camera: Camera; sun: Light; box: Box3; knot: Object3D;
			windowRect: { y: number[]; z: number[] }; settings: { cubemapShadows: boolean }; applyShadows(): void;
		};
		const { renderer, scene, camera, sun, windowRect, box, knot, settings } = e;
		const gl = renderer.getContext() as WebGL2RenderingContext;
		const V = camera.position.constructor as new ( x?: number, y?: number, z?: number ) => Vector3;
		const render = () => renderer.render( scene, camera );

		// The floor point where the ray from the light through `through` lands.
		const onFloor = ( through: Vector3 ) => {

			const s = sun.position;
			const t = s.y / ( s.y - through.y );
			return new V( s.x + ( through.x - s.x ) * t, 0, s.z + ( through.z - s.z ) * t );

		};

		const midZ = ( windowRect.z[ 0 ] + windowRect.z[ 1 ] ) / 2, midY = ( windowRect.y[ 0 ] + windowRect.y[ 1 ] ) / 2;
		const paneCentre = new V( box.max.x, ( midY + windowRect.y[ 1 ] ) / 2, ( midZ + windowRect.z[ 1 ] ) / 2 ); // upper clear pane
		const beside = new V( box.max.x, paneCentre.y, windowRect.z[ 1 ] + 0.6 ); // solid wall at the same height
		const points = { lit: onFloor( paneCentre ), wall: onFloor( beside ), object: onFloor( knot.getWorldPosition( new V() ) ) };

		// Mean brightness of the 5×5 pixels around a point's projection.
		const w = renderer.domElement.width, h = renderer.domElement.height;
		const brightness = ( p: Vector3 ) => {

			const ndc = p.clone().project( camera );
			const x = Math.round( ( ndc.x + 1 ) / 2 * w ), y = Math.round( ( ndc.y + 1 ) / 2 * h );
			const px = new Uint8Array( 25 * 4 );
			gl.readPixels( x - 2, y - 2, 5, 5, gl.RGBA, gl.UNSIGNED_BYTE, px );
			let sum = 0;
			for ( let i = 0; i < 25; i ++ ) sum += px[ i * 4 ] + px[ i * 4 + 1 ] + px[ i * 4 + 2 ];
			return { value: sum / 75, inView: Math.abs( ndc.x ) < 0.95 && Math.abs( ndc.y ) < 0.95 };

		};

		const sample = () => {

			render();
			return Object.fromEntries( Object.entries( points )
				.map( ( [ k, p ] ) => [ k, brightness( p ) ] ) ) as Record<string, { value: number; inView: boolean }>;

		};

		const both = sample();
		settings.cubemapShadows = false; e.applyShadows();
		const noCubemap = sample();
		settings.cubemapShadows = true; e.applyShadows();
		sun.castShadow = false;
		const noShadowMap = sample();
		sun.castShadow = true;

		// Moving the light: uniforms only.
		render();
		const programsBefore = renderer.info.programs?.length;
		const start = sun.position.clone();
		for ( let k = 1; k <= 4; k ++ ) {

			sun.position.set( start.x, start.y - 0.2 * k, start.z + 0.5 * k );
			render();

		}

		const programsAfter = renderer.info.programs?.length;
		sun.position.copy( start );

		return { both, noCubemap, noShadowMap, programsBefore, programsAfter };

	} );

	expect( problems.errors ).toEqual( [] );
	console.log( JSON.stringify( { both: r.both, noCubemap: r.noCubemap, noShadowMap: r.noShadowMap } ) );
	for ( const k of [ 'lit', 'wall', 'object' ] ) expect( r.both[ k ].inView, `${k} point in view` ).toBe( true );

	// Through the window: lit whether or not the cubemap shadows are on.
	expect( r.both.lit.value ).toBeGreaterThan( 0.85 * r.noCubemap.lit.value );
	// Behind the solid wall: the cubemap's shadow, gone when it is toggled off, untouched by the shadow map toggle.
	expect( r.both.wall.value ).toBeLessThan( 0.5 * r.noCubemap.wall.value );
	expect( Math.abs( r.noShadowMap.wall.value - r.both.wall.value ) ).toBeLessThan( 3 );
	// Under the moving knot, inside the lit patch (as lit as the pane's point without the shadow map):
	// the shadow map's shadow, gone when it is toggled off.
	expect( r.noShadowMap.object.value ).toBeGreaterThan( 0.7 * r.both.lit.value );
	expect( r.both.object.value ).toBeLessThan( 0.6 * r.noShadowMap.object.value );
	expect( r.programsBefore ).toBeGreaterThan( 0 );
	expect( r.programsAfter ).toBe( r.programsBefore );

} );
