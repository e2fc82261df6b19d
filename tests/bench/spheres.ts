// The benchmark's held-out scene: nine PBR metal spheres in a checker room with a window in the
// ceiling, a point light above it. The spheres take one technique per variant: three's plain
// envMap, this package's reflections (and shadows), or a minimal reference written here — the
// least a box correction (and a cubemap shadow) can cost, so the package is measured against
// a limit instead of an assumption.
import {
	BackSide, BoxGeometry, DataTexture, Group, Mesh, MeshBasicMaterial, MeshStandardMaterial, NearestFilter,
	PerspectiveCamera, PlaneGeometry, PointLight, RGBAFormat, Scene, ShaderChunk, SphereGeometry, SRGBColorSpace,
	Vector3, Box3,
	type Texture, type WebGLProgramParametersWithUniforms, type WebGLRenderer,
} from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';

export type SpheresTechnique = 'plain' | 'minimal' | 'package' | 'minimal-shadow' | 'package-shadow';

export interface SpheresBench {
	scene: Scene;
	camera: PerspectiveCamera;
	probe: LocalCubemap;
	lights: PointLight[];
	/** Throws unless the spheres' compiled program carries exactly this variant's technique. */
	check(): void;
	dispose(): void;
}

const ROOM = new Box3( new Vector3( - 4, 0, - 4 ), new Vector3( 4, 4, 4 ) );
const PROBE_POSITION = new Vector3( 0.4, 1.6, 0.8 );
const LIGHT_POSITION = new Vector3( 0.5, 6.0, - 0.5 );
const SOFTNESS = 0.6;
const SPHERE_LAYER = 1;

/** What a hand-written parallax correction needs and nothing more. */
const MINIMAL_PARS = /* glsl */`
uniform vec3 benchBoxMin;
uniform vec3 benchBoxMax;
uniform vec3 benchProbePosition;
varying vec3 vBenchWorldPosition;

// The ray's exit from the world-space AABB (slab method), seen from where the cubemap was baked.
vec3 benchBoxCorrect( const in vec3 position, const in vec3 direction ) {

	vec3 toMax = ( benchBoxMax - position ) / direction;
	vec3 toMin = ( benchBoxMin - position ) / direction;
	vec3 furthest = max( toMax, toMin );
	float distance = min( min( furthest.x, furthest.y ), furthest.z );
	return position + direction * distance - benchProbePosition;

}
`;

/** One point light, one slab exit, one textureLod: the least a cubemap shadow can cost. */
const MINIMAL_SHADOW_PARS = /* glsl */`
uniform vec3 benchLightPosition;
uniform float benchSoftness;
uniform samplerCube benchShadowMap;

float benchShadowVisibility() {

	vec3 toLight = benchLightPosition - vBenchWorldPosition;
	vec3 toMax = ( benchBoxMax - vBenchWorldPosition ) / toLight;
	vec3 toMin = ( benchBoxMin - vBenchWorldPosition ) / toLight;
	vec3 furthest = max( toMax, toMin );
	float distance = min( min( furthest.x, furthest.y ), furthest.z );
	vec3 exitPoint = vBenchWorldPosition + toLight * distance;
	return 1.0 - textureLod( benchShadowMap, exitPoint - benchProbePosition, benchSoftness * distance * length( toLight ) ).a;

}
`;

const POINT_LIGHT_LINE = /getPointLightInfo\(\s*pointLight\s*,\s*geometryPosition\s*,\s*directLight\s*\)\s*;/;
const REFLECT_LINE = /reflectVec\s*=\s*transformDirectionByInverseViewMatrix\(\s*reflectVec\s*,\s*viewMatrix\s*\)\s*;/;

function patched( chunk: string, anchor: RegExp, after: string ): string {

	const source = ( ShaderChunk as unknown as Record<string, string> )[ chunk ];
	if ( ! anchor.test( source ) ) throw new Error( `bench: THREE.ShaderChunk.${chunk} lacks ${anchor}` );
	return source.replace( anchor, ( m ) => `${m}\n${after}` );

}

function include( source: string, name: string, replacement: string ): string {

	const line = `#include <${name}>`;
	if ( ! source.includes( line ) ) throw new Error( `bench: no ${line} to patch` );
	return source.replace( line, replacement );

}

/** The minimal reference on a MeshStandardMaterial: world-space AABB, no containment test, no matrix. */
function minimalReference( material: MeshStandardMaterial, probe: LocalCubemap, light: PointLight | null ): void {

	const uniforms = {
		benchBoxMin: { value: ROOM.min },
		benchBoxMax: { value: ROOM.max },
		benchProbePosition: { value: PROBE_POSITION },
		benchLightPosition: { value: LIGHT_POSITION },
		benchSoftness: { value: SOFTNESS },
		benchShadowMap: probe.shadowTexture,
	};
	material.onBeforeCompile = ( shader: WebGLProgramParametersWithUniforms ) => {

		Object.assign( shader.uniforms, uniforms );
		shader.vertexShader = include( shader.vertexShader, 'common', '#include <common>\nvarying vec3 vBenchWorldPosition;' );
		shader.vertexShader = include( shader.vertexShader, 'worldpos_vertex', '#include <worldpos_vertex>\nvBenchWorldPosition = worldPosition.xyz;' );
		let fragment = include( shader.fragmentShader, 'envmap_physical_pars_fragment', `${MINIMAL_PARS}\n${patched( 'envmap_physical_pars_fragment', REFLECT_LINE, 'reflectVec = benchBoxCorrect( vBenchWorldPosition, reflectVec );' )}` );
		if ( light ) {

			fragment = include( fragment, 'lights_pars_begin', `#include <lights_pars_begin>\n${MINIMAL_SHADOW_PARS}` );
			fragment = include( fragment, 'lights_fragment_begin', patched( 'lights_fragment_begin', POINT_LIGHT_LINE, 'directLight.color *= benchShadowVisibility();' ) );

		}

		shader.fragmentShader = fragment;

	};
	material.customProgramCacheKey = () => `bench-minimal${light ? '-shadow' : ''}`;

}

function checkerTexture( wall: number ): DataTexture {

	const size = 64, cells = 4;
	const data = new Uint8Array( size * size * 4 );
	for ( let y = 0; y < size; y ++ ) for ( let x = 0; x < size; x ++ ) {

		const odd = ( Math.floor( x * cells / size ) + Math.floor( y * cells / size ) ) % 2 === 1;
		const i = ( y * size + x ) * 4;
		data[ i ] = odd ? 230 : 40 + 30 * wall;
		data[ i + 1 ] = odd ? 230 : 200 - 30 * wall;
		data[ i + 2 ] = odd ? 230 : 60 + 25 * wall;
		data[ i + 3 ] = 255;

	}

	const texture = new DataTexture( data, size, size, RGBAFormat );
	texture.colorSpace = SRGBColorSpace;
	texture.magFilter = NearestFilter;
	texture.needsUpdate = true;
	return texture;

}

/** The room: five checker walls of one box, a ceiling with a square window around the light's vertical. */
function createRoom( textures: Texture[] ): Group {

	const room = new Group();
	const size = ROOM.getSize( new Vector3() );
	const centre = ROOM.getCenter( new Vector3() );
	// Unlit walls: the same cost in every variant, and their checker shows in the reflections.
	const materials = textures.map( ( map ) => new MeshBasicMaterial( { map, side: BackSide } ) );
	const box = new Mesh( new BoxGeometry( size.x, size.y, size.z ), materials );
	box.position.copy( centre );
	// No ceiling face in the box: the ceiling is built around its window below.
	box.geometry.groups = box.geometry.groups.filter( ( g ) => g.materialIndex !== 2 );
	room.add( box );

	const ceiling = materials[ 2 ];
	const window = { x: LIGHT_POSITION.x, z: LIGHT_POSITION.z, half: 0.9 };
	const strips = [
		// [ minX, maxX, minZ, maxZ ] of four strips around the window.
		[ ROOM.min.x, window.x - window.half, ROOM.min.z, ROOM.max.z ],
		[ window.x + window.half, ROOM.max.x, ROOM.min.z, ROOM.max.z ],
		[ window.x - window.half, window.x + window.half, ROOM.min.z, window.z - window.half ],
		[ window.x - window.half, window.x + window.half, window.z + window.half, ROOM.max.z ],
	];
	for ( const [ x0, x1, z0, z1 ] of strips ) {

		const strip = new Mesh( new PlaneGeometry( x1 - x0, z1 - z0 ), ceiling );
		strip.rotation.x = Math.PI / 2; // faces down, into the room (BackSide material: seen from below)
		strip.position.set( ( x0 + x1 ) / 2, ROOM.max.y, ( z0 + z1 ) / 2 );
		room.add( strip );

	}

	return room;

}

export function createSpheresBench( renderer: WebGLRenderer, technique: SpheresTechnique, width: number, height: number ): SpheresBench {

	const scene = new Scene();
	const textures = Array.from( { length: 6 }, ( _, i ) => checkerTexture( i ) );
	scene.add( createRoom( textures ) );

	const probe = new LocalCubemap( { position: PROBE_POSITION, box: ROOM, resolution: 128 } );
	probe.capture( renderer, scene );

	const shadowed = technique === 'minimal-shadow' || technique === 'package-shadow';
	const lights: PointLight[] = [];
	if ( shadowed ) {

		const light = new PointLight( 0xffffff, 60, 0, 2 );
		light.position.copy( LIGHT_POSITION );
		light.layers.enable( SPHERE_LAYER );
		scene.add( light );
		lights.push( light );

	}

	const geometry = new SphereGeometry( 0.55, 48, 24 );
	const materials: MeshStandardMaterial[] = [];
	for ( let row = 0; row < 3; row ++ ) for ( let column = 0; column < 3; column ++ ) {

		const material = new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness: 0.05 + 0.15 * ( row * 3 + column ) / 8 } );
		if ( technique === 'plain' ) material.envMap = probe.environmentTexture;
		else if ( technique === 'minimal' || technique === 'minimal-shadow' ) {

			material.envMap = probe.environmentTexture;
			minimalReference( material, probe, shadowed ? lights[ 0 ] : null );

		} else applyLocalCubemap( material, probe, shadowed ? { shadows: [ { light: lights[ 0 ], softness: SOFTNESS } ] } : {} );

		const sphere = new Mesh( geometry, material );
		sphere.position.set( ( column - 1 ) * 1.3, 0.7 + row * 1.3, - 1.2 );
		sphere.layers.set( SPHERE_LAYER );
		scene.add( sphere );
		materials.push( material );

	}

	const camera = new PerspectiveCamera( 50, width / height, 0.1, 50 );
	camera.position.set( 0, 2.0, 3.2 );
	camera.lookAt( 0, 2.0, - 1.2 );
	camera.layers.enable( SPHERE_LAYER );

	function check(): void {

		const gl = renderer.getContext();
		const program = ( renderer.properties.get( materials[ 0 ] ) as { currentProgram?: { program: WebGLProgram } } ).currentProgram;
		if ( ! program ) throw new Error( `spheres ${technique}: the spheres have no compiled program` );
		const fragment = gl.getAttachedShaders( program.program )!.map( ( s ) => gl.getShaderSource( s ) ?? '' ).find( ( s ) => s.includes( 'gl_FragColor' ) || s.includes( 'pc_fragColor' ) ) ?? '';
		const has = ( text: string ) => fragment.includes( text );
		const expected = {
			envMap: materials.every( ( m ) => m.envMap !== null && m.envMap === probe.environmentTexture ),
			minimal: technique.startsWith( 'minimal' ),
			package: technique.startsWith( 'package' ),
			shadow: shadowed,
		};
		const found = {
			envMap: expected.envMap && has( 'ENVMAP_TYPE_PMREM' ),
			minimal: has( 'reflectVec = benchBoxCorrect(' ),
			package: has( 'localCubemapCorrectDirection(' ),
			shadow: has( 'benchShadowVisibility()' ) || has( 'localCubemapShadowsBegin();' ),
		};
		if ( ! found.envMap ) throw new Error( `spheres ${technique}: the spheres do not sample the probe's PMREM (envMap ${expected.envMap}, CUBE_UV ${has( 'ENVMAP_TYPE_PMREM' )}, ${fragment.length} chars)` );
		for ( const key of [ 'minimal', 'package', 'shadow' ] as const ) {

			if ( found[ key ] !== expected[ key ] ) throw new Error( `spheres ${technique}: ${key} technique ${expected[ key ] ? 'missing from' : 'found in'} the spheres' program` );

		}

		if ( shadowed && lights.length !== 1 ) throw new Error( `spheres ${technique}: expected one point light` );

	}

	function dispose(): void {

		geometry.dispose();
		for ( const m of materials ) m.dispose();
		for ( const t of textures ) t.dispose();
		scene.traverse( ( o ) => {

			const mesh = o as Mesh;
			if ( mesh.isMesh && mesh.geometry !== geometry ) mesh.geometry.dispose();

		} );
		probe.dispose();
		scene.traverse( ( o ) => {

			const material = ( o as Mesh ).material;
			if ( material ) for ( const m of Array.isArray( material ) ? material : [ material ] ) m.dispose();

		} );

	}

	return { scene, camera, probe, lights, check, dispose };

}
