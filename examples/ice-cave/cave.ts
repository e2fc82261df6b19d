// The Ice Cave scene, shared by the demo and the benchmark: one builder, techniques as options.
import {
	BufferAttribute, CircleGeometry, Color, CubeCamera, DirectionalLight, DodecahedronGeometry, Group, HalfFloatType,
	HemisphereLight, Layers, LinearMipmapLinearFilter, Mesh, MeshStandardMaterial, Object3D, PointLight, Scene,
	SphereGeometry, Vector3, WebGLCubeRenderTarget, Box3, IcosahedronGeometry, type BufferGeometry,
	type WebGLRenderer,
} from 'three';
import { Reflector } from 'three/examples/jsm/objects/Reflector.js';
import { LocalCubemap, StereoReflector, applyLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';
import { CAVE, createChamberGeometry, createCrystalsGeometry, fbm } from './geometry.js';

/**
 * Layer 0: static cave (captured). Layer 3: moving objects. Layer 4: the pool (never captured).
 * Layers 1 and 2 are three.js's own in WebXR: it puts the left and right eye cameras on them.
 */
export const STATIC_LAYER = 0;
export const DYNAMIC_LAYER = 3;
export const POOL_LAYER = 4;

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
	dispose(): void;
}

const SUN_DISTANCE = 30;

function frostColours( geometry: BufferGeometry ): void {

	const position = geometry.getAttribute( 'position' ) as BufferAttribute;
	const colours = new Float32Array( position.count * 3 );
	const p = new Vector3();
	const ice = new Color( '#cfeeff' ), rock = new Color( '#5f7f99' ), snow = new Color( '#f2f8ff' ), c = new Color();
	for ( let i = 0; i < position.count; i ++ ) {

		p.fromBufferAttribute( position, i );
		const n = 0.5 + 0.5 * fbm( p.clone().multiplyScalar( 0.45 ), 3 );
		c.copy( rock ).lerp( ice, Math.min( 1, Math.max( 0, n * 1.4 - 0.1 ) ) );
		if ( p.y < 0.001 ) c.lerp( snow, 0.55 );
		colours.set( [ c.r, c.g, c.b ], i * 3 );

	}

	geometry.setAttribute( 'color', new BufferAttribute( colours, 3 ) );

}

export function createIceCave( options: IceCaveOptions ): IceCave {

	const { renderer } = options;
	const techniques: CaveTechniques = { ...DEFAULT_TECHNIQUES, ...options.techniques };
	const scene = new Scene();
	scene.background = new Color( '#9fd4ff' ); // the sky, seen through the openings
	const disposables: Array<{ dispose(): void }> = [];
	const keep = <T extends { dispose(): void }>( d: T ) => ( disposables.push( d ), d );

	const viewLayers = new Layers();
	viewLayers.enableAll();

	// Static cave: captured into the probe, shadowed by it, casting no shadow-map shadows.
	const chamberGeometry = keep( createChamberGeometry() );
	frostColours( chamberGeometry );
	const wallMaterial = keep( new MeshStandardMaterial( { vertexColors: true, roughness: 0.32, metalness: 0.05 } ) );
	const chamber = new Mesh( chamberGeometry, wallMaterial );
	chamber.name = 'chamber';
	chamber.receiveShadow = true;
	scene.add( chamber );

	const crystals = new Mesh(
		keep( createCrystalsGeometry( [
			{ at: new Vector3( - 4.6, 0, - 2.4 ), count: 7, height: 1.5 },
			{ at: new Vector3( 3.8, 0, - 3.4 ), count: 6, height: 1.9 },
			{ at: new Vector3( - 2.2, 0, 3.9 ), count: 5, height: 1.2 },
			{ at: new Vector3( 5.2, 0, 1.6 ), count: 4, height: 1.0 },
		] ) ),
		keep( new MeshStandardMaterial( { color: '#9fdcff', roughness: 0.06, metalness: 0.35, emissive: '#0b2a44' } ) ),
	);
	crystals.name = 'crystals';
	crystals.receiveShadow = true;
	scene.add( crystals );

	// The proxy box: the chamber's bounds pulled in to where most of the wall is.
	const bounds = new Box3().setFromObject( chamber );
	const center = bounds.getCenter( new Vector3() );
	const size = bounds.getSize( new Vector3() );
	const box = new Box3().setFromCenterAndSize( center, size.multiply( new Vector3( 0.86, 1, 0.86 ) ) );
	box.min.y = 0;
	box.max.y = bounds.max.y * 0.88;
	const probe = new LocalCubemap( { position: new Vector3( 0.3, 1.7, 0.2 ), box, resolution: options.probeResolution ?? 256 } );

	// Light.
	const sun = new DirectionalLight( '#fff1d6', 5.5 );
	// Seen by every viewing camera and by the pool's dynamic-only pass, not by the bake (layer 0).
	sun.layers.set( DYNAMIC_LAYER );
	sun.shadow.mapSize.set( 1024, 1024 );
	Object.assign( sun.shadow.camera, { left: - 8, right: 8, top: 8, bottom: - 8, near: 1, far: 60 } );
	sun.shadow.bias = - 0.0005;
	scene.add( sun, sun.target );
	const sky = new HemisphereLight( '#b5dcff', '#3a5874', 1.6 );
	sky.layers.enableAll();
	scene.add( sky );
	const lantern = new PointLight( '#ffb36b', 6, 9, 2 );
	lantern.position.set( - 3.2, 1.3, 1.2 );
	lantern.layers.enableAll();
	lantern.shadow.mapSize.set( 256, 256 );
	scene.add( lantern );

	// Moving objects: not in the cubemap, shadowed by shadow maps, reflected by the pool's planar pass.
	const dynamic = new Group();
	const orb = new Mesh( keep( new IcosahedronGeometry( 0.28, 3 ) ), keep( new MeshStandardMaterial( { color: '#bfefff', emissive: '#3aa6ff', emissiveIntensity: 0.8, roughness: 0.1 } ) ) );
	const snowball = new Mesh( keep( new SphereGeometry( 0.35, 32, 16 ) ), keep( new MeshStandardMaterial( { color: '#f4f8ff', roughness: 0.9 } ) ) );
	const shard = new Mesh( keep( new DodecahedronGeometry( 0.3, 0 ) ), keep( new MeshStandardMaterial( { color: '#7fc4ff', roughness: 0.05, metalness: 0.5 } ) ) );
	for ( const mesh of [ orb, snowball, shard ] ) {

		mesh.castShadow = true;
		mesh.layers.set( DYNAMIC_LAYER );
		dynamic.add( mesh );

	}

	scene.add( dynamic );

	const reflective: MeshStandardMaterial[] = [ wallMaterial, crystals.material as MeshStandardMaterial, shard.material as MeshStandardMaterial, orb.material as MeshStandardMaterial ];

	let cubeCamera: CubeCamera | null = null;
	let cubeTarget: WebGLCubeRenderTarget | null = null;
	let pool: Object3D | null = null;

	function buildPool(): void {

		disposePool();

		const geometry = new CircleGeometry( 1.9, 64 );
		if ( techniques.pool === 'combined' || techniques.pool === 'mirror' ) {

			const dynamicOnly = new Layers();
			dynamicOnly.set( DYNAMIC_LAYER );
			pool = new StereoReflector( geometry, {
				resolutionScale: options.poolResolutionScale ?? 0.5,
				tint: '#d6f1ff',
				clipBias: 0.003,
				multisample: 0, // the look of its golden images (the default is three's 4)
				probe: techniques.pool === 'combined' ? probe : null,
				layers: techniques.pool === 'combined' ? dynamicOnly : undefined,
			} );

		} else if ( techniques.pool === 'threeReflector' ) {

			const width = renderer.domElement.width * ( options.poolResolutionScale ?? 0.5 );
			const height = renderer.domElement.height * ( options.poolResolutionScale ?? 0.5 );
			pool = new Reflector( geometry, { textureWidth: width, textureHeight: height, color: 0xd6f1ff, clipBias: 0.003 } );

		} else {

			geometry.dispose();
			return;

		}

		pool.name = 'pool';
		pool.rotation.x = - Math.PI / 2;
		pool.position.set( 1.3, 0.012, 1.5 );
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
		const allShadowed = [ wallMaterial, crystals.material as MeshStandardMaterial, ...dynamic.children.map( ( m ) => ( m as Mesh ).material as MeshStandardMaterial ) ];
		for ( const material of new Set( [ ...reflective, ...allShadowed ] ) ) {

			removeLocalCubemap( material );
			material.envMap = null;
			const reflects = reflective.includes( material );
			const local = techniques.reflections === 'local' && reflects;
			if ( local || shadows.length > 0 ) applyLocalCubemap( material, probe, { reflections: local, shadows } );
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

			cubeTarget = new WebGLCubeRenderTarget( options.probeResolution ?? 256, { type: HalfFloatType, generateMipmaps: true, minFilter: LinearMipmapLinearFilter } );
			cubeCamera = new CubeCamera( 0.05, 100, cubeTarget );
			cubeCamera.position.copy( probe.position );
			scene.add( cubeCamera );

		}

		return cubeTarget;

	}

	function capture(): void {

		// The bake sees layer 0 only: not the moving objects, not the pool, and not the sun (its
		// patch moves and is shadowed per frame), so it holds the ambient light. Two bounces let
		// the walls' own reflections into the bake. The probe bakes the same way again by itself
		// after a lost WebGL context.
		probe.capture( renderer, scene, { bounces: 2 } );
		// The PMREM exists from the first bake on; materials with plain reflections get it now.
		if ( techniques.reflections === 'plain' ) for ( const material of reflective ) material.envMap = probe.environmentTexture;

	}

	const sunDirection = new Vector3();
	const sunDrift = new Vector3();
	const mainOpening = CAVE.openings[ 0 ].direction;

	function update( time: number ): void {

		// The sun drifts around the main opening: its light patch wanders over the floor.
		const a = time * 0.12;
		sunDirection.copy( mainOpening ).add( sunDrift.set( 0.22 * Math.cos( a ), 0, 0.22 * Math.sin( a ) ) ).normalize();
		sun.position.copy( sunDirection ).multiplyScalar( SUN_DISTANCE );
		sun.target.position.set( 0, 0, 0 );
		sun.target.updateMatrixWorld();

		orb.position.set( 2.6 * Math.cos( time * 0.5 ), 1.4 + 0.25 * Math.sin( time * 1.7 ), 2.2 * Math.sin( time * 0.5 ) );
		const roll = Math.sin( time * 0.35 );
		snowball.position.set( 1.3 + 2.4 * roll, 0.35, 1.6 - 1.2 * roll );
		snowball.rotation.z = - roll * 6;
		shard.position.set( - 1.5 + 1.6 * Math.sin( time * 0.8 ), 1.1 + 0.3 * Math.sin( time * 1.1 ), 0.8 * Math.sin( time * 1.6 ) );
		shard.rotation.set( time * 0.9, time * 0.6, 0 );

		if ( techniques.reflections === 'cubeCamera' && cubeCamera ) {

			cubeCamera.update( renderer, scene ); // what a user would do instead: re-render the cube every frame (layer 0)

		}

	}

	update( 0 );
	applyTechniques();
	capture();

	return {
		scene, probe, sun, techniques, viewLayers,
		get pool() {

			return pool;

		},
		start: { position: new Vector3( - 4.6, 1.6, 3.9 ), target: new Vector3( 1.0, 0.7, - 0.4 ) },
		update,
		capture,
		setTechniques( next ) {

			Object.assign( techniques, next );
			applyTechniques();

		},
		dispose() {

			disposePool();
			for ( const material of reflective ) removeLocalCubemap( material );
			for ( const d of disposables ) d.dispose();
			cubeTarget?.dispose();
			probe.dispose();
			renderer.shadowMap.enabled = false;
			sun.dispose();
			lantern.dispose();

		},
	};

}
