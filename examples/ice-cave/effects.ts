// The cave's cheap atmosphere: the sky outside the openings, the sun's shafts in the air and the
// drifting snow and fireflies. Each is one draw call, made in code, animated by uniforms alone.
import {
	BackSide, BufferAttribute, BufferGeometry, Color, CustomBlending, DoubleSide, Mesh,
	MeshBasicMaterial, OneFactor, Points, ShaderMaterial, SphereGeometry, Vector3, Vector4, ZeroFactor,
} from 'three';
import { CAVE, seededRandom, type CaveShape } from './geometry.js';

/**
 * A sky dome around the cave: a bright gradient with a warm glow towards the sun, in HDR (values
 * above 1) so that the openings glint in the walls' reflections. Its blending keeps the
 * destination's alpha: the probe's alpha pass sees the sky as open (alpha 0), so the openings
 * still let the sun's cubemap shadows through.
 */
export function createSky( sunDirection: Vector3, radius = 40 ): Mesh {

	const geometry = new SphereGeometry( radius, 48, 24 );
	const position = geometry.getAttribute( 'position' ) as BufferAttribute;
	const colours = new Float32Array( position.count * 3 );
	const zenith = new Color( '#3f8fe0' ), horizon = new Color( '#bfe3ff' ), glow = new Color( '#ffd9a0' );
	const d = new Vector3(), c = new Color();
	for ( let i = 0; i < position.count; i ++ ) {

		d.fromBufferAttribute( position, i ).normalize();
		c.copy( horizon ).lerp( zenith, Math.min( 1, Math.max( 0, d.y ) ) ** 0.6 );
		const towardsSun = Math.max( 0, d.dot( sunDirection ) );
		c.lerp( glow, towardsSun ** 6 ).multiplyScalar( 1.6 + 2.4 * towardsSun ** 24 );
		colours.set( [ c.r, c.g, c.b ], i * 3 );

	}

	geometry.setAttribute( 'color', new BufferAttribute( colours, 3 ) );
	const material = new MeshBasicMaterial( {
		vertexColors: true, side: BackSide, fog: false,
		// rgb as is, alpha left as it was: the sky is not an occluder.
		blending: CustomBlending, blendSrc: OneFactor, blendDst: ZeroFactor, blendSrcAlpha: ZeroFactor, blendDstAlpha: OneFactor,
	} );
	const sky = new Mesh( geometry, material );
	sky.name = 'sky';
	sky.renderOrder = - 1;
	return sky;

}

/**
 * Light added to the frame, alpha left alone: in the pool's planar pass (combined mode) alpha
 * marks what covers the probe's reflection, and a shaft or a snowflake covers nothing.
 */
const ADDED_LIGHT = {
	blending: CustomBlending, blendSrc: OneFactor, blendDst: OneFactor, blendSrcAlpha: ZeroFactor, blendDstAlpha: OneFactor,
	transparent: true, depthWrite: false,
} as const;

const SHAFT_VERTEX = /* glsl */`
	attribute vec4 shaftStart; // xyz: the opening's centre, w: its radius
	attribute vec3 shaftDirection; // the opening's outward direction
	attribute vec2 cone; // x: angle around the axis, y: 0 at the opening .. 1 at the floor
	uniform vec3 sunDirection;
	varying vec3 vNormal;
	varying vec3 vWorld;
	varying float vAlong;
	varying float vAround;
	varying float vFacing;
	void main() {

		vec3 axis = - sunDirection;
		vec3 side = normalize( cross( axis, abs( axis.y ) < 0.99 ? vec3( 0.0, 1.0, 0.0 ) : vec3( 1.0, 0.0, 0.0 ) ) );
		vec3 up = cross( side, axis );
		float length = shaftStart.y / max( 0.2, sunDirection.y ); // down to the floor
		vec3 radial = side * cos( cone.x ) + up * sin( cone.x );
		float radius = shaftStart.w * ( 0.85 + 0.45 * cone.y );
		vWorld = shaftStart.xyz + axis * length * cone.y + radial * radius;
		vNormal = radial;
		vAlong = cone.y;
		vAround = cone.x;
		// Openings that face away from the sun let no shaft in.
		vFacing = smoothstep( 0.05, 0.35, dot( shaftDirection, sunDirection ) );
		gl_Position = projectionMatrix * viewMatrix * vec4( vWorld, 1.0 );

	}
`;

const SHAFT_FRAGMENT = /* glsl */`
	uniform vec3 colour;
	uniform float time;
	varying vec3 vNormal;
	varying vec3 vWorld;
	varying float vAlong;
	varying float vAround;
	varying float vFacing;
	void main() {

		vec3 toEye = cameraPosition - vWorld;
		float distance = length( toEye );
		// Soft edges: bright where the eye looks through the middle of the shaft, nothing at its silhouette.
		float through = pow( abs( dot( normalize( vNormal ), toEye / distance ) ), 2.0 );
		float along = smoothstep( 0.0, 0.18, vAlong ) * ( 1.0 - smoothstep( 0.72, 1.0, vAlong ) ) * ( 1.0 - 0.45 * vAlong );
		float streaks = 0.55 + 0.45 * sin( vAround * 7.0 + 2.0 * sin( vAround * 3.0 + time * 0.15 ) );
		// Fade out when the eye is inside or right next to the shaft: no screen-filling glare.
		float near = smoothstep( 0.4, 2.0, distance );
		gl_FragColor = vec4( colour * through * along * streaks * near * vFacing, 1.0 );
		#include <tonemapping_fragment>
		#include <colorspace_fragment>

	}
`;

export interface LightShafts {
	mesh: Mesh;
	material: ShaderMaterial;
	update( sunDirection: Vector3, time: number ): void;
}

/** Where an opening lies on the chamber (its centre, without the walls' noise) and how wide it is. */
export function openingCentres( shape: CaveShape = CAVE ): Array<{ centre: Vector3; radius: number; direction: Vector3 }> {

	return shape.openings.map( ( o ) => {

		const centre = o.direction.clone().multiply( shape.radii );
		const distance = centre.length();
		centre.y += shape.centerHeight;
		return { centre, radius: distance * Math.tan( o.angle ) * 0.9, direction: o.direction.clone() };

	} );

}

/**
 * The sun's light in the air: one soft-edged open cone per opening, from the opening down along
 * the sun's rays to the floor, added to the frame (no ray marching). The cones are built in the
 * vertex shader from the sun's direction, so the drifting sun needs no new geometry.
 */
export function createLightShafts( shape: CaveShape = CAVE, intensity = 0.3 ): LightShafts {

	const openings = openingCentres( shape );
	const around = 32, rows = 12;
	const starts: number[] = [], directions: number[] = [], cones: number[] = [], index: number[] = [];
	let base = 0;
	for ( const o of openings ) {

		for ( let r = 0; r <= rows; r ++ ) for ( let a = 0; a <= around; a ++ ) {

			starts.push( o.centre.x, o.centre.y, o.centre.z, o.radius );
			directions.push( o.direction.x, o.direction.y, o.direction.z );
			cones.push( ( a / around ) * Math.PI * 2, r / rows );

		}

		for ( let r = 0; r < rows; r ++ ) for ( let a = 0; a < around; a ++ ) {

			const i = base + r * ( around + 1 ) + a;
			index.push( i, i + around + 1, i + 1, i + 1, i + around + 1, i + around + 2 );

		}

		base += ( rows + 1 ) * ( around + 1 );

	}

	const geometry = new BufferGeometry();
	// The positions are made in the shader; three still wants a position attribute to count vertices.
	geometry.setAttribute( 'position', new BufferAttribute( new Float32Array( base * 3 ), 3 ) );
	geometry.setAttribute( 'shaftStart', new BufferAttribute( new Float32Array( starts ), 4 ) );
	geometry.setAttribute( 'shaftDirection', new BufferAttribute( new Float32Array( directions ), 3 ) );
	geometry.setAttribute( 'cone', new BufferAttribute( new Float32Array( cones ), 2 ) );
	geometry.setIndex( index );

	const material = new ShaderMaterial( {
		name: 'light shafts',
		vertexShader: SHAFT_VERTEX,
		fragmentShader: SHAFT_FRAGMENT,
		uniforms: {
			sunDirection: { value: new Vector3( 0, 1, 0 ) },
			colour: { value: new Color( '#ffdca8' ).multiplyScalar( intensity ) },
			time: { value: 0 },
		},
		...ADDED_LIGHT,
		side: DoubleSide,
	} );

	const mesh = new Mesh( geometry, material );
	mesh.name = 'light shafts';
	mesh.frustumCulled = false; // the vertices move in the shader
	mesh.renderOrder = 10;
	return {
		mesh, material,
		update( sunDirection, time ) {

			material.uniforms.sunDirection.value.copy( sunDirection );
			material.uniforms.time.value = time;

		},
	};

}

const PARTICLE_VERTEX = /* glsl */`
	attribute vec4 seed; // four numbers in [0, 1): where, how fast, which phase, which kind
	uniform float time;
	uniform float pixelsPerUnit; // drawing-buffer height / 2
	uniform vec3 radii;
	uniform vec3 sunDirection;
	uniform vec4 shaft; // xyz: the main opening's centre, w: the shaft's radius
	varying vec3 vColour;
	varying float vSoft;
	void main() {

		float firefly = step( 0.72, seed.w );
		float angle = seed.x * 6.2831853;
		float r = sqrt( fract( seed.y * 7.13 ) ) * 0.72;
		vec3 home = vec3( cos( angle ) * radii.x * r, 0.0, sin( angle ) * radii.z * r );
		vec3 p;
		if ( firefly > 0.5 ) {

			// Fireflies wander in loops low over the floor.
			float t = time * ( 0.25 + 0.35 * seed.z ) + seed.y * 40.0;
			p = home + vec3( sin( t ) * 0.9, 0.5 + 1.3 * seed.z + 0.35 * sin( t * 1.7 ), cos( t * 0.8 ) * 0.9 );

		} else {

			// Snow drifts down slowly, swaying, and starts again at the top.
			float height = 4.4;
			float fall = 0.12 + 0.14 * seed.z;
			p = home + vec3( 0.35 * sin( time * 0.6 + seed.z * 20.0 ), mod( seed.y * height - time * fall, height ),
				0.35 * cos( time * 0.5 + seed.x * 20.0 ) );

		}

		// Dust and snow glitter inside the main sun shaft.
		vec3 axis = - sunDirection;
		vec3 fromOpening = p - shaft.xyz;
		float offAxis = length( fromOpening - axis * dot( fromOpening, axis ) );
		float sunlit = ( 1.0 - firefly ) * smoothstep( shaft.w * 1.5, shaft.w * 0.6, offAxis );
		float pulse = 0.55 + 0.45 * sin( time * ( 2.0 + 3.0 * seed.z ) + seed.x * 50.0 );
		vColour = firefly > 0.5 ? vec3( 1.0, 0.72, 0.32 ) * 2.2 * pulse
			: mix( vec3( 0.55, 0.7, 0.85 ) * 0.35, vec3( 1.0, 0.9, 0.7 ) * 2.0, sunlit );
		vSoft = firefly;
		vec4 view = viewMatrix * vec4( p, 1.0 );
		gl_Position = projectionMatrix * view;
		float size = firefly > 0.5 ? 0.09 : 0.035 * ( 1.0 + sunlit );
		gl_PointSize = clamp( size * projectionMatrix[ 1 ][ 1 ] * pixelsPerUnit / max( 0.1, - view.z ), 1.5, 48.0 );

	}
`;

const PARTICLE_FRAGMENT = /* glsl */`
	varying vec3 vColour;
	varying float vSoft;
	void main() {

		float d = length( gl_PointCoord - 0.5 ) * 2.0;
		// Fireflies: a core and a wide halo; snow: a small soft disc.
		float core = 1.0 - smoothstep( 0.0, vSoft > 0.5 ? 0.35 : 0.8, d );
		float halo = vSoft * 0.35 * ( 1.0 - smoothstep( 0.2, 1.0, d ) );
		float a = core + halo;
		if ( a <= 0.002 ) discard;
		gl_FragColor = vec4( vColour * a, 1.0 );
		#include <tonemapping_fragment>
		#include <colorspace_fragment>

	}
`;

export interface Particles {
	points: Points;
	material: ShaderMaterial;
	update( sunDirection: Vector3, time: number ): void;
}

/** Drifting snow and a few fireflies: `count` points, one draw call, moved by the vertex shader. */
export function createParticles( count = 360, shape: CaveShape = CAVE ): Particles {

	const random = seededRandom( 41 );
	const seeds = new Float32Array( count * 4 );
	for ( let i = 0; i < seeds.length; i ++ ) seeds[ i ] = random();
	const geometry = new BufferGeometry();
	geometry.setAttribute( 'position', new BufferAttribute( new Float32Array( count * 3 ), 3 ) );
	geometry.setAttribute( 'seed', new BufferAttribute( seeds, 4 ) );
	const main = openingCentres( shape )[ 0 ];
	const material = new ShaderMaterial( {
		name: 'snow and fireflies',
		vertexShader: PARTICLE_VERTEX,
		fragmentShader: PARTICLE_FRAGMENT,
		uniforms: {
			time: { value: 0 },
			pixelsPerUnit: { value: 360 },
			radii: { value: shape.radii.clone() },
			sunDirection: { value: new Vector3( 0, 1, 0 ) },
			shaft: { value: new Vector4( main.centre.x, main.centre.y, main.centre.z, main.radius ) },
		},
		...ADDED_LIGHT,
	} );
	const points = new Points( geometry, material );
	const viewport = new Vector4();
	points.onBeforeRender = ( renderer ) => {

		// The current eye's viewport: points keep their size in world units, in each eye too.
		renderer.getCurrentViewport( viewport );
		material.uniforms.pixelsPerUnit.value = Math.max( 1, viewport.w ) / 2;

	};

	points.name = 'snow and fireflies';
	points.frustumCulled = false;
	points.renderOrder = 11;
	return {
		points, material,
		update( sunDirection, time ) {

			material.uniforms.sunDirection.value.copy( sunDirection );
			material.uniforms.time.value = time;

		},
	};

}
