// captureAsync()'s schedule, on a probe base whose front-end bakes nothing but a log: the steps a
// task apart with progress in order, capture() running the same steps at once, the refusals, and
// abort or dispose between two steps.
import { Box3, CubeTexture, Scene, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { LocalCubemapBase, type ProbeRenderTarget, type ProbeRenderTargets } from '../../src/core/probe/LocalCubemapBase.js';
import type { BakeSteps } from '../../src/core/probe/bakeSteps.js';

class FakeTarget implements ProbeRenderTarget {

	readonly texture = new CubeTexture();
	constructor( readonly width: number ) {}
	dispose(): void {}

}

const TARGETS: ProbeRenderTargets<FakeTarget> = {
	name: 'FakeTarget', described: 'FakeTarget', is: ( value ): value is FakeTarget => value instanceof FakeTarget,
	foreign: () => null, create: ( resolution ) => new FakeTarget( resolution ),
};

class LoggingProbe extends LocalCubemapBase<FakeTarget, 'renderer'> {

	readonly log: string[] = [];
	protected readonly distanceRoughnessValue = { value: 0 };

	constructor() {

		super( 'LoggingProbe', { position: new Vector3(), box: new Box3( new Vector3( - 1, - 1, - 1 ), new Vector3( 1, 1, 1 ) ), resolution: 16 }, TARGETS );

	}

	protected assertCaptureRenderer(): void {}
	protected prefiltered(): null {

		return null;

	}

	protected release(): void {}

	protected bakeSteps( _renderer: 'renderer', _scene: unknown, _layers: unknown, _target: FakeTarget, progressive: boolean ): BakeSteps {

		const step = ( name: string ) => ( { name, run: () => {

			this.log.push( name );

		} } );
		const steps = [ step( 'colour' ), step( 'prefilter' ) ];
		if ( progressive ) steps.unshift( { name: 'compile', run: async () => {

			this.log.push( 'compile' );

		} } );
		return { steps, abort: () => this.log.push( 'abort' ) };

	}

}

const scene = new Scene();

describe( 'captureAsync', () => {

	it( 'runs the steps a task apart, reporting each in order; capture() runs them at once', async () => {

		const probe = new LoggingProbe();
		const progress: string[] = [];
		let turns = 0;
		const interval = setInterval( () => turns ++, 0 );
		await probe.captureAsync( 'renderer', scene, { bounces: 2, onProgress: ( f, step ) => progress.push( `${step} ${f.toFixed( 3 )}` ) } );
		clearInterval( interval );
		expect( progress ).toEqual( [ 'compile 0.167', 'colour 0.333', 'prefilter 0.500', 'compile 0.667', 'colour 0.833', 'prefilter 1.000' ] );
		expect( turns ).toBeGreaterThan( 0 );
		probe.log.length = 0;
		probe.capture( 'renderer', scene );
		expect( probe.log ).toEqual( [ 'colour', 'prefilter' ] );

	} );

	it( 'refuses bad options, and capture() or captureAsync() while one runs, before touching anything', async () => {

		const probe = new LoggingProbe();
		await expect( probe.captureAsync( 'renderer', scene, { onProgress: 3 as never } ) ).rejects.toThrow(
			'three-local-cubemap: LoggingProbe: captureAsync(): onProgress must be a function ( fraction, step ) => void, got number 3' );
		await expect( probe.captureAsync( 'renderer', scene, { signal: 'stop' as never } ) ).rejects.toThrow(
			'captureAsync(): signal must be an AbortSignal, got the string \'stop\'' );
		await expect( probe.captureAsync( 'renderer', scene, { layer: 1 } as never ) ).rejects.toThrow( 'layer' );
		expect( probe.log ).toEqual( [] );

		const running = probe.captureAsync( 'renderer', scene );
		expect( () => probe.capture( 'renderer', scene ) ).toThrow( 'capture(): a captureAsync() of this probe is still running; await it (or abort its signal) first' );
		await expect( probe.captureAsync( 'renderer', scene ) ).rejects.toThrow( 'captureAsync(): a captureAsync() of this probe is still running' );
		await running;
		expect( probe.log ).toEqual( [ 'compile', 'colour', 'prefilter' ] );

	} );

	it( 'stops between two steps when its signal aborts or the probe is disposed, and aborts the bake', async () => {

		const aborted = new LoggingProbe();
		const controller = new AbortController();
		await expect( aborted.captureAsync( 'renderer', scene, { signal: controller.signal, onProgress: () => controller.abort() } ) )
			.rejects.toMatchObject( { name: 'AbortError' } );
		expect( aborted.log ).toEqual( [ 'compile', 'abort' ] );

		const disposed = new LoggingProbe();
		await expect( disposed.captureAsync( 'renderer', scene, { onProgress: () => disposed.dispose() } ) )
			.rejects.toThrow( 'LoggingProbe: captureAsync(): the probe was disposed during the capture' );
		expect( disposed.log ).toEqual( [ 'compile', 'abort' ] );
		// A new capture may start once the stopped one has ended.
		await aborted.captureAsync( 'renderer', scene );

	} );

} );
