// The shadow chunk in a hand-written ShaderMaterial, with the probe's shadow uniforms.
import { ShaderMaterial, Vector3 } from 'three';
import { registerLocalCubemapChunks } from 'three-local-cubemap';
import { glErrors } from '../glErrors.js';
import { renderer, makeLab, renderFloor } from './lab.js';
import { ORACLE_ROOM, type Vec3 } from '../../../oracle/shadowRoom.js';

export const shaderMaterialScenarios = {

	/**
	 * A hand-written ShaderMaterial on the floor that calls localCubemapShadowVisibility() from
	 * the registered chunk with probe.shadowUniforms, writing the visibility of a point light as red.
	 */
	shaderMaterial( light: Vec3, softness: number ) {

		const lab = makeLab( ORACLE_ROOM );
		lab.probe.capture( renderer, lab.scene );
		registerLocalCubemapChunks();
		const material = new ShaderMaterial( {
			defines: { USE_LOCAL_CUBEMAP: '', LOCAL_CUBEMAP_SHADOWS: 1 },
			uniforms: {
				localCubemap: lab.probe.uniform,
				...lab.probe.shadowUniforms, // map, max level, flip: what applyLocalCubemap binds
				lightPosition: { value: new Vector3( ...light ) },
				softness: { value: softness },
			},
			vertexShader: `
				#include <common>
				#include <localcubemap_pars_vertex>
				void main() {
					vec3 transformed = position;
					#include <localcubemap_vertex>
					gl_Position = projectionMatrix * viewMatrix * vec4( vLocalCubemapWorldPosition, 1.0 );
				}`,
			fragmentShader: `
				#include <common>
				#include <localcubemap_pars_fragment>
				#include <localcubemap_shadow_pars_fragment>
				uniform vec3 lightPosition;
				uniform float softness;
				void main() {
					float v = localCubemapShadowVisibility( vLocalCubemapWorldPosition, lightPosition - vLocalCubemapWorldPosition, true, softness );
					gl_FragColor = vec4( v, 0.0, 0.0, 1.0 );
				}`,
		} );
		const visibility = Array.from( renderFloor( lab, material ) );
		material.dispose();
		lab.dispose();
		return { visibility, errors: glErrors( renderer ) };

	},

};
