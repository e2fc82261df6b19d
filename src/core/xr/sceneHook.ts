// Which scene's per-eye hook a mirror is in: the scene at the top of its tree. Followed by events
// (the mirror's own `added` and `removed`, and the `added` of the top of its tree while that is no
// scene) rather than by a walk to the root every frame. A tree above the mirror that moves to
// another scene sends the mirror no event: the new scene's first draw of the mirror, or the old
// scene's next render (which finds it gone), moves it over.
import type { Object3D, Scene } from 'three';

/** Joins a scene's hook for the object; returns what leaves it (onEyeCameras with the object's callback). */
export type JoinHook = ( scene: Scene ) => () => void;

export class SceneHookJoin {

	private readonly object: Object3D;
	private readonly join: JoinHook;
	private hookedScene: Scene | null = null;
	private leaveScene: ( () => void ) | null = null;
	/** The top of the object's tree while that is not a scene: its `added` event says when it joins one. */
	private watchedRoot: Object3D | null = null;
	private readonly follow = () => this.update();

	constructor( object: Object3D, join: JoinHook ) {

		this.object = object;
		this.join = join;
		object.addEventListener( 'added', this.follow );
		object.addEventListener( 'removed', this.follow );

	}

	/** The scene whose hook the object is in, or null. */
	get scene(): Scene | null {

		return this.hookedScene;

	}

	/** Joins the hook of the scene at the top of the object's tree, or leaves any and waits for the tree to join one. */
	update(): void {

		let root: Object3D = this.object;
		while ( root.parent !== null ) root = root.parent;
		const inScene = ( root as Scene ).isScene === true;
		// The object's own `added` covers an object with no parent.
		this.watch( inScene || root === this.object ? null : root );
		if ( ! inScene ) this.leave();
		else if ( root !== this.hookedScene ) this.hookOnto( root as Scene );

	}

	/** Joins `scene`'s hook, leaving any other: the object is in that scene (drawn there), no tree to watch. */
	hookOnto( scene: Scene ): void {

		this.watch( null );
		this.leaveScene?.();
		this.hookedScene = scene;
		this.leaveScene = this.join( scene );

	}

	/**
	 * From the object's onBeforeRender: drawn in a scene whose hook it is not in (its tree moved there,
	 * which sends the object no event), it joins that scene's hook for the next frames.
	 */
	drawnIn( scene: Object3D ): void {

		if ( ( scene as Scene ).isScene === true && scene !== this.hookedScene ) this.hookOnto( scene as Scene );

	}

	/**
	 * Whether the object and its ancestors up to `scene` are visible, from the hook of `scene`. When
	 * the object is no longer in `scene` (a tree above it moved), follows it to where it is now: false.
	 */
	shownIn( scene: Scene ): boolean {

		let visible = true;
		for ( let object: Object3D | null = this.object; object !== null; object = object.parent ) {

			visible &&= object.visible;
			if ( object === scene ) return visible;

		}

		this.update();
		return false;

	}

	/** Leaves the hook and stops watching the tree: no scene or tree keeps a released object alive. */
	release(): void {

		this.leave();
		this.watch( null );

	}

	private leave(): void {

		this.leaveScene?.();
		this.leaveScene = null;
		this.hookedScene = null;

	}

	private watch( root: Object3D | null ): void {

		if ( root === this.watchedRoot ) return;
		this.watchedRoot?.removeEventListener( 'added', this.follow );
		this.watchedRoot = root;
		root?.addEventListener( 'added', this.follow );

	}

}
