// The shadow pages' lab: a room with one window, lit from outside, seen from straight above so
// each pixel is a known floor point, and the measurement every scenario makes: per-pixel
// visibility of the light, v = (shaded - lightOff) / (unshadowed - lightOff), which does not
// depend on the BRDF; the spec compares it with tests/oracle/shadowRoom.ts.
import {
	Box3, DoubleSide, FloatType, MeshBasicMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshPhysicalMaterial,
	MeshStandardMaterial, RGBAFormat, Vector3, WebGLRenderTarget, WebGLRenderer, type Light, type Material, type Mesh,
	type OrthographicCamera, type Scene,
} from 'three';
import { LocalCubemap } from 'three-local-cubemap';
import { buildShadowLabScene, visibilityOf } from '../shadowLabScene.js';
import type { ShadowRoom } from '../../../oracle/shadowRoom.js';

/** The layer of the dynamic objects a shadow map sees and the capture does not. */
export const DYNAMIC_LAYER = 1;

export const renderer = new WebGLRenderer( { antialias: false } );
renderer.setPixelRatio( 1 );
renderer.setSize( 64, 64 );
renderer.shadowMap.enabled = true;
document.body.appendChild( renderer.domElement );

export interface Lab {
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

export type FloorMaterial = MeshLambertMaterial | MeshPhongMaterial | MeshStandardMaterial | MeshPhysicalMaterial;
export type FloorType = 'lambert' | 'phong' | 'standard' | 'physical';

function floorMaterial( type: FloorType ): FloorMaterial {

	switch ( type ) {

		case 'lambert': return new MeshLambertMaterial( { color: 0xffffff } );
		case 'phong': return new MeshPhongMaterial( { color: 0xffffff, specular: 0x222222, shininess: 20 } );
		case 'standard': return new MeshStandardMaterial( { color: 0xffffff, roughness: 0.7, metalness: 0 } );
		case 'physical': return new MeshPhysicalMaterial( { color: 0xffffff, roughness: 0.7, metalness: 0, clearcoat: 0.5 } );

	}

}

/** The room (shadowLabScene.ts, shared with the WebGPU page), its probe and its render target. */
export function makeLab( room: ShadowRoom, floorType: FloorType = 'lambert' ): Lab {

	const wallMaterial = new MeshBasicMaterial( { color: 0x808080, side: DoubleSide } );
	const shadowed = floorMaterial( floorType );
	const plain = floorMaterial( floorType );
	const { scene, camera, floor, walls, geometries } = buildShadowLabScene( room, wallMaterial, shadowed );
	// Only the shadow camera's layers keep the walls out of the shadow map.
	for ( const wall of walls ) wall.castShadow = true;
	const disposables: Array<{ dispose(): void }> = [ wallMaterial, ...geometries, shadowed, plain ];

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
export function renderFloor( lab: Lab, material: Material ): Float32Array {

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
const visibility = visibilityOf;

/** Renders lit (no shadows), dark (light off) and shaded with `light`; returns the visibility. */
export function measure( lab: Lab, light: Light, shaded: () => Float32Array ): number[] {

	const intensity = light.intensity;
	const lit = renderFloor( lab, lab.plain );
	light.intensity = 0;
	const dark = renderFloor( lab, lab.plain );
	light.intensity = intensity;
	return visibility( shaded(), lit, dark );

}
