// The README's quick start (three.js, then WebGLRenderer) and the React guide's (the components)
// on one page at the same size and camera, each as written: their frames compared, then the React
// probe's C moved (a negative control the same comparison must reject).
import { captures, compareFrames, pixelsOf, rendererOf, waitFrames, type FrameDifference } from './reactPixels.js';

declare global {
	interface Window {
		reactQuickStart: Promise<{ same: FrameDifference; moved: FrameDifference; size: [ number, number ]; captures: number; errors: string[] }>;
	}
}

const errors: string[] = [];
addEventListener( 'error', ( event ) => errors.push( String( event.message ) ) );
addEventListener( 'unhandledrejection', ( event ) => errors.push( String( event.reason?.stack ?? event.reason ) ) );

async function run() {

	await import( `../../snippets/${'quick-start'}.ts` ); // as snippet.ts loads them (a path tsc leaves alone)
	const vanillaCanvas = await waitFrames( () => document.querySelector( 'body > canvas' ) as HTMLCanvasElement | null, 3 );
	const vanilla = pixelsOf( vanillaCanvas );
	// The vanilla page is done: stop its loop and take its canvas out, so the React one lays out alone.
	rendererOf( vanillaCanvas )!.setAnimationLoop( null );
	vanillaCanvas.remove();

	await import( `../../snippets/${'react-quick-start'}.tsx` );
	const reactCanvas = await waitFrames( () => document.querySelector( 'div canvas' ) as HTMLCanvasElement | null, 4 );
	const same = compareFrames( vanilla, pixelsOf( reactCanvas ) );

	// Control: the React probe's C 1 m to the −x side (the cubemap as baked, the correction from elsewhere).
	const reactProbe = captures.find( ( c ) => c.renderer === rendererOf( reactCanvas ) )!.probe;
	reactProbe.position.x -= 1;
	reactProbe.update();
	await waitFrames( () => reactCanvas, 2 );
	const moved = compareFrames( vanilla, pixelsOf( reactCanvas ) );
	return { same, moved, size: [ reactCanvas.width, reactCanvas.height ] as [ number, number ], captures: captures.length, errors };

}

window.reactQuickStart = run();
