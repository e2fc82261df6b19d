// Scenarios against the window oracle: one point light (any floor material), and the penumbra
// as softness varies.
import { DirectionalLight, PointLight } from 'three';
import { applyLocalCubemap } from 'three-local-cubemap';
import { glErrors } from '../glErrors.js';
import { setUncorrectedShadows } from '../uncorrectedShadows.js';
import { renderer, makeLab, renderFloor, measure, type FloorType } from './lab.js';
import { ORACLE_ROOM, SOFTNESS_ROOM, type Vec3 } from '../../../oracle/shadowRoom.js';

export const windowOracleScenarios = {

	/**
	 * Point light outside the window. For each light position: the corrected visibility; for the
	 * first one also the uncorrected lookup. Programs are counted after the first position is
	 * fully rendered and again after the last, the light moved in between.
	 */
	oracle( lights: Vec3[], softness: number, floorType: FloorType = 'lambert' ) {

		const lab = makeLab( ORACLE_ROOM, floorType );
		const light = new PointLight( 0xffffff, 3, 0, 0 );
		light.position.set( ...lights[ 0 ] );
		lab.scene.add( light );
		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ { light, softness } ] } );
		lab.probe.capture( renderer, lab.scene ); // the floor already samples probe.texture: feedback guard
		const captureErrors = glErrors( renderer );

		setUncorrectedShadows( lab.shadowed, true );
		const uncorrected = measure( lab, light, () => renderFloor( lab, lab.shadowed ) );
		setUncorrectedShadows( lab.shadowed, false );

		const corrected: number[][] = [];
		let programsBefore = 0;
		lights.forEach( ( position, k ) => {

			light.position.set( ...position );
			corrected.push( measure( lab, light, () => renderFloor( lab, lab.shadowed ) ) );
			if ( k === 0 ) programsBefore = renderer.info.programs?.length ?? - 1;

		} );
		const programsAfter = renderer.info.programs?.length ?? - 1;

		lab.dispose();
		return { corrected, uncorrected, programsBefore, programsAfter, captureErrors, errors: glErrors( renderer ) };

	},

	/** Directional light through the tall window, one visibility image per softness. */
	softness( toLight: Vec3, softnesses: number[] ) {

		const lab = makeLab( SOFTNESS_ROOM );
		const light = new DirectionalLight( 0xffffff, 3 );
		light.position.set( ...toLight );
		light.target.position.set( 0, 0, 0 );
		lab.scene.add( light, light.target );
		lab.probe.capture( renderer, lab.scene );
		const entry = { light, softness: softnesses[ 0 ] };
		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ entry ] } );
		const images = softnesses.map( ( softness ) => {

			entry.softness = softness; // live: read every frame
			return measure( lab, light, () => renderFloor( lab, lab.shadowed ) );

		} );
		const programs = renderer.info.programs?.length ?? - 1;
		lab.dispose();
		return { images, programs, errors: glErrors( renderer ) };

	},

};
