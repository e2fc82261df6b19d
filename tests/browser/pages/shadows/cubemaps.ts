// What the shadow lookup reads from the cube: a CubeTexture made elsewhere (orientation), and the
// alpha a capture stores.
import {
	Box3, Color, CubeTexture, DataTexture, DirectionalLight, DoubleSide, FloatType, Mesh, MeshBasicMaterial,
	MeshLambertMaterial, OrthographicCamera, PerspectiveCamera, PlaneGeometry, RGBAFormat, Scene, ShaderMaterial,
	Vector3, WebGLRenderTarget, type Material,
} from 'three';
import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';
import { glErrors } from '../glErrors.js';
import { renderer } from './lab.js';
import type { Vec3 } from '../../../oracle/shadowRoom.js';

export const cubemapScenarios = {

	/**
	 * A probe on a CubeTexture made elsewhere (six 4×4 faces, alpha 0 on +x and +y images, 1 on
	 * the others): the alpha the shadow lookup reads toward ±x, ±y, ±z, and the colour three
	 * itself shows in each direction as a scene background (its convention for such textures).
	 */
	loadedCubeTexture() {

		const colours = [[ 255, 0, 0 ], [ 0, 255, 0 ], [ 0, 0, 255 ], [ 255, 255, 0 ], [ 0, 255, 255 ], [ 255, 0, 255 ]];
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

		const directions: Vec3[] = [[ 1, 0, 0 ], [ - 1, 0, 0 ], [ 0, 1, 0 ], [ 0, - 1, 0 ], [ 0, 0, 1 ], [ 0, 0, - 1 ]];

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
		const probe = new LocalCubemap( { position: new Vector3(), box: new Box3( new Vector3( - 1, - 1, - 1 ), new Vector3( 1, 1, 1 ) ),
			texture: cube } );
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

		const result = { shown, visibility, alphas: alphas.map( ( a ) => a / 255 ), errors: glErrors( renderer ) };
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

		const probe = new LocalCubemap( { position: new Vector3(), box: new Box3( new Vector3( - 5, - 5, - 5 ), new Vector3( 5, 5, 5 ) ),
			resolution: 64 } );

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
		const directions: Vec3[] = [[ 1, 0, 0 ], [ 0, 0, 1 ], [ 0, 0, - 1 ], [ 0, 1, 0 ], [ 0, - 1, 0 ], [ - 1, 0, 0 ], [ - 1, 0, 0 ]];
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
		return { ...result, errors: glErrors( renderer ) };

	},

};
