// Which lights are shadowed: combined with a shadow map, only the named ones, and the binding in
// force after rebinding.
import { BoxGeometry, Mesh, MeshLambertMaterial, PointLight, REVISION, SpotLight, type Light, type Material } from 'three';
import { applyLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';
import { glErrors } from '../glErrors.js';
import { renderer, makeLab, renderFloor, measure, DYNAMIC_LAYER } from './lab.js';
import { ORACLE_ROOM, type Vec3 } from '../../../oracle/shadowRoom.js';

export const lightScenarios = {

	/**
	 * A spot light with an ordinary shadow map whose camera sees only the dynamic layer, and a
	 * dynamic box on that layer (not in the cubemap). Variants: cubemap only, shadow map only,
	 * both, and both with the static walls also in the shadow map (shadowed twice).
	 */
	combined( lightPosition: Vec3, lightTarget: Vec3, boxCentre: Vec3, boxSize: number, softness: number ) {

		const lab = makeLab( ORACLE_ROOM );
		// three before r176 renders a shadow map with the viewing camera's layers and ignores
		// shadow.camera.layers (three.js #30877). There the walls keep out by their castShadow flag
		// (the README's flag way) and the camera sees the box's layer (its footprint is off the
		// points this test reads).
		const shadowCameraLayers = Number( REVISION ) >= 176;
		if ( ! shadowCameraLayers ) lab.camera.layers.enable( DYNAMIC_LAYER );
		const light = new SpotLight( 0xffffff, 3, 0, 0.7, 0, 0 );
		light.position.set( ...lightPosition );
		light.target.position.set( ...lightTarget );
		light.shadow.mapSize.set( 1024, 1024 );
		light.shadow.bias = - 0.0005;
		light.shadow.camera.near = 1;
		light.shadow.camera.far = 20;
		light.shadow.camera.layers.set( DYNAMIC_LAYER ); // dynamic objects only: static ones are the cubemap's
		lab.scene.add( light, light.target );

		const boxGeometry = new BoxGeometry( boxSize, boxSize, boxSize );
		const boxMaterial = new MeshLambertMaterial( { color: 0xff0000 } );
		const box = new Mesh( boxGeometry, boxMaterial );
		box.position.set( ...boxCentre );
		box.layers.set( DYNAMIC_LAYER );
		box.castShadow = true;
		lab.scene.add( box );

		lab.probe.capture( renderer, lab.scene ); // layer 0 only: the box is not in the cubemap
		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ { light, softness } ] } );

		const shade = ( material: Material, shadowMap: boolean, wallsInShadowMap = false ) => {

			light.castShadow = shadowMap;
			if ( wallsInShadowMap ) light.shadow.camera.layers.enable( 0 );
			if ( ! shadowCameraLayers ) for ( const wall of lab.walls ) wall.castShadow = wallsInShadowMap;
			const image = renderFloor( lab, material );
			light.shadow.camera.layers.set( DYNAMIC_LAYER );
			if ( ! shadowCameraLayers ) for ( const wall of lab.walls ) wall.castShadow = true;
			light.castShadow = false;
			return image;

		};

		const cubemapOnly = measure( lab, light, () => shade( lab.shadowed, false ) );
		const shadowMapOnly = measure( lab, light, () => shade( lab.plain, true ) );
		const both = measure( lab, light, () => shade( lab.shadowed, true ) );
		const twice = measure( lab, light, () => shade( lab.shadowed, true, true ) );

		boxGeometry.dispose();
		boxMaterial.dispose();
		lab.dispose();
		return { cubemapOnly, shadowMapOnly, both, twice, errors: glErrors( renderer ) };

	},

	/**
	 * Two point lights outside: the named one by the window, another behind the solid -x wall.
	 * Mean visibility of the other light with only the first named, and with both named.
	 */
	onlyNamed( named: Vec3, other: Vec3 ) {

		const lab = makeLab( ORACLE_ROOM );
		const a = new PointLight( 0xffffff, 3, 0, 0 );
		a.position.set( ...named );
		const b = new PointLight( 0xffffff, 3, 0, 0 );
		b.position.set( ...other );
		lab.scene.add( a, b );
		lab.probe.capture( renderer, lab.scene );
		const mean = ( v: number[] ) => v.reduce( ( s, x ) => s + x, 0 ) / v.length;

		a.intensity = 0; // measure b alone
		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ { light: a, softness: 0 } ] } );
		const otherWhenUnnamed = mean( measure( lab, b, () => renderFloor( lab, lab.shadowed ) ) );
		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ { light: a, softness: 0 }, { light: b, softness: 0 } ] } );
		const otherWhenNamed = mean( measure( lab, b, () => renderFloor( lab, lab.shadowed ) ) );
		removeLocalCubemap( lab.shadowed );

		lab.dispose();
		return { otherWhenUnnamed, otherWhenNamed, errors: glErrors( renderer ) };

	},
	/**
	 * Rebinding: shadows on → off (unbound) → on again, then the same material with another light
	 * of the same count (three reuses the cached program without onBeforeCompile). Visibility of
	 * the window light `a` and of `b` behind the solid wall after each step.
	 */
	rebinding( a: Vec3, b: Vec3 ) {

		const lab = makeLab( ORACLE_ROOM );
		const la = new PointLight( 0xffffff, 3, 0, 0 );
		la.position.set( ...a );
		const lb = new PointLight( 0xffffff, 3, 0, 0 );
		lb.position.set( ...b );
		lab.scene.add( la, lb );
		lab.probe.capture( renderer, lab.scene );
		const alone = ( light: Light, other: Light ) => {

			const intensity = other.intensity;
			other.intensity = 0;
			const v = measure( lab, light, () => renderFloor( lab, lab.shadowed ) );
			other.intensity = intensity;
			return v;

		};

		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ { light: la, softness: 0.25 } ] } );
		const first = alone( la, lb );
		removeLocalCubemap( lab.shadowed );
		const unbound = alone( la, lb );
		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ { light: la, softness: 0.25 } ] } );
		const again = alone( la, lb );
		const errorsAfterAgain = glErrors( renderer );
		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ { light: lb, softness: 0.25 } ] } );
		const aWhenBNamed = alone( la, lb );
		const bWhenBNamed = alone( lb, la );
		lab.dispose();
		return { first, unbound, again, errorsAfterAgain, aWhenBNamed, bWhenBNamed, errors: glErrors( renderer ) };

	},

};
