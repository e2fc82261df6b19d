// Both entries' StereoReflector in the scenes' per-eye hook (src/core/xr/sceneHook.ts): a mirror is
// in the hook of the scene at the top of its tree and nowhere else, so a scene or tree it left keeps
// no callback or listener of it. The WebGPU entry is not on the three 0.170 leg (its three/webgpu
// reads `self` when imported, which Node lacks): imported dynamically for that reason.
import { describe, expect, it } from 'vitest';
import type { Group, Object3D, PerspectiveCamera, Scene } from 'three';

const three170 = process.env.THREE_VERSION === '170';

interface Mirror extends Object3D {
	geometry: unknown;
	material: unknown;
	dispose(): void;
}

interface Entry {
	Mirror: new () => Mirror;
	Scene: new () => Scene;
	Group: new () => Group;
	Camera: new () => PerspectiveCamera;
}

const entries: Array<[ string, () => Promise<Entry> ]> = [
	[ 'WebGL', async () => {

		const { StereoReflector } = await import( '../../src/index.js' );
		const three = await import( 'three' );
		return { Mirror: StereoReflector, Scene: three.Scene, Group: three.Group, Camera: three.PerspectiveCamera };

	} ],
];
if ( ! three170 ) {

	entries.push( [ 'WebGPU', async () => {

		const { StereoReflector } = await import( '../../src/webgpu/index.js' );
		const three = await import( 'three/webgpu' );
		return { Mirror: StereoReflector, Scene: three.Scene, Group: three.Group, Camera: three.PerspectiveCamera };

	} ] );

}

/** The `added` listeners an object holds, counted through its own add/removeEventListener. */
function addedListeners( object: Object3D ): Set<unknown> {

	const held = new Set<unknown>();
	const add = object.addEventListener.bind( object );
	const remove = object.removeEventListener.bind( object );
	object.addEventListener = ( ( type: string, listener: unknown ) => {

		if ( type === 'added' ) held.add( listener );
		add( type as never, listener as never );

	} ) as typeof object.addEventListener;
	object.removeEventListener = ( ( type: string, listener: unknown ) => {

		if ( type === 'added' ) held.delete( listener );
		remove( type as never, listener as never );

	} ) as typeof object.removeEventListener;
	return held;

}

/** A render of `scene` as far as its onBeforeRender goes (what the hook sees), without a GPU. */
function render( scene: Scene, camera: PerspectiveCamera ): void {

	const renderer = { info: { render: { frame: 0 } } };
	( scene.onBeforeRender as unknown as ( ...args: unknown[] ) => void ).call( scene, renderer, scene, camera, null );

}

describe.each( entries )( 'StereoReflector (%s) moved between scenes', ( _, load ) => {

	it( 'leaves the tree it waited in: a mirror moved out of a group in scene A into scene B leaves no listener on the group, no hook on A', async () => {

		const { Mirror, Scene, Group, Camera } = await load();
		const a = new Scene(), b = new Scene();
		const own = a.onBeforeRender;
		const group = new Group();
		const held = addedListeners( group );
		const mirror = new Mirror();
		mirror.visible = false; // no pass (no GPU here): only the hook's bookkeeping runs

		group.add( mirror );
		expect( held.size, 'waits for the group to join a scene' ).toBe( 1 );
		a.add( group );
		expect( a.onBeforeRender, 'in A\'s hook with its group' ).not.toBe( own );
		expect( held.size, 'in a scene: nothing to wait for' ).toBe( 0 );

		// Back to a tree that is no scene (the mirror gets no event: A's next render finds it gone), then straight into B.
		a.remove( group );
		render( a, new Camera() );
		expect( a.onBeforeRender, 'left A with its group' ).toBe( own );
		expect( held.size, 'waits for the group again' ).toBe( 1 );
		b.add( mirror );
		expect( held.size, 'the group holds no listener of the mirror' ).toBe( 0 );
		expect( a.onBeforeRender, 'A holds no callback of the mirror' ).toBe( own );
		expect( b.onBeforeRender, 'in B\'s hook' ).not.toBe( own );

		// The group joining a scene again does not bring the mirror back into that scene.
		a.add( group );
		expect( a.onBeforeRender ).toBe( own );
		mirror.dispose();
		expect( b.onBeforeRender, 'dispose leaves B' ).toBe( own );

	} );

	it( 'follows a group moved from A to B: A\'s next render finds the mirror gone, and A keeps nothing of it', async () => {

		const { Mirror, Scene, Group, Camera } = await load();
		const a = new Scene(), b = new Scene();
		const own = a.onBeforeRender;
		const group = new Group();
		const mirror = new Mirror();
		mirror.visible = false;
		group.add( mirror );
		a.add( group );

		// Moving the group sends the mirror no event.
		b.add( group );
		render( a, new Camera() );
		expect( a.onBeforeRender, 'left A' ).toBe( own );
		expect( b.onBeforeRender, 'joined B' ).not.toBe( own );
		mirror.dispose();
		expect( b.onBeforeRender ).toBe( own );

	} );

	it( 'follows a group moved from A to B when B draws it first: A keeps nothing of it, even if never rendered again', async () => {

		const { Mirror, Scene, Group, Camera } = await load();
		const a = new Scene(), b = new Scene();
		const own = a.onBeforeRender;
		const group = new Group();
		const mirror = new Mirror();
		group.add( mirror );
		a.add( group );
		b.add( group );

		// B's draw of the mirror, by a camera on a layer the mirror is not on (so no pass is needed).
		const camera = new Camera();
		camera.layers.set( 5 );
		const renderer = { info: { render: { frame: 0 } } };
		( mirror.onBeforeRender as ( ...args: unknown[] ) => void ).call( mirror, renderer, b, camera, mirror.geometry, mirror.material, null );
		expect( a.onBeforeRender, 'left A' ).toBe( own );
		expect( b.onBeforeRender, 'joined B' ).not.toBe( own );
		mirror.dispose();

	} );

	it( 'dispose stops waiting for the tree to join a scene', async () => {

		const { Mirror, Scene, Group } = await load();
		const group = new Group();
		const held = addedListeners( group );
		const mirror = new Mirror();
		group.add( mirror );
		expect( held.size ).toBe( 1 );
		mirror.dispose();
		expect( held.size, 'the group keeps no listener of a disposed mirror' ).toBe( 0 );
		const scene = new Scene();
		const own = scene.onBeforeRender;
		scene.add( group );
		expect( scene.onBeforeRender, 'a disposed mirror joins no scene with its tree' ).toBe( own );

	} );

} );
