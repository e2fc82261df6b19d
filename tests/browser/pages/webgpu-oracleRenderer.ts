// The WebGPURenderer (WebGL2 backend) of the WebGPU oracle pages: linear output, no tone mapping,
// pixel ratio 1, as createOracleRenderer() (checkerRoomWalls.ts) makes the WebGL one.
import { LinearSRGBColorSpace, NoToneMapping } from 'three';
import { WebGPURenderer } from 'three/webgpu';

export function createNodeOracleRenderer( width: number, height: number ): WebGPURenderer {

	const renderer = new WebGPURenderer( { forceWebGL: true, antialias: false } );
	renderer.setPixelRatio( 1 );
	renderer.setSize( width, height );
	renderer.outputColorSpace = LinearSRGBColorSpace;
	renderer.toneMapping = NoToneMapping;
	document.body.appendChild( renderer.domElement );
	return renderer;

}
