// Soft shadows from the local cubemap on a real WebGL2 context: a room with one window, lit from
// outside, seen from straight above so each pixel is a known floor point. Every function returns
// per-pixel visibility of the light, v = (shaded - lightOff) / (unshadowed - lightOff), which
// does not depend on the BRDF; the spec compares it with tests/oracle/shadowRoom.ts.
import {
	AmbientLight, Box3, BoxGeometry, Color, CubeTexture, DataTexture, DirectionalLight, DoubleSide, FloatType, Mesh,
	MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial,
	OrthographicCamera, PerspectiveCamera, PlaneGeometry, PointLight, REVISION, RGBAFormat, Scene, ShaderMaterial, SpotLight,
	Vector3, WebGLRenderTarget, WebGLRenderer, type Light, type Material,
} from 'three';
import { LocalCubemap, applyLocalCubemap, registerLocalCubemapChunks, removeLocalCubemap } from 'three-local-cubemap';
import { addShadowRoomWalls } from './shadowRoomWalls.js';
import { ORACLE_ROOM, SOFTNESS_ROOM, type ShadowRoom, type Vec3 } from '../../oracle/shadowRoom.js';

const DYNAMIC_LAYER = 1;

const renderer = new WebGLRenderer( { antialias: false } );
renderer.setPixelRatio( 1 );
renderer.setSize( 64, 64 );
renderer.shadowMap.enabled = true;
document.body.appendChild( renderer.domElement );

function glErrors(): number[] {

	const gl = renderer.getContext();
	const errors: number[] = [];
	for ( let e = gl.getError(); e !== gl.NO_ERROR && errors.length < 8; e = gl.getError() ) errors.push( e );
	return errors;

}

interface Lab {
	room: ShadowRoom;
	scene: Scene;
	camera: OrthographicCamera;
	floor: Mesh;
	walls: Mesh[];
	probe: LocalCubemap;
	target: WebGLRenderTarget;
	/** The floor's own material (shadows get applied to it) and a plain twin for the unshadowed reference. */
	shadowed: FloorMaterial;
	plain: FloorMaterial;
	dispose(): void;
}

type FloorMaterial = MeshLambertMaterial | MeshPhongMaterial | MeshStandardMaterial | MeshPhysicalMaterial;
export type FloorType = 'lambert' | 'phong' | 'standard' | 'physical';

function floorMaterial( type: FloorType ): FloorMaterial {

	switch ( type ) {

		case 'lambert': return new MeshLambertMaterial( { color: 0xffffff } );
		case 'phong': return new MeshPhongMaterial( { color: 0xffffff, specular: 0x222222, shininess: 20 } );
		case 'standard': return new MeshStandardMaterial( { color: 0xffffff, roughness: 0.7, metalness: 0 } );
		case 'physical': return new MeshPhysicalMaterial( { color: 0xffffff, roughness: 0.7, metalness: 0, clearcoat: 0.5 } );

	}

}

/** The room: walls (unlit, opaque, in the capture), a white floor, the window a hole in +x. */
function makeLab( room: ShadowRoom, floorType: FloorType = 'lambert' ): Lab {

	const scene = new Scene();
	scene.background = new Color( 0x336699 ); // opaque background: alpha must still come out 0 there
	scene.add( new AmbientLight( 0xffffff, 0.2 ) );
	const [ x0, y0, z0 ] = room.min;
	const [ x1, y1, z1 ] = room.max;
	const wallMaterial = new MeshBasicMaterial( { color: 0x808080, side: DoubleSide } );
	const walls = addShadowRoomWalls( scene, room, wallMaterial );
	// Only the shadow camera's layers keep the walls out of the shadow map.
	for ( const wall of walls ) wall.castShadow = true;
	const disposables: Array<{ dispose(): void }> = [ wallMaterial, ...walls.map( ( wall ) => wall.geometry ) ];

	const shadowed = floorMaterial( floorType );
	const plain = floorMaterial( floorType );
	const floorGeometry = new PlaneGeometry( x1 - x0, z1 - z0 );
	const floor = new Mesh( floorGeometry, shadowed );
	floor.rotation.x = - Math.PI / 2;
	floor.position.set( ( x0 + x1 ) / 2, y0, ( z0 + z1 ) / 2 );
	floor.receiveShadow = true;
	scene.add( floor );
	disposables.push( floorGeometry, shadowed, plain );

	const camera = new OrthographicCamera( x0 - ( x0 + x1 ) / 2, x1 - ( x0 + x1 ) / 2, ( z1 - z0 ) / 2, - ( z1 - z0 ) / 2, 0.01, y1 - y0 );
	camera.position.set( ( x0 + x1 ) / 2, y1 - 0.05, ( z0 + z1 ) / 2 );
	camera.up.set( 0, 0, - 1 ); // image top = -z, right = +x: row j, column i as in floorPoint()
	camera.lookAt( camera.position.x, y0, camera.position.z );
	// Layer 0 only: a dynamic box must not hide the floor it shadows.

	const probe = new LocalCubemap( {
		position: new Vector3( ...room.probe ), box: new Box3( new Vector3( ...room.min ), new Vector3( ...room.max ) ),
		resolution: room.resolution,
	} );
	const target = new WebGLRenderTarget( room.size, room.size, { type: FloatType, format: RGBAFormat } );

	return {
		room, scene, camera, floor, walls, probe, target, shadowed, plain,
		dispose() {

			probe.dispose();
			target.dispose();
			for ( const d of disposables ) d.dispose();

		},
	};

}

/** The red channel of a render of the floor, top row first. */
function renderFloor( lab: Lab, material: Material ): Float32Array {

	lab.floor.material = material;
	renderer.setRenderTarget( lab.target );
	renderer.render( lab.scene, lab.camera );
	renderer.setRenderTarget( null );
	const n = lab.room.size;
	const rgba = new Float32Array( n * n * 4 );
	renderer.readRenderTargetPixels( lab.target, 0, 0, n, n, rgba );
	const red = new Float32Array( n * n );
	for ( let j = 0; j < n; j ++ ) for ( let i = 0; i < n; i ++ ) red[ j * n + i ] = rgba[ ( ( n - 1 - j ) * n + i ) * 4 ];
	return red;

}

/** v = (shaded - dark) / (lit - dark), per pixel. */
function visibility( shaded: Float32Array, lit: Float32Array, dark: Float32Array ): number[] {

	return Array.from( shaded, ( s, k ) => ( s - dark[ k ] ) / Math.max( lit[ k ] - dark[ k ], 1e-6 ) );

}

/** Renders lit (no shadows), dark (light off) and shaded with `light`; returns the visibility. */
function measure( lab: Lab, light: Light, shaded: () => Float32Array ): number[] {

	const intensity = light.intensity;
	const lit = renderFloor( lab, lab.plain );
	light.intensity = 0;
	const dark = renderFloor( lab, lab.plain );
	light.intensity = intensity;
	return visibility( shaded(), lit, dark );

}

function setUncorrected( material: Material, on: boolean ): void {

	const defines = ( material as unknown as { defines: Record<string, string> } ).defines;
	if ( on ) defines.LOCAL_CUBEMAP_SHADOW_UNCORRECTED = '';
	else delete defines.LOCAL_CUBEMAP_SHADOW_UNCORRECTED;
	material.needsUpdate = true;

}

const api = {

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
		const captureErrors = glErrors();

		setUncorrected( lab.shadowed, true );
		const uncorrected = measure( lab, light, () => renderFloor( lab, lab.shadowed ) );
		setUncorrected( lab.shadowed, false );

		const corrected: number[][] = [];
		let programsBefore = 0;
		lights.forEach( ( position, k ) => {

			light.position.set( ...position );
			corrected.push( measure( lab, light, () => renderFloor( lab, lab.shadowed ) ) );
			if ( k === 0 ) programsBefore = renderer.info.programs?.length ?? - 1;

		} );
		const programsAfter = renderer.info.programs?.length ?? - 1;

		lab.dispose();
		return { corrected, uncorrected, programsBefore, programsAfter, captureErrors, errors: glErrors() };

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
		return { images, programs, errors: glErrors() };

	},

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
		return { cubemapOnly, shadowMapOnly, both, twice, errors: glErrors() };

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
		return { otherWhenUnnamed, otherWhenNamed, errors: glErrors() };

	},

	/**
	 * A hand-written ShaderMaterial on the floor that calls localCubemapShadowVisibility() from
	 * the registered chunk, writing the visibility of a point light as red.
	 */
	shaderMaterial( light: Vec3, softness: number ) {

		const lab = makeLab( ORACLE_ROOM );
		lab.probe.capture( renderer, lab.scene );
		registerLocalCubemapChunks();
		const material = new ShaderMaterial( {
			defines: { USE_LOCAL_CUBEMAP: '', LOCAL_CUBEMAP_SHADOWS: 1 },
			uniforms: {
				localCubemap: lab.probe.uniform,
				localCubemapShadowMap: lab.probe.shadowTexture,
				localCubemapShadowMaxLevel: { value: Math.log2( ORACLE_ROOM.resolution ) },
				localCubemapShadowFlipX: { value: 1 },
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
		return { visibility, errors: glErrors() };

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
		const errorsAfterAgain = glErrors();
		applyLocalCubemap( lab.shadowed, lab.probe, { reflections: false, shadows: [ { light: lb, softness: 0.25 } ] } );
		const aWhenBNamed = alone( la, lb );
		const bWhenBNamed = alone( lb, la );
		lab.dispose();
		return { first, unbound, again, errorsAfterAgain, aWhenBNamed, bWhenBNamed, errors: glErrors() };

	},

	/**
	 * A probe on a CubeTexture made elsewhere (six 4×4 faces, alpha 0 on +x and +y images, 1 on
	 * the others): the alpha the shadow lookup reads toward ±x, ±y, ±z, and the colour three
	 * itself shows in each direction as a scene background (its convention for such textures).
	 */
	loadedCubeTexture() {

		const colours = [ [ 255, 0, 0 ], [ 0, 255, 0 ], [ 0, 0, 255 ], [ 255, 255, 0 ], [ 0, 255, 255 ], [ 255, 0, 255 ] ];
		const alphas = [ 0, 255, 0, 255, 255, 255 ];
		const faces = colours.map( ( c, k ) => {

			const data = new Uint8Array( 4 * 4 * 4 );
			for ( let p = 0; p < 16; p ++ ) data.set( [ ...c, alphas[ k ] ], p * 4 );
			const face = new DataTexture( data, 4, 4, RGBAFormat );
			face.needsUpdate = true;
			return face;

		} );
		const cube = new CubeTexture( faces as unknown as HTMLImageElement[] );
		cube.format = RGBAFormat;
		cube.needsUpdate = true;

		const directions: Vec3[] = [ [ 1, 0, 0 ], [ - 1, 0, 0 ], [ 0, 1, 0 ], [ 0, - 1, 0 ], [ 0, 0, 1 ], [ 0, 0, - 1 ] ];

		// What three shows for this texture in each direction.
		const backgroundScene = new Scene();
		backgroundScene.background = cube;
		const eye = new PerspectiveCamera( 30, 1, 0.1, 10 );
		const pixel = new WebGLRenderTarget( 1, 1 );
		const shown = directions.map( ( d ) => {

			eye.position.set( 0, 0, 0 );
			eye.up.set( ...( Math.abs( d[ 1 ] ) > 0.5 ? [ 0, 0, 1 ] as Vec3 : [ 0, 1, 0 ] as Vec3 ) );
			eye.lookAt( ...d );
			renderer.setRenderTarget( pixel );
			renderer.render( backgroundScene, eye );
			renderer.setRenderTarget( null );
			const rgba = new Uint8Array( 4 );
			renderer.readRenderTargetPixels( pixel, 0, 0, 1, 1, rgba );
			return colours.findIndex( ( c ) => c.every( ( x, i ) => Math.abs( x - rgba[ i ] ) < 8 ) );

		} );

		// What the shadow lookup reads: a small plane at C facing the light, directional light along d.
		const probe = new LocalCubemap( { position: new Vector3(), box: new Box3( new Vector3( - 1, - 1, - 1 ), new Vector3( 1, 1, 1 ) ), texture: cube } );
		const scene = new Scene();
		const light = new DirectionalLight( 0xffffff, 3 );
		scene.add( light, light.target );
		const shadowedMaterial = new MeshLambertMaterial( { color: 0xffffff } );
		const plainMaterial = new MeshLambertMaterial( { color: 0xffffff } );
		applyLocalCubemap( shadowedMaterial, probe, { reflections: false, shadows: [ { light, softness: 0 } ] } );
		const card: Mesh = new Mesh( new PlaneGeometry( 0.02, 0.02 ), shadowedMaterial );
		scene.add( card );
		const target = new WebGLRenderTarget( 4, 4, { type: FloatType } );
		const view = new OrthographicCamera( - 0.005, 0.005, 0.005, - 0.005, 0.01, 1 );
		const read = ( material: Material ) => {

			card.material = material;
			renderer.setRenderTarget( target );
			renderer.render( scene, view );
			renderer.setRenderTarget( null );
			const rgba = new Float32Array( 16 * 4 );
			renderer.readRenderTargetPixels( target, 0, 0, 4, 4, rgba );
			return rgba[ 0 ];

		};
		const visibility = directions.map( ( d ) => {

			light.position.set( ...d );
			card.position.set( 0, 0, 0 );
			card.lookAt( ...d ); // the card's front faces the light
			view.position.set( d[ 0 ] * 0.5, d[ 1 ] * 0.5, d[ 2 ] * 0.5 );
			view.up.set( ...( Math.abs( d[ 1 ] ) > 0.5 ? [ 0, 0, 1 ] as Vec3 : [ 0, 1, 0 ] as Vec3 ) );
			view.lookAt( 0, 0, 0 );
			const lit = read( plainMaterial );
			light.intensity = 0;
			const dark = read( plainMaterial );
			light.intensity = 3;
			return ( read( shadowedMaterial ) - dark ) / ( lit - dark );

		} );

		const result = { shown, visibility, alphas: alphas.map( ( a ) => a / 255 ), errors: glErrors() };
		pixel.dispose();
		target.dispose();
		shadowedMaterial.dispose();
		plainMaterial.dispose();
		card.geometry.dispose();
		probe.dispose();
		cube.dispose();
		return result;

	},

	/**
	 * The captured alpha, read back through a shader: an opaque (transparent: false, opacity 0.5)
	 * plane at +x, a 0.3 pane at +z, a fully transparent pane at -z, a 0.4 pane before an opaque
	 * plane at +y, two 0.5 panes at -y, nothing at -x (an opaque background colour).
	 */
	captureAlpha() {

		const scene = new Scene();
		const backgroundColour = new Color( 0.25, 0.5, 0.75 );
		scene.background = backgroundColour;
		const disposables: Array<{ dispose(): void }> = [];
		const plane = ( axis: Vec3, distance: number, colour: number, options: { transparent?: boolean; opacity?: number } ) => {

			const geometry = new PlaneGeometry( 1.2, 1.2 );
			const material = new MeshBasicMaterial( { color: colour, side: DoubleSide, ...options } );
			const mesh = new Mesh( geometry, material );
			mesh.position.set( axis[ 0 ] * distance, axis[ 1 ] * distance, axis[ 2 ] * distance );
			mesh.lookAt( 0, 0, 0 );
			scene.add( mesh );
			disposables.push( geometry, material );

		};

		plane( [ 1, 0, 0 ], 3, 0xff0000, { opacity: 0.5 } );
		plane( [ 0, 0, 1 ], 3, 0x00ff00, { transparent: true, opacity: 0.3 } );
		plane( [ 0, 0, - 1 ], 3, 0x0000ff, { transparent: true, opacity: 0 } );
		plane( [ 0, 1, 0 ], 3, 0xffffff, {} );
		plane( [ 0, 1, 0 ], 2, 0xffffff, { transparent: true, opacity: 0.4 } );
		plane( [ 0, - 1, 0 ], 3, 0xffffff, { transparent: true, opacity: 0.5 } );
		plane( [ 0, - 1, 0 ], 2, 0xffffff, { transparent: true, opacity: 0.5 } );

		const probe = new LocalCubemap( { position: new Vector3(), box: new Box3( new Vector3( - 5, - 5, - 5 ), new Vector3( 5, 5, 5 ) ), resolution: 64 } );

		// Renderer state a capture must leave alone.
		const outer = new WebGLRenderTarget( 8, 8 );
		renderer.setRenderTarget( outer );
		renderer.setClearColor( 0x123456, 0.25 );
		renderer.autoClear = false;
		const gl = renderer.getContext();
		const state = () => ( {
			target: renderer.getRenderTarget() === outer,
			clearColor: renderer.getClearColor( new Color() ).getHex(),
			clearAlpha: renderer.getClearAlpha(),
			autoClear: renderer.autoClear,
			background: scene.background === backgroundColour,
			overrideMaterial: scene.overrideMaterial,
			colorMask: Array.from( gl.getParameter( gl.COLOR_WRITEMASK ) as boolean[] ),
			shadowAutoUpdate: renderer.shadowMap.autoUpdate,
		} );
		const before = state();
		probe.capture( renderer, scene );
		const after = state();
		renderer.setRenderTarget( null );
		renderer.autoClear = true;
		renderer.setClearColor( 0x000000, 0 );

		// Read the cube back along the six axes at level 0, and -x at the last mip level.
		const directions: Vec3[] = [ [ 1, 0, 0 ], [ 0, 0, 1 ], [ 0, 0, - 1 ], [ 0, 1, 0 ], [ 0, - 1, 0 ], [ - 1, 0, 0 ], [ - 1, 0, 0 ] ];
		const levels = [ 0, 0, 0, 0, 0, 0, Math.log2( 64 ) ];
		const readout = new ShaderMaterial( {
			uniforms: {
				cube: { value: probe.texture },
				directions: { value: directions.map( ( d ) => new Vector3( ...d ) ) },
				levels: { value: levels },
			},
			vertexShader: 'void main() { gl_Position = vec4( position.xy * 2.0, 0.0, 1.0 ); }',
			fragmentShader: `
				uniform samplerCube cube;
				uniform vec3 directions[ 7 ];
				uniform float levels[ 7 ];
				void main() {
					int k = int( gl_FragCoord.x );
					gl_FragColor = textureLod( cube, directions[ k ], levels[ k ] );
				}`,
		} );
		const quad = new Mesh( new PlaneGeometry( 1, 1 ), readout );
		const quadScene = new Scene();
		quadScene.add( quad );
		const samples = new WebGLRenderTarget( 7, 1, { type: FloatType } );
		renderer.setRenderTarget( samples );
		renderer.render( quadScene, new OrthographicCamera() );
		renderer.setRenderTarget( null );
		const rgba = new Float32Array( 7 * 4 );
		renderer.readRenderTargetPixels( samples, 0, 0, 7, 1, rgba );

		// After the capture, colour writes work again: a red clear of the canvas reads back red.
		renderer.setClearColor( 0xff0000, 1 );
		renderer.clear();
		const pixel = new Uint8Array( 4 );
		gl.readPixels( 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel );
		renderer.setClearColor( 0x000000, 0 );

		const result = {
			samples: Array.from( { length: 7 }, ( _, k ) => Array.from( rgba.slice( k * 4, k * 4 + 4 ) ) ),
			background: backgroundColour.toArray(),
			before, after, canvasPixel: Array.from( pixel ),
		};
		samples.dispose();
		outer.dispose();
		readout.dispose();
		quad.geometry.dispose();
		probe.dispose();
		for ( const d of disposables ) d.dispose();
		return { ...result, errors: glErrors() };

	},

};

declare global {
	interface Window { shadowLab: typeof api }
}

window.shadowLab = api;
