// The Ice Cave scene, shared by the demo and the benchmark: one builder, techniques as options.
import {
	ACESFilmicToneMapping, BufferAttribute, CircleGeometry, Color, CubeCamera, DataTexture, DirectionalLight, DodecahedronGeometry,
	Group, HalfFloatType, HemisphereLight, Layers, LinearMipmapLinearFilter, Mesh, MeshStandardMaterial, Object3D,
	PointLight, Scene, SphereGeometry, Vector2, Vector3, WebGLCubeRenderTarget, Box3, IcosahedronGeometry,
	type BufferGeometry, type Material, type ToneMapping, type WebGLRenderer,
} from 'three';
import { Reflector } from 'three/examples/jsm/objects/Reflector.js';
import { LocalCubemap, StereoReflector, applyLocalCubemap, removeLocalCubemap, type ProgressiveCaptureOptions } from 'three-local-cubemap';
import { CAVE, createChamberGeometry, createCrystalsGeometry, createIceNormalMap, createStatueGeometry, fbm, floorHeight,
	ridged } from './geometry.js';
import { createLightShafts, createParticles, createSky } from './effects.js';

/**
 * Layer 0: static cave and the sky (captured). Layer 3: moving objects, the statue, the light
 * shafts, snow and fireflies (never captured; the pool reflects them per eye). Layer 4: the pool.
 * Layers 1 and 2 are three.js's own in WebXR: it puts the left and right eye cameras on them.
 */
export const STATIC_LAYER = 0;
export const DYNAMIC_LAYER = 3;
export const POOL_LAYER = 4;
/** Lights only the probe's bake sees (no viewing camera enables it): the sunlit floor's bounce. */
export const BAKE_LAYER = 5;

export interface CaveTechniques {
	/** local: parallax-corrected; plain: three's envMap; cubeCamera: plain envMap re-captured every frame; none. */
	reflections: 'local' | 'plain' | 'cubeCamera' | 'none';
	/** Sunlight through the openings as cubemap soft shadows. */
	cubemapShadows: boolean;
	/** Ordinary shadow maps: the moving objects' shadows (sun). pointLight: also a point light with a cube shadow map. */
	shadowMaps: 'sun' | 'sunAndPointLight' | 'none';
	/** combined: StereoReflector over the probe; mirror: StereoReflector of everything; threeReflector: three's Reflector. */
	pool: 'combined' | 'mirror' | 'threeReflector' | 'none';
}

export const DEFAULT_TECHNIQUES: CaveTechniques = { reflections: 'local', cubemapShadows: true, shadowMaps: 'sun', pool: 'combined' };

export interface IceCaveOptions {
	renderer: WebGLRenderer;
	techniques?: Partial<CaveTechniques>;
	probeResolution?: number;
	/** false: the builder does not capture the probe; call captureAsync() (the page does, to stay responsive). Default true. */
	captureAtStart?: boolean;
	/** Reflection texture scale of the pool (share of the eye's resolution). */
	poolResolutionScale?: number;
}

export interface IceCave {
	scene: Scene;
	probe: LocalCubemap;
	sun: DirectionalLight;
	pool: Object3D | null;
	techniques: CaveTechniques;
	/** Where a viewer starts, eyes at standing height. */
	start: { position: Vector3; target: Vector3 };
	/** The layers a viewing camera should see. */
	viewLayers: Layers;
	/** Animates the sun and the moving objects. */
	update( time: number ): void;
	setTechniques( techniques: Partial<CaveTechniques> ): void;
	/** Re-bakes the probe (e.g. after the static scene changed). */
	capture(): void;
	/** capture() a task per step (captureAsync()), for a page that stays responsive while it bakes. */
	captureAsync( options?: ProgressiveCaptureOptions ): Promise<void>;
	/**
	 * The comparison view: true swaps every surface to three.js's plain equivalent (the same
	 * prefiltered cubemap as a plain envMap, no cubemap shadows, a plain envMap mirror for the
	 * pool); false puts this package's techniques back. Cheap: both sets of materials are kept.
	 */
	showPlain( plain: boolean ): void;
	/** The refractive ice statue's mesh (layer 3, not captured). */
	statue: Mesh;
	/** Bytes of the textures the scene made itself (normal map), for the budget. */
	generatedTextureBytes: number;
	dispose(): void;
}

const SUN_DISTANCE = 30;
/** ACES filmic tone mapping; the exposure keeps the sunlit floor and the sky out of white. */
export const CAVE_TONE_MAPPING: ToneMapping = ACESFilmicToneMapping;
export const CAVE_EXPOSURE = 0.9;
/** Ice, a little dispersive and blue-absorbing; crystals about 0.45 m across (two-interface model). */
const STATUE_REFRACTION = { ior: 1.31, thickness: 0.45, dispersion: 0.8, absorption: new Color( 0.78, 0.93, 1 ) };

/** Where the statue stands (on the floor, beside the sun's patch). */
const STATUE_AT = new Vector3( 0.6, 0, - 1.7 );

const clamp01 = ( x: number ) => Math.min( 1, Math.max( 0, x ) );

/** Rock, deep and pale ice on the walls, snow with blue ice on the floor: vertex colours. */
function frostColours( geometry: BufferGeometry ): void {

	const position = geometry.getAttribute( 'position' ) as BufferAttribute;
	const colours = new Float32Array( position.count * 3 );
	const p = new Vector3(), q = new Vector3();
	const rock = new Color( '#27313f' ), deepIce = new Color( '#1c5f8f' ), paleIce = new Color( '#9fd6f2' );
	const snow = new Color( '#c6d9ea' ), floorIce = new Color( '#4f84b0' ), c = new Color();
	for ( let i = 0; i < position.count; i ++ ) {

		p.fromBufferAttribute( position, i );
		const n = 0.5 + 0.5 * fbm( q.copy( p ).multiplyScalar( 0.45 ), 3 );
		const crest = ridged( q.copy( p ).multiplyScalar( 0.9 ), 2 );
		if ( p.y < 0.35 && Math.hypot( p.x / CAVE.radii.x, p.z / CAVE.radii.z ) < 0.9 ) {

			// The floor: snow, blue ice where the drifts thin out.
			c.copy( floorIce ).lerp( snow, clamp01( ( n - 0.38 ) * 3 ) );

		} else {

			// Walls: bands of rock and ice up the chamber, pale ice on the crests of the ridges.
			const band = 0.5 + 0.5 * Math.sin( p.y * 1.7 + 4 * n );
			c.copy( rock ).lerp( deepIce, clamp01( band * 1.3 - 0.15 ) );
			c.lerp( paleIce, clamp01( ( crest - 0.55 ) * 2.5 ) * 0.85 );
			// Frost near the floor.
			c.lerp( snow, clamp01( 1 - p.y / 0.9 ) * 0.6 );

		}

		colours.set( [ c.r, c.g, c.b ], i * 3 );

	}

	geometry.setAttribute( 'color', new BufferAttribute( colours, 3 ) );

}

let generatedOnce: { chamber: BufferGeometry; normalMap: DataTexture } | null = null;

/**
 * The chamber and its normal map, made once per page (seconds of CPU noise) and copied for each
 * cave: the benchmark and the lifecycle test build the cave many times. The copies are what a cave
 * uploads and disposes; these originals never reach the GPU.
 */
function generated(): { chamber: BufferGeometry; normalMap: DataTexture } {

	if ( ! generatedOnce ) {

		const chamber = createChamberGeometry();
		frostColours( chamber );
		generatedOnce = { chamber, normalMap: createIceNormalMap( 512 ) };

	}

	return generatedOnce;

}

export function createIceCave( options: IceCaveOptions ): IceCave {

	const { renderer } = options;
	const techniques: CaveTechniques = { ...DEFAULT_TECHNIQUES, ...options.techniques };
	const scene = new Scene();
	scene.background = new Color( '#7fb8e8' ); // beyond the sky dome's far side only
	const disposables: Array<{ dispose(): void }> = [];
	const keep = <T extends { dispose(): void }>( d: T ) => ( disposables.push( d ), d );
	const toneMapping = renderer.toneMapping, toneMappingExposure = renderer.toneMappingExposure;
	renderer.toneMapping = CAVE_TONE_MAPPING;
	renderer.toneMappingExposure = CAVE_EXPOSURE;

	const viewLayers = new Layers();
	viewLayers.enableAll();

	// The sky outside the openings: captured (it glints in the walls), open in the probe's alpha.
	const mainOpening = CAVE.openings[ 0 ].direction;
	const sky = createSky( mainOpening );
	keep( sky.geometry );
	keep( sky.material as Material );
	scene.add( sky );

	// Static cave: captured into the probe, shadowed by it, casting no shadow-map shadows.
	const chamberGeometry = keep( generated().chamber.clone() );
	const normalMap = keep( generated().normalMap.clone() );
	normalMap.needsUpdate = true;
	const wallMaterial = keep( new MeshStandardMaterial( {
		name: 'ice walls', vertexColors: true, roughness: 0.22, metalness: 0.2, normalMap, normalScale: new Vector2( 1.1, 1.1 ),
	} ) );
	const chamber = new Mesh( chamberGeometry, wallMaterial );
	chamber.name = 'chamber';
	chamber.receiveShadow = true;
	scene.add( chamber );

	const onFloor = ( x: number, z: number ) => new Vector3( x, floorHeight( x, z ) - 0.08, z );
	const crystals = new Mesh(
		keep( createCrystalsGeometry( [
			{ at: onFloor( - 4.6, - 2.4 ), count: 9, height: 1.7 },
			{ at: onFloor( 3.8, - 3.4 ), count: 8, height: 2.1 },
			{ at: onFloor( - 0.4, 4.8 ), count: 6, height: 1.3 },
			{ at: onFloor( 5.2, 1.6 ), count: 6, height: 1.2 },
			{ at: onFloor( - 5.4, 1.2 ), count: 5, height: 1.0 },
		] ) ),
		keep( new MeshStandardMaterial( { name: 'crystals', color: '#8fd3ff', roughness: 0.05, metalness: 0.45, emissive: '#0e3a66',
			emissiveIntensity: 0.9 } ) ),
	);
	crystals.name = 'crystals';
	crystals.receiveShadow = true;
	scene.add( crystals );

	// STATUE: the refractive ice statue (a crystal cluster). Layer 3: never in the probe's capture
	// (refraction looks through it at the cave the probe holds): see STATUE_REFRACTION.
	const statue = new Mesh(
		keep( createStatueGeometry( onFloor( STATUE_AT.x, STATUE_AT.z ), 2.3 ) ),
		keep( new MeshStandardMaterial( { name: 'ice statue', color: '#bfeaff', roughness: 0.03, metalness: 0, emissive: '#123f63',
			emissiveIntensity: 0.6 } ) ),
	);
	statue.name = 'statue';
	statue.castShadow = true;
	statue.receiveShadow = true;
	statue.layers.set( DYNAMIC_LAYER );
	scene.add( statue );

	// The proxy box: the chamber's bounds pulled in to where most of the wall is.
	const bounds = new Box3().setFromObject( chamber );
	const center = bounds.getCenter( new Vector3() );
	const size = bounds.getSize( new Vector3() );
	const box = new Box3().setFromCenterAndSize( center, size.multiply( new Vector3( 0.86, 1, 0.86 ) ) );
	box.min.y = 0;
	box.max.y = bounds.max.y * 0.88;
	const probe = new LocalCubemap( { position: new Vector3( 0.3, 1.7, 0.2 ), box, resolution: options.probeResolution ?? 256 } );

	// Light.
	const sun = new DirectionalLight( '#ffdcaa', 6 );
	// Seen by every viewing camera and by the pool's dynamic-only pass, not by the bake (layer 0).
	sun.layers.set( DYNAMIC_LAYER );
	sun.shadow.mapSize.set( 1024, 1024 );
	Object.assign( sun.shadow.camera, { left: - 8, right: 8, top: 8, bottom: - 8, near: 1, far: 60 } );
	sun.shadow.bias = - 0.0005;
	scene.add( sun, sun.target );
	const skyLight = new HemisphereLight( '#9fd0ff', '#1d3346', 1.1 );
	skyLight.layers.enableAll();
	scene.add( skyLight );
	const lantern = new PointLight( '#ffb36b', 9, 9, 2 );
	lantern.position.set( - 3.2, 1.3, 1.2 );
	lantern.layers.enableAll();
	lantern.shadow.mapSize.set( 256, 256 );
	scene.add( lantern );
	// The sun is not in the bake (its patch moves); the warm light its patch throws back onto the
	// walls is, so that the pool and the walls reflect a cave lit from the floor, not a dark one.
	const bounce = new PointLight( '#ffc98f', 24, 14, 1.5 );
	bounce.position.set( 0.3, 0.6, 0 );
	bounce.layers.set( BAKE_LAYER );
	// And the daylight the ice scatters inside its walls: a fill the bake holds, so reflections of
	// the walls (the pool's above all) read as ice, not as a dark hole.
	const bakeFill = new HemisphereLight( '#bfe6ff', '#6a8fb0', 1.4 );
	bakeFill.layers.set( BAKE_LAYER );
	scene.add( bounce, bakeFill );
	const bakeLayers = new Layers();
	bakeLayers.set( STATIC_LAYER );
	bakeLayers.enable( BAKE_LAYER );

	// Moving objects: not in the cubemap, shadowed by shadow maps, reflected by the pool's planar pass.
	const dynamic = new Group();
	const orb = new Mesh( keep( new IcosahedronGeometry( 0.28, 3 ) ),
		keep( new MeshStandardMaterial( { color: '#bfefff', emissive: '#3aa6ff', emissiveIntensity: 0.8, roughness: 0.1 } ) ) );
	const snowball = new Mesh( keep( new SphereGeometry( 0.35, 32, 16 ) ),
		keep( new MeshStandardMaterial( { color: '#f4f8ff', roughness: 0.9 } ) ) );
	const shard = new Mesh( keep( new DodecahedronGeometry( 0.3, 0 ) ),
		keep( new MeshStandardMaterial( { color: '#7fc4ff', roughness: 0.05, metalness: 0.5 } ) ) );
	for ( const mesh of [ orb, snowball, shard ] ) {

		mesh.castShadow = true;
		mesh.layers.set( DYNAMIC_LAYER );
		dynamic.add( mesh );

	}

	scene.add( dynamic );

	// The air: light shafts under the openings, drifting snow and fireflies. Added light, never captured.
	const shafts = createLightShafts();
	const particles = createParticles( 360 );
	for ( const effect of [ shafts.mesh, particles.points ] ) {

		keep( effect.geometry );
		keep( effect.material as Material );
		effect.layers.set( DYNAMIC_LAYER );
		scene.add( effect );

	}

	const statueMaterial = statue.material as MeshStandardMaterial;
	const reflective: MeshStandardMaterial[] = [ wallMaterial, crystals.material as MeshStandardMaterial,
		shard.material as MeshStandardMaterial, orb.material as MeshStandardMaterial, statueMaterial ];

	// The comparison set: each surface's plain twin (three's envMap of the same prefiltered cube, no
	// cubemap shadows), made before any binding so it carries none.
	const plainTwins = new Map<Mesh, { ours: Material; plain: MeshStandardMaterial }>();
	for ( const mesh of [ chamber, crystals, statue, ...dynamic.children as Mesh[] ] ) {

		const ours = mesh.material as MeshStandardMaterial;
		plainTwins.set( mesh, { ours, plain: keep( ours.clone() ) } );

	}

	let cubeCamera: CubeCamera | null = null;
	let cubeTarget: WebGLCubeRenderTarget | null = null;
	let pool: Object3D | null = null;

	function buildPool(): void {

		disposePool();

		const geometry = new CircleGeometry( CAVE.pool.radius, 64 );
		if ( techniques.pool === 'combined' || techniques.pool === 'mirror' ) {

			const dynamicOnly = new Layers();
			dynamicOnly.set( DYNAMIC_LAYER );
			pool = new StereoReflector( geometry, {
				resolutionScale: options.poolResolutionScale ?? 0.5,
				tint: '#bfe4f7',
				clipBias: 0.003,
				multisample: 0, // the look of its golden images (the default is three's 4)
				probe: techniques.pool === 'combined' ? probe : null,
				layers: techniques.pool === 'combined' ? dynamicOnly : undefined,
			} );

		} else if ( techniques.pool === 'threeReflector' ) {

			const width = renderer.domElement.width * ( options.poolResolutionScale ?? 0.5 );
			const height = renderer.domElement.height * ( options.poolResolutionScale ?? 0.5 );
			pool = new Reflector( geometry, { textureWidth: width, textureHeight: height, color: 0xbfe4f7, clipBias: 0.003 } );

		} else {

			geometry.dispose();
			return;

		}

		pool.name = 'pool';
		pool.rotation.x = - Math.PI / 2;
		pool.position.set( CAVE.pool.x, 0.012, CAVE.pool.z );
		pool.layers.set( POOL_LAYER );
		scene.add( pool );

	}

	function disposePool(): void {

		if ( ! pool ) return;
		scene.remove( pool );
		( pool as unknown as { dispose(): void } ).dispose();
		( pool as Mesh ).geometry.dispose(); // the reflectors leave a geometry they were given to its owner
		pool = null;

	}

	function applyTechniques(): void {

		// Reflections and cubemap shadows on the static surfaces and the moving objects.
		const shadows = techniques.cubemapShadows ? [ { light: sun, softness: 0.55 } ] : [];
		const allShadowed = [ wallMaterial, crystals.material as MeshStandardMaterial, statueMaterial,
			...dynamic.children.map( ( m ) => ( m as Mesh ).material as MeshStandardMaterial ) ];
		for ( const material of new Set( [ ...reflective, ...allShadowed ] ) ) {

			removeLocalCubemap( material );
			material.envMap = null;
			const reflects = reflective.includes( material );
			const local = techniques.reflections === 'local' && reflects;
			// The statue refracts the cave through the probe (ice: ior 1.31), Fresnel-mixed with its reflection.
			const refraction = local && material === statueMaterial ? { refraction: STATUE_REFRACTION } : {};
			if ( local || shadows.length > 0 ) applyLocalCubemap( material, probe, { reflections: local, shadows, ...refraction } );
			// plain: three's own lookup of the same prefiltered cubemap (set again after each bake).
			if ( reflects && techniques.reflections === 'plain' ) material.envMap = probe.environmentTexture;
			if ( reflects && techniques.reflections === 'cubeCamera' ) material.envMap = ensureCubeCamera().texture;
			material.needsUpdate = true;

		}

		renderer.shadowMap.enabled = techniques.shadowMaps !== 'none';
		sun.castShadow = techniques.shadowMaps !== 'none';
		lantern.castShadow = techniques.shadowMaps === 'sunAndPointLight';
		for ( const m of reflective ) m.needsUpdate = true;
		buildPool();

	}

	function ensureCubeCamera(): WebGLCubeRenderTarget {

		if ( ! cubeTarget ) {

			cubeTarget = new WebGLCubeRenderTarget( options.probeResolution ?? 256,
				{ type: HalfFloatType, generateMipmaps: true, minFilter: LinearMipmapLinearFilter } );
			cubeCamera = new CubeCamera( 0.05, 100, cubeTarget );
			cubeCamera.position.copy( probe.position );
			scene.add( cubeCamera );

		}

		return cubeTarget;

	}

	// The bake sees layer 0 (and the bounce light): not the moving objects, not the pool, and not
	// the sun (its patch moves and is shadowed per frame), so it holds the ambient light. One bounce: a
	// second (the walls' reflections in the bake) doubled the start-up for a change hardly seen.
	// The probe bakes the same way again by itself after a lost WebGL context.
	const bakeOptions = { bounces: 1, layers: bakeLayers };

	function capture(): void {

		probe.capture( renderer, scene, bakeOptions );
		usePrefiltered();

	}

	async function captureAsync( options: ProgressiveCaptureOptions = {} ): Promise<void> {

		await probe.captureAsync( renderer, scene, { ...options, ...bakeOptions } );
		usePrefiltered();

	}

	function usePrefiltered(): void {

		// The PMREM exists from the first bake on; materials with plain reflections get it now.
		if ( techniques.reflections === 'plain' ) for ( const material of reflective ) material.envMap = probe.environmentTexture;
		for ( const { plain } of plainTwins.values() ) {

			plain.envMap = probe.environmentTexture;
			plain.needsUpdate = true;

		}

		plainPool.material.envMap = probe.environmentTexture;
		plainPool.material.needsUpdate = true;

	}

	// The comparison's pool: three's plain envMap on a mirror-like surface (no planar pass).
	const plainPool = new Mesh( keep( new CircleGeometry( CAVE.pool.radius, 64 ) ),
		keep( new MeshStandardMaterial( { color: '#bfe4f7', roughness: 0.04, metalness: 1 } ) ) );
	plainPool.name = 'plain pool';
	plainPool.rotation.x = - Math.PI / 2;
	plainPool.position.set( CAVE.pool.x, 0.012, CAVE.pool.z );
	plainPool.layers.set( POOL_LAYER );
	plainPool.visible = false;
	scene.add( plainPool );
	let plainShown = false;

	function showPlain( plain: boolean ): void {

		if ( plain === plainShown ) return;
		plainShown = plain;
		for ( const [ mesh, twins ] of plainTwins ) mesh.material = plain ? twins.plain : twins.ours;
		plainPool.visible = plain && pool !== null;
		if ( pool ) pool.visible = ! plain;

	}

	const sunDirection = new Vector3();
	const sunDrift = new Vector3();

	function update( time: number ): void {

		// The sun drifts around the main opening: its light patch wanders over the floor.
		const a = time * 0.12;
		sunDirection.copy( mainOpening ).add( sunDrift.set( 0.22 * Math.cos( a ), 0, 0.22 * Math.sin( a ) ) ).normalize();
		sun.position.copy( sunDirection ).multiplyScalar( SUN_DISTANCE );
		sun.target.position.set( 0, 0, 0 );
		sun.target.updateMatrixWorld();
		shafts.update( sunDirection, time );
		particles.update( sunDirection, time );

		orb.position.set( 2.6 * Math.cos( time * 0.5 ), 1.4 + 0.25 * Math.sin( time * 1.7 ), 2.2 * Math.sin( time * 0.5 ) );
		const roll = Math.sin( time * 0.35 );
		snowball.position.set( CAVE.pool.x + 1.5 * roll, 0.35, CAVE.pool.z - 0.8 * roll ); // rolls on the frozen pool
		snowball.rotation.z = - roll * 6;
		shard.position.set( - 1.5 + 1.6 * Math.sin( time * 0.8 ), 1.1 + 0.3 * Math.sin( time * 1.1 ), 0.8 * Math.sin( time * 1.6 ) );
		shard.rotation.set( time * 0.9, time * 0.6, 0 );

		if ( techniques.reflections === 'cubeCamera' && cubeCamera ) {

			cubeCamera.update( renderer, scene ); // what a user would do instead: re-render the cube every frame (layer 0)

		}

	}

	update( 0 );
	applyTechniques();
	if ( options.captureAtStart !== false ) capture();

	return {
		scene, probe, sun, techniques, viewLayers, statue,
		generatedTextureBytes: normalMap.image.width * normalMap.image.height * 4 * 4 / 3,
		showPlain,
		get pool() {

			return pool;

		},
		start: { position: new Vector3( - 4.6, 1.6, 3.9 ), target: new Vector3( 1.0, 0.7, - 0.4 ) },
		update,
		capture,
		captureAsync,
		setTechniques( next ) {

			Object.assign( techniques, next );
			applyTechniques();

		},
		dispose() {

			showPlain( false );
			disposePool();
			for ( const material of reflective ) removeLocalCubemap( material );
			for ( const d of disposables ) d.dispose();
			cubeTarget?.dispose();
			probe.dispose();
			renderer.shadowMap.enabled = false;
			renderer.toneMapping = toneMapping;
			renderer.toneMappingExposure = toneMappingExposure;
			sun.dispose();
			lantern.dispose();
			bounce.dispose();
			bakeFill.dispose();

		},
	};

}
