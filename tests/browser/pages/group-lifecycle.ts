// A probe group's lifecycle on WebGL2: programs while probes move, grow and are added; memory
// after dispose; a group of one against the probe alone.
import {
	AmbientLight, Box3, BoxGeometry, Color, Matrix4, Mesh, MeshBasicMaterial, MeshLambertMaterial, MeshStandardMaterial,
	PerspectiveCamera, PlaneGeometry, PointLight, Scene, SphereGeometry, Vector3, WebGLRenderer,
} from 'three';
import { LocalCubemap, LocalCubemapGroup, applyLocalCubemap, removeLocalCubemap, type LocalCubemapMaterial } from 'three-local-cubemap';

const WIDTH = 128, HEIGHT = 96;
const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: true } );
renderer.setPixelRatio( 1 );
renderer.setSize( WIDTH, HEIGHT );
document.body.appendChild( renderer.domElement );

/** The light outside the room's open +x wall (makeScene( true )): it lights the floor for x > 0 through the opening. */
const OUTSIDE_LIGHT = new Vector3( 9, 6, 0 );

/** `opening`: the room's +x wall left out (drawn nowhere: alpha 0 in the probe there), so shadows have an opening to look through. */
function makeScene( opening = false ): { scene: Scene; camera: PerspectiveCamera; dispose(): void } {

	const scene = new Scene();
	scene.background = new Color( 0x102030 );
	const disposables: Array<{ dispose(): void }> = [];
	const add = ( geometry: BoxGeometry, colour: number, at: Vector3, backSide = false ) => {

		const material = new MeshLambertMaterial( { color: colour, side: backSide ? 1 : 0 } );
		// BoxGeometry's first group is its +x face.
		const mesh = new Mesh( geometry, backSide
			&& opening ? [ new MeshLambertMaterial( { visible: false } ), ...new Array( 5 ).fill( material ) ] : material );
		mesh.position.copy( at );
		// Uploaded by the first render, whatever the camera sees: memory counts start complete.
		mesh.frustumCulled = false;
		scene.add( mesh );
		disposables.push( geometry, material );

	};

	add( new BoxGeometry( 12, 4, 6 ), 0x887766, new Vector3( 0, 2, 0 ), true );
	add( new BoxGeometry( 1, 1, 1 ), 0xff3300, new Vector3( - 3, 0.5, - 2 ) );
	add( new BoxGeometry( 1, 2, 1 ), 0x0066ff, new Vector3( 3, 1, 1.5 ) );
	scene.add( new AmbientLight( 0xffffff, 2 ) );
	const camera = new PerspectiveCamera( 60, WIDTH / HEIGHT, 0.05, 50 );
	camera.position.set( 0, 1.6, 2.8 );
	camera.lookAt( 0, 1, 0 );
	return { scene, camera, dispose: () => disposables.forEach( ( d ) => d.dispose() ) };

}

function probeAt( x: number, influence?: Box3 ): LocalCubemap {

	return new LocalCubemap( {
		position: new Vector3( x, 1.5, 0 ), box: new Box3( new Vector3( - 6, 0, - 3 ), new Vector3( 6, 4, 3 ) ),
		influence: influence ?? new Box3( new Vector3( x - 3, 0, - 3 ), new Vector3( x + 3, 4, 3 ) ), blendDistance: 1, resolution: 32,
	} );

}

function pixels(): Uint8Array {

	const gl = renderer.getContext();
	const out = new Uint8Array( WIDTH * HEIGHT * 4 );
	gl.readPixels( 0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, out );
	return out;

}

function hash( data: Uint8Array ): number {

	let h = 0;
	for ( let i = 0; i < data.length; i ++ ) h = ( h * 31 + data[ i ] ) >>> 0;
	return h;

}

const api = {

	/** Programs and images while the group changes within its compiled maximum. */
	programsWhileProbesChange() {

		const { scene, camera, dispose } = makeScene( true );
		const light = new PointLight( 0xffffff, 60, 0, 2 );
		light.position.copy( OUTSIDE_LIGHT );
		scene.add( light );
		const group = new LocalCubemapGroup( [ probeAt( - 2 ), probeAt( 2 ) ], { maxProbesPerMaterial: 4 } );
		// Reflections (Basic, Standard), and reflections with the group's shadows (Lambert).
		const materials: LocalCubemapMaterial[] = [ new MeshBasicMaterial(), new MeshStandardMaterial( { metalness: 1, roughness: 0.1 } ),
			new MeshLambertMaterial( { color: 0xcccccc } ) ];
		const geometry = new SphereGeometry( 0.5, 32, 16 );
		materials.forEach( ( m, i ) => {

			applyLocalCubemap( m, group, i === 2 ? { shadows: [ { light, softness: 0.8 } ] } : {} );
			const mesh = new Mesh( geometry, m );
			mesh.position.set( [ - 0.8, 0.8, 0 ][ i ], i === 2 ? 0.45 : 1, i === 2 ? 0.8 : 0 );
			scene.add( mesh );

		} );

		// Captured with the materials bound: their render-target variants (no tone mapping, linear
		// output) are compiled now, not when the third probe is captured below.
		group.capture( renderer, scene );
		const frames: Array<{ programs: number; hash: number; keys: string }> = [];
		const frame = () => {

			renderer.render( scene, camera );
			frames.push( { programs: renderer.info.programs!.length, hash: hash( pixels() ),
				keys: renderer.info.programs!.map( ( p ) => ( p as unknown as { name: string } ).name ).join( ',' ) } );

		};

		frame();
		group.probes[ 0 ].position.x += 0.7; // move C
		group.probes[ 0 ].update();
		frame();
		group.probes[ 1 ].influence!.min.x -= 1.5; // grow an influence
		group.probes[ 1 ].update();
		frame();
		const third = probeAt( 0, new Box3( new Vector3( - 1, 0, - 3 ), new Vector3( 1, 4, 3 ) ) );
		third.priority = 1;
		third.capture( renderer, scene );
		group.add( third ); // a probe added within the maximum
		frame();

		geometry.dispose();
		for ( const m of materials ) m.dispose();
		group.dispose();
		dispose();
		return frames;

	},

	/**
	 * renderer.info.memory before a group exists and after it (and its material) is disposed, for
	 * two cycles: three keeps one texture after the very first PBR probe use (with a single probe
	 * too, not the group's doing), so the second cycle is the one that must return exactly.
	 */
	memoryAfterDispose() {

		const { scene, camera, dispose } = makeScene();
		renderer.render( scene, camera );
		const cycle = () => {

			const before = { ...renderer.info.memory };
			const group = new LocalCubemapGroup( [ probeAt( - 2 ), probeAt( 0 ), probeAt( 2 ) ] );
			const materials = [ new MeshStandardMaterial( { metalness: 1, roughness: 0.2 } ), new MeshBasicMaterial() ];
			const geometry = new SphereGeometry( 0.5, 16, 8 );
			for ( const material of materials ) {

				applyLocalCubemap( material, group );
				scene.add( new Mesh( geometry, material ) );

			}

			group.capture( renderer, scene, { bounces: 2 } ); // bound materials in the scene: the feedback guard
			renderer.render( scene, camera );
			const during = { ...renderer.info.memory };
			for ( const mesh of scene.children.filter( ( o ) => ( o as Mesh ).geometry === geometry ) ) scene.remove( mesh );
			geometry.dispose();
			for ( const material of materials ) material.dispose();
			group.dispose();
			renderer.render( scene, camera );
			return { before, during, after: { ...renderer.info.memory } };

		};

		const first = cycle();
		const second = cycle();
		dispose();
		// WebGL runs behind the page: wait for the captures' GPU work here, or the next test's first
		// synchronous call (a program link) would wait for it (minutes on a CPU rasterizer).
		renderer.getContext().finish();
		pixels();
		return { first, second };

	},

	/**
	 * A group of one (influence = box, no fade) renders the probe alone bit for bit. 'lambert-shadows':
	 * a Lambert floor and sphere, reflections and soft shadows of a light outside the room's opening;
	 * `shadowed` then counts the pixels the shadows change (the comparison is not of two unshadowed images).
	 */
	groupOfOne( kind: 'basic' | 'basic-oriented' | 'standard' | 'lambert-shadows' | 'basic-refraction' | 'standard-refraction' ) {

		const shadows = kind === 'lambert-shadows';
		// Refraction (with dispersion and absorption) mixed with the reflections by Fresnel; the
		// Standard one also with the probe's distance-based roughness.
		const refraction = kind.endsWith( 'refraction' )
			? { ior: 1.45, thickness: kind === 'basic-refraction' ? 0 : 0.6, dispersion: 2, absorption: new Color( 0xaaccff ) } : null;
		const { scene, camera, dispose } = makeScene( shadows );
		const light = new PointLight( 0xffffff, 60, 0, 2 );
		light.position.copy( OUTSIDE_LIGHT );
		if ( shadows ) scene.add( light );
		// basic-oriented: the box turned (the group's probes then all take the transformed path, as the probe does).
		const boxMatrix = kind === 'basic-oriented' ? new Matrix4().makeRotationY( 0.35 ) : undefined;
		const probe = new LocalCubemap( { position: new Vector3( 0.5, 1.5, 0.3 ),
			box: new Box3( new Vector3( - 6, 0, - 3 ), new Vector3( 6, 4, 3 ) ), boxMatrix, resolution: 64 } ).capture( renderer, scene );
		if ( kind === 'standard-refraction' ) probe.distanceRoughness = 0.6;
		const render = ( source: LocalCubemap | LocalCubemapGroup, withShadows = shadows ) => {

			const standard = () => new MeshStandardMaterial( { metalness: refraction ? 0 : 1, roughness: 0.25 } );
			const lambert = () => new MeshLambertMaterial( { color: 0xcccccc, reflectivity: 0.3 } );
			const material = kind.startsWith( 'basic' ) ? new MeshBasicMaterial() : kind.startsWith( 'standard' ) ? standard() : lambert();
			applyLocalCubemap( material, source, withShadows ? { shadows: [ { light, softness: 0.8 } ] } : refraction ? { refraction } : {} );
			const meshes: Mesh[] = [ new Mesh( new SphereGeometry( 0.8, 48, 24 ), material ) ];
			meshes[ 0 ].position.set( - 0.5, 1.1, - 0.4 );
			if ( shadows ) {

				meshes.push( new Mesh( new PlaneGeometry( 12, 6 ), material ) );
				meshes[ 1 ].rotation.x = - Math.PI / 2;
				meshes[ 1 ].position.y = 0.01;

			}

			scene.add( ...meshes );
			renderer.render( scene, camera );
			const out = pixels();
			scene.remove( ...meshes );
			for ( const mesh of meshes ) mesh.geometry.dispose();
			material.dispose();
			return out;

		};

		const alone = render( probe );
		const group = new LocalCubemapGroup( [ probe ] );
		const grouped = render( group );
		const count = ( a: Uint8Array, b: Uint8Array ) => {

			let differing = 0, maxDifference = 0;
			for ( let i = 0; i < a.length; i ++ ) {

				const d = Math.abs( a[ i ] - b[ i ] );
				if ( d > 0 ) differing ++;
				maxDifference = Math.max( maxDifference, d );

			}

			return { differing, maxDifference };

		};

		const result: { differing: number; maxDifference: number; shadowed?: number } = count( alone, grouped );
		if ( shadows ) result.shadowed = count( alone, render( probe, false ) ).differing;
		group.dispose();
		dispose();
		return result;

	},

	/**
	 * Bound to probe A, drawn, unbound, drawn plain, bound to probe B: the image must be a fresh
	 * binding to B's (three goes back to the program compiled for A with the plain draw's uniform
	 * table). Also B against A, to show the two differ.
	 */
	rebindAfterUnboundDraw() {

		const { scene, camera, dispose } = makeScene();
		const a = probeAt( - 2 ).capture( renderer, scene );
		const b = new LocalCubemap( { position: new Vector3( 2, 1.5, 0 ), box: new Box3( new Vector3( - 6, 0, - 3 ), new Vector3( 6, 4, 3 ) ),
			resolution: 32 } ).capture( renderer, scene );
		const sphere = new Mesh( new SphereGeometry( 0.8, 48, 24 ), new MeshBasicMaterial() );
		sphere.position.set( - 0.5, 1.1, - 0.4 );
		scene.add( sphere );
		const draw = () => {

			renderer.render( scene, camera );
			return pixels();

		};

		applyLocalCubemap( sphere.material, a );
		const boundToA = draw();
		removeLocalCubemap( sphere.material );
		draw();
		applyLocalCubemap( sphere.material, b );
		const rebound = draw();
		const fresh = new MeshBasicMaterial();
		sphere.material = applyLocalCubemap( fresh, b );
		const freshB = draw();
		const count = ( x: Uint8Array, y: Uint8Array ) => x.reduce( ( n, v, i ) => n + ( v !== y[ i ] ? 1 : 0 ), 0 );
		const result = { reboundDiffering: count( rebound, freshB ), aDiffering: count( boundToA, freshB ) };
		scene.remove( sphere );
		sphere.geometry.dispose();
		fresh.dispose();
		a.dispose();
		b.dispose();
		dispose();
		return result;

	},

};

declare global {
	interface Window { groupLifecycle: typeof api }
}

window.groupLifecycle = api;
document.title = 'ready';
