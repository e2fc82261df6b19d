// The loading screen every example shows while it starts: what is happening (downloading the
// probe files, capturing, building the PMREM, compiling) and how far along, then the scene. It is
// painted before the heavy work: step() waits for the browser to draw it. And how the probes come:
// from their baked files (the default) or captured live (?capture, or the button).
import type { Camera, Material, Mesh, Object3D, Scene, WebGLRenderer } from 'three';

/** ?capture: the probes are captured live in the page instead of loaded from their baked files. */
export const captureLive = new URLSearchParams( location.search ).has( 'capture' );

const STYLE = `
	/* Above the panel (lil-gui's z-index is 1001): its controls do nothing until the scene is there. */
	.loading { position: fixed; inset: 0; display: flex; align-items: center; justify-content: center; background: #0b0d10; z-index: 2000; }
	.loading .box { width: min( 26rem, 80vw ); font: 14px/1.5 system-ui, sans-serif; color: #dde; }
	.loading .title { font-weight: 600; margin-bottom: .4rem; }
	.loading .bar { height: 6px; margin: .6rem 0 .3rem; background: #223; border-radius: 3px; overflow: hidden; }
	.loading .bar > div { height: 100%; width: 0; background: #8cf; transition: width .15s; }
	.loading .detail { color: #99a; font-size: 12px; min-height: 1.5em; }
	.mode { position: fixed; right: 8px; bottom: 8px; padding: 4px 8px; background: rgba(0,0,0,.55); border-radius: 4px; font-size: 12px; }
	.mode a { color: #9cf; }
`;

export class LoadingScreen {

	private readonly root: HTMLElement;
	private readonly label: HTMLElement;
	private readonly bar: HTMLElement;
	private readonly detail: HTMLElement;

	constructor( title: string ) {

		const style = document.createElement( 'style' );
		style.textContent = STYLE;
		document.head.appendChild( style );
		this.root = document.createElement( 'div' );
		this.root.className = 'loading';
		this.root.innerHTML = '<div class="box"><div class="title"></div><div class="label"></div><div class="bar"><div></div></div><div class="detail"></div></div>';
		( this.root.querySelector( '.title' ) as HTMLElement ).textContent = title;
		this.label = this.root.querySelector( '.label' ) as HTMLElement;
		this.bar = this.root.querySelector( '.bar > div' ) as HTMLElement;
		this.detail = this.root.querySelector( '.detail' ) as HTMLElement;
		document.body.appendChild( this.root );

	}

	/** Says what is happening and how far along (done of total), without waiting. */
	set( label: string, done: number, total: number, detail = '' ): void {

		this.label.textContent = label;
		this.bar.style.width = `${( 100 * Math.min( 1, done / Math.max( total, 1 ) ) ).toFixed( 1 )}%`;
		this.detail.textContent = detail;

	}

	/** set(), then waits until the browser has painted it: call before a step that blocks. */
	async step( label: string, done: number, total: number, detail = '' ): Promise<void> {

		this.set( label, done, total, detail );
		await painted();

	}

	/** The scene is on screen: the loading screen goes. */
	finish(): void {

		this.root.remove();

	}

}

/** Resolves after the next frame has been painted (two animation frames: the second starts after it). */
export function painted(): Promise<void> {

	return new Promise( ( resolve ) => requestAnimationFrame( () => requestAnimationFrame( () => resolve() ) ) );

}

let current: LoadingScreen | null = null;

/** The page's loading screen, made on first call and shown at once. */
export function loadingScreen( title = 'Loading' ): LoadingScreen {

	return current ??= new LoadingScreen( title );

}

/** Removes the loading screen, if there is one (the harness calls it after the first frame). */
export function finishLoading(): void {

	current?.finish();
	current = null;

}

/** A corner link to the other way of getting the probes: live capture or the baked files. */
export function addModeSwitch(): void {

	const url = new URL( location.href );
	if ( captureLive ) url.searchParams.delete( 'capture' );
	else url.searchParams.set( 'capture', '' );
	const mode = document.createElement( 'div' );
	mode.className = 'mode';
	mode.innerHTML = captureLive
		? 'Probes captured live in this page · <a>load the baked files</a>'
		: 'Probes loaded from their baked files · <a>capture them live</a>';
	( mode.querySelector( 'a' ) as HTMLAnchorElement ).href = url.href.replace( /capture=(&|$)/, 'capture$1' );
	document.body.appendChild( mode );

}

/** What readyToDraw() compiles ahead of the first frame (WebGL examples). */
export interface FirstFrame { renderer: WebGLRenderer; scene: Scene; camera: Camera }

/**
 * The last step before the loop starts. Given the scene, its programs are compiled a material per
 * task first, so no single task holds the page for all of them (a CPU rasterizer compiles each in
 * hundreds of milliseconds); the first frame then finds them made.
 */
export async function readyToDraw( first?: FirstFrame ): Promise<void> {

	const screen = loadingScreen();
	const owners = first ? materialOwners( first.scene ) : [];
	for ( const [ i, object ] of owners.entries() ) {

		screen.set( 'Compiling the shaders', i, owners.length, `${i} of ${owners.length} materials` );
		await new Promise( ( resolve ) => setTimeout( resolve, 0 ) );
		first!.renderer.compile( object, first!.camera, first!.scene );

	}

	await screen.step( 'Drawing the first frame', 1, 1 );

}

/** One object per distinct material of the scene (the first that has it), leaves only: compile() takes children too. */
function materialOwners( scene: Object3D ): Object3D[] {

	const seen = new Set<Material>();
	const owners: Object3D[] = [];
	scene.traverse( ( object ) => {

		const material = ( object as Mesh ).material as Material | Material[] | undefined;
		if ( ! material || object.children.length > 0 ) return;
		const materials = Array.isArray( material ) ? material : [ material ];
		if ( materials.every( ( m ) => seen.has( m ) ) ) return;
		materials.forEach( ( m ) => seen.add( m ) );
		owners.push( object );

	} );
	return owners;

}
