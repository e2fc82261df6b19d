// The benchmark's held-out scene: nine PBR metal spheres in a checker room with a window in the
// ceiling, a point light above it. The spheres take one technique per variant: three's plain
// envMap, this package's reflections (and shadows), or a minimal reference written here — the
// least a box correction (and a cubemap shadow) can cost, so the package is measured against
// a limit instead of an assumption. The group rows: the same spheres in 1, 2 or 4 overlapping
// probes of a LocalCubemapGroup (every probe with a share at every sphere pixel), against one
// probe and against a minimal blend of 4 written here.
import {
	BackSide, BoxGeometry, DataTexture, Group, Mesh, MeshBasicMaterial, MeshStandardMaterial, NearestFilter,
	PerspectiveCamera, PlaneGeometry, PointLight, RGBAFormat, Scene, ShaderChunk, SphereGeometry, SRGBColorSpace,
	Vector3, Box3, type CubeTexture,
	type Texture, type WebGLProgramParametersWithUniforms, type WebGLRenderer,
} from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap } from 'three-local-cubemap';

export type SpheresTechnique = 'plain' | 'minimal' | 'package' | 'minimal-shadow' | 'package-shadow' | 'group-1' | 'group-2' | 'group-4' | 'minimal-blend-4';

/**
 * A piece of the package's one-probe shader work, switched off in a test-only variant to measure
 * what it costs (never shipped: the bench patches the compiled source). Each is a no-op on this
 * scene (spheres inside the box, distance roughness 0, one point light above the box, a rendered
 * cube), so the image must not change; the bench checks it does not.
 */
export type CostSwitch = 'distance-roughness' | 'direction-guard' | 'exit-clamp' | 'wall-fallback' | 'light-matching' | 'through-wall' | 'coverage-flip' | 'level-clamp';

const COST_PATCHES: Record<CostSwitch, { from: string; to: string }> = {
	'distance-roughness': { from: 'float localCubemapRoughness = localCubemapLookupRoughness( vLocalCubemapWorldPosition, reflectVec, roughness );', to: 'float localCubemapRoughness = roughness;' },
	'direction-guard': { from: 'vec3 dir = localCubemapSafeDirection( boxDir );', to: 'vec3 dir = boxDir;' },
	'exit-clamp': { from: 'return max( min( min( furthest.x, furthest.y ), furthest.z ), 0.0 );', to: 'return min( min( furthest.x, furthest.y ), furthest.z );' },
	'wall-fallback': { from: 'return dot( corrected, corrected ) > 1e-12 ? corrected : worldDir;', to: 'return corrected;' },
	'light-matching': { from: 'localCubemapPointLightVisibility( pointLight.position )', to: 'LOCAL_CUBEMAP_SHADOW_VISIBILITY( 0 )' },
	'through-wall': { from: 'return throughWall ? visibility : 1.0;', to: 'return visibility;' },
	'coverage-flip': { from: 'lookup.x *= flipX;', to: '' },
	'level-clamp': { from: 'float level = min( softness * exitDistance * length( toLight ), maxLevel );', to: 'float level = softness * exitDistance * length( toLight );' },
};

/** The package's own chunks expanded in place (three expands the rest), so a cost switch can reach into them. */
function expandLocalCubemapChunks( source: string ): string {

	const table = ShaderChunk as unknown as Record<string, string>;
	let expanded = source;
	for ( let depth = 0; depth < 8 && /#include <localcubemap_/.test( expanded ); depth ++ ) {

		expanded = expanded.replace( /#include <(localcubemap_[a-z_]+)>/g, ( _, name: string ) => {

			if ( typeof table[ name ] !== 'string' ) throw new Error( `bench: no chunk ${name}` );
			return table[ name ];

		} );

	}

	return expanded;

}

/** Switches pieces of the package's work off on a bound material; each patch must find its line, or the variant would measure nothing. */
function switchOff( material: MeshStandardMaterial, switches: CostSwitch[] ): void {

	const packageCompile = material.onBeforeCompile;
	const packageKey = material.customProgramCacheKey;
	material.onBeforeCompile = function ( shader, renderer ) {

		packageCompile.call( this, shader, renderer );
		let fragment = expandLocalCubemapChunks( shader.fragmentShader );
		for ( const name of switches ) {

			const { from, to } = COST_PATCHES[ name ];
			if ( ! fragment.includes( from ) ) throw new Error( `bench: cost switch ${name} finds no \`${from}\`` );
			fragment = fragment.split( from ).join( to );

		}

		shader.fragmentShader = fragment;

	};

	material.customProgramCacheKey = function () {

		return `${packageKey.call( this )}|bench-without-${switches.join( '+' )}`;

	};

}

export interface SpheresBench {
	scene: Scene;
	camera: PerspectiveCamera;
	probe: LocalCubemap;
	/** Every probe the variant captured (the group's, or the one probe). */
	probes: LocalCubemap[];
	lights: PointLight[];
	/** Throws unless the spheres' compiled program carries exactly this variant's technique. */
	check(): void;
	dispose(): void;
}

export const ROOM = new Box3( new Vector3( - 4, 0, - 4 ), new Vector3( 4, 4, 4 ) );
export const PROBE_POSITION = new Vector3( 0.4, 1.6, 0.8 );
export const LIGHT_POSITION = new Vector3( 0.5, 6.0, - 0.5 );
export const SOFTNESS = 0.6;
export const SPHERE_LAYER = 1;
/**
 * The group rows' probes: C spread over the room, every influence the room itself with a fade
 * wider than the room's half height, so that each probe's weight (d / BLEND_DISTANCE ≤ 0.25 at the
 * spheres) is below 1 everywhere and four of them still sum to at most 1: every probe is
 * fetched at every sphere pixel, the worst case of an overlap.
 */
const GROUP_PROBES = [ new Vector3( 0.4, 1.6, 0.8 ), new Vector3( - 2.2, 2.2, 1.5 ), new Vector3( 2.5, 1.2, - 2.4 ),
	new Vector3( - 1.0, 3.0, - 2.8 ) ];
const BLEND_DISTANCE = 8;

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

/**
 * The minimal blend of four probes, written here: per probe, the influence weight of the issue's
 * rule (distance to the nearest face of a world AABB over the blend distance), the front-to-back
 * share, the slab exit of its box and one explicit-level fetch of its PMREM. No matrices, no
 * containment test, no slot count: the least a per-pixel blend of four can cost.
 */
const MINIMAL_BLEND_PARS = /* glsl */`
struct BenchProbe { vec3 boxMin; vec3 boxMax; vec3 position; vec3 influenceMin; vec3 influenceMax; float blendDistance; };
uniform BenchProbe benchProbes[ 4 ];
uniform samplerCube benchProbeMap0;
uniform samplerCube benchProbeMap1;
uniform samplerCube benchProbeMap2;
uniform samplerCube benchProbeMap3;
varying vec3 vBenchWorldPosition;

float benchWeight( const in BenchProbe probe, const in vec3 p ) {

	vec3 toMin = p - probe.influenceMin;
	vec3 toMax = probe.influenceMax - p;
	float d = min( min( min( toMin.x, toMin.y ), toMin.z ), min( min( toMax.x, toMax.y ), toMax.z ) );
	return d < 0.0 ? 0.0 : clamp( d / probe.blendDistance, 0.0, 1.0 );

}

vec3 benchCorrect( const in BenchProbe probe, const in vec3 p, const in vec3 direction ) {

	vec3 furthest = max( ( probe.boxMax - p ) / direction, ( probe.boxMin - p ) / direction );
	return p + direction * min( min( furthest.x, furthest.y ), furthest.z ) - probe.position;

}

vec4 benchBlend( const in vec3 p, const in vec3 direction, const in float mip ) {

	vec4 color = vec4( 0.0 );
	float taken = 0.0;
	float share = min( benchWeight( benchProbes[ 0 ], p ), 1.0 - taken ); taken += share;
	if ( share > 0.0 ) color += share * textureLod( benchProbeMap0, benchCorrect( benchProbes[ 0 ], p, direction ), mip );
	share = min( benchWeight( benchProbes[ 1 ], p ), 1.0 - taken ); taken += share;
	if ( share > 0.0 ) color += share * textureLod( benchProbeMap1, benchCorrect( benchProbes[ 1 ], p, direction ), mip );
	share = min( benchWeight( benchProbes[ 2 ], p ), 1.0 - taken ); taken += share;
	if ( share > 0.0 ) color += share * textureLod( benchProbeMap2, benchCorrect( benchProbes[ 2 ], p, direction ), mip );
	share = min( benchWeight( benchProbes[ 3 ], p ), 1.0 - taken );
	if ( share > 0.0 ) color += share * textureLod( benchProbeMap3, benchCorrect( benchProbes[ 3 ], p, direction ), mip );
	return color;

}
`;

const PMREM_LOOKUP_LINE = /vec4\s+envMapColor\s*=\s*textureLod\(\s*envMap\s*,\s*envMapRotation\s*\*\s*reflectVec\s*,\s*roughnessToMip\(\s*roughness\s*\)\s*\)\s*;/;

/** The minimal blend on a MeshStandardMaterial: three's radiance lookup replaced by four probes'. */
function minimalBlend( material: MeshStandardMaterial, probes: LocalCubemap[] ): void {

	const uniforms: Record<string, { value: unknown }> = {
		benchProbes: { value: probes.map( ( probe ) => ( {
			boxMin: probe.box.min, boxMax: probe.box.max, position: probe.position,
			influenceMin: ( probe.influence ?? probe.box ).min, influenceMax: ( probe.influence ?? probe.box ).max,
			blendDistance: probe.blendDistance,
		} ) ) },
	};
	probes.forEach( ( probe, i ) => ( uniforms[ `benchProbeMap${i}` ] = { value: probe.environmentTexture as CubeTexture } ) );
	material.onBeforeCompile = ( shader: WebGLProgramParametersWithUniforms ) => {

		Object.assign( shader.uniforms, uniforms );
		shader.vertexShader = include( shader.vertexShader, 'common', '#include <common>\nvarying vec3 vBenchWorldPosition;' );
		shader.vertexShader = include( shader.vertexShader, 'worldpos_vertex', '#include <worldpos_vertex>\nvBenchWorldPosition = worldPosition.xyz;' );
		const source = ( ShaderChunk as unknown as Record<string, string> ).envmap_physical_pars_fragment;
		if ( ! PMREM_LOOKUP_LINE.test( source ) ) throw new Error( `bench: THREE.ShaderChunk.envmap_physical_pars_fragment lacks ${PMREM_LOOKUP_LINE}` );
		shader.fragmentShader = include( shader.fragmentShader, 'envmap_physical_pars_fragment',
			`${MINIMAL_BLEND_PARS}\n${source.replace( PMREM_LOOKUP_LINE, 'vec4 envMapColor = benchBlend( vBenchWorldPosition, reflectVec, roughnessToMip( roughness ) );' )}` );

	};

	material.customProgramCacheKey = () => 'bench-minimal-blend-4';

}

export function checkerTexture( wall: number ): DataTexture {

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
export function createRoom( textures: Texture[] ): Group {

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

/** The nine spheres, row by row: roughness from 0.05 to 0.2, a 3×3 grid in front of the probe. */
export function sphereLayout(): Array<{ roughness: number; position: Vector3 }> {

	const layout: Array<{ roughness: number; position: Vector3 }> = [];
	for ( let row = 0; row < 3; row ++ ) for ( let column = 0; column < 3; column ++ ) {

		layout.push( { roughness: 0.05 + 0.15 * ( row * 3 + column ) / 8,
			position: new Vector3( ( column - 1 ) * 1.3, 0.7 + row * 1.3, - 1.2 ) } );

	}

	return layout;

}

export function spheresCamera( width: number, height: number ): PerspectiveCamera {

	const camera = new PerspectiveCamera( 50, width / height, 0.1, 50 );
	camera.position.set( 0, 2.0, 3.2 );
	camera.lookAt( 0, 2.0, - 1.2 );
	camera.layers.enable( SPHERE_LAYER );
	return camera;

}

export function createSpheresBench( renderer: WebGLRenderer, technique: SpheresTechnique, width: number, height: number,
	resolution = 128, without: CostSwitch[] = [] ): SpheresBench {

	const scene = new Scene();
	const textures = Array.from( { length: 6 }, ( _, i ) => checkerTexture( i ) );
	scene.add( createRoom( textures ) );

	const blended = technique.startsWith( 'group' ) || technique === 'minimal-blend-4';
	const probeCount = technique === 'group-1' ? 1 : technique === 'group-2' ? 2 : 4;
	const probes = blended
		? GROUP_PROBES.slice( 0, probeCount ).map( ( position ) => new LocalCubemap( { position, box: ROOM, influence: ROOM,
			blendDistance: BLEND_DISTANCE, resolution } ) )
		: [ new LocalCubemap( { position: PROBE_POSITION, box: ROOM, resolution } ) ];
	const group = technique.startsWith( 'group' ) ? new LocalCubemapGroup( probes, { maxProbesPerMaterial: probeCount } ) : null;
	for ( const p of probes ) p.capture( renderer, scene );
	const probe = probes[ 0 ];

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
	for ( const { roughness, position } of sphereLayout() ) {

		const material = new MeshStandardMaterial( { color: 0xffffff, metalness: 1, roughness } );
		if ( group ) applyLocalCubemap( material, group );
		else if ( technique === 'minimal-blend-4' ) {

			material.envMap = probe.environmentTexture;
			minimalBlend( material, probes );

		} else if ( technique === 'plain' ) material.envMap = probe.environmentTexture;
		else if ( technique === 'minimal' || technique === 'minimal-shadow' ) {

			material.envMap = probe.environmentTexture;
			minimalReference( material, probe, shadowed ? lights[ 0 ] : null );

		} else applyLocalCubemap( material, probe, shadowed ? { shadows: [ { light: lights[ 0 ], softness: SOFTNESS } ] } : {} );

		if ( without.length > 0 ) {

			if ( ! technique.startsWith( 'package' ) ) throw new Error( `spheres ${technique}: cost switches are for the package's variants` );
			switchOff( material, without );

		}

		const sphere = new Mesh( geometry, material );
		sphere.position.copy( position );
		sphere.layers.set( SPHERE_LAYER );
		scene.add( sphere );
		materials.push( material );

	}

	const camera = spheresCamera( width, height );

	function check(): void {

		const gl = renderer.getContext();
		const program = ( renderer.properties.get( materials[ 0 ] ) as { currentProgram?: { program: WebGLProgram } } ).currentProgram;
		if ( ! program ) throw new Error( `spheres ${technique}: the spheres have no compiled program` );
		const fragment = gl.getAttachedShaders( program.program )!.map( ( s ) => gl.getShaderSource( s ) ?? '' ).find( ( s ) => s.includes( 'gl_FragColor' ) || s.includes( 'pc_fragColor' ) ) ?? '';
		const has = ( text: string ) => fragment.includes( text );
		const expected = {
			envMap: materials.every( ( m ) => m.envMap !== null && m.envMap === probe.environmentTexture ),
			minimal: technique === 'minimal' || technique === 'minimal-shadow',
			package: technique.startsWith( 'package' ) || group !== null,
			shadow: shadowed,
			group: group !== null,
			minimalBlend: technique === 'minimal-blend-4',
		};
		const found = {
			envMap: expected.envMap && has( 'ENVMAP_TYPE_PMREM' ),
			minimal: has( 'reflectVec = benchBoxCorrect(' ),
			package: has( 'localCubemapCorrectDirection(' ),
			shadow: has( 'benchShadowVisibility()' ) || has( 'localCubemapShadowsBegin();' ),
			group: has( `#define LOCAL_CUBEMAP_GROUP ${probeCount}` ) && has( 'localCubemapGroupRadiance( vLocalCubemapWorldPosition' ),
			minimalBlend: has( 'envMapColor = benchBlend(' ),
		};
		if ( ! found.envMap ) throw new Error( `spheres ${technique}: the spheres do not sample the probe's PMREM (envMap ${expected.envMap}, CUBE_UV ${has( 'ENVMAP_TYPE_PMREM' )}, ${fragment.length} chars)` );
		for ( const key of [ 'minimal', 'package', 'shadow', 'group', 'minimalBlend' ] as const ) {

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
		// A group frees its probes.
		if ( group ) group.dispose();
		else for ( const p of probes ) p.dispose();
		scene.traverse( ( o ) => {

			const material = ( o as Mesh ).material;
			if ( material ) for ( const m of Array.isArray( material ) ? material : [ material ] ) m.dispose();

		} );

	}

	return { scene, camera, probe, probes, lights, check, dispose };

}
