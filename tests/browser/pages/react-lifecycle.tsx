// The React entry's lifecycle on one <Canvas>: a scene of every component mounted, changed and
// unmounted again and again (renderer.info must come back to its start; ?strict under
// StrictMode), and a probe's position prop moved (no new program; the image moves and comes back).
// Two copies of the cycled scenes stay mounted meanwhile (?anchors), so that three keeps their
// programs: the cycles then measure what the components leave behind, not SwiftShader's compiles.
import { StrictMode, useState, type ReactNode } from 'react';
import { createRoot } from 'react-dom/client';
import { Canvas } from '@react-three/fiber';
import { BackSide, type WebGLRenderer } from 'three';
import { LocalCubemap as Probe, type LocalCubemapMaterialOptions } from 'three-local-cubemap';
import { LocalCubemap, LocalCubemapGroup, LocalCubemapHelper, StereoReflector, useLocalCubemapMaterial } from 'three-local-cubemap/react';
import { captures, frameHash, pixelsOf, waitFrames } from './reactPixels.js';

interface Case {
	/** C of the first probe. */
	position: [ number, number, number ];
	/** A change makes new probes (not cycled: each new probe's bake compiles its PMREM programs again, seconds on SwiftShader). */
	resolution: number;
	ball: LocalCubemapMaterialOptions;
	/** Every component, or the room, its probe and the ball only. */
	full: boolean;
}

interface Counts { programs: number; textures: number; geometries: number }

const A: Case = { position: [ 0.5, 1.4, 0.3 ], resolution: 16, ball: { reflections: true }, full: true };
const B: Case = { ...A, position: [ - 1, 1.2, 0.5 ], ball: { reflections: true, refraction: { ior: 1.5 } } };

declare global {
	interface Window {
		reactLifecycle: {
			cycles( count: number ): Promise<{ start: Counts; end: Counts; captures: number; disposals: number; errors: string[] }>;
			movePosition(): Promise<{ programs: number[]; hashes: string[]; captures: number; errors: string[] }>;
		};
	}
}

const errors: string[] = [];
addEventListener( 'error', ( event ) => errors.push( String( event.message ) ) );
addEventListener( 'unhandledrejection', ( event ) => errors.push( String( event.reason?.stack ?? event.reason ) ) );

let disposals = 0;
const dispose = Probe.prototype.dispose;
Probe.prototype.dispose = function ( this: Probe ) {

	disposals ++;
	dispose.call( this );

};

const WALLS = [ 0xcc3333, 0x33cc33, 0xeeeeee, 0x777777, 0x3366ee, 0xeecc33 ];
const BOX: [ [ number, number, number ], [ number, number, number ] ] = [[ - 5, 0, - 4 ], [ 5, 4, 4 ]];

function Room( { x = 0 }: { x?: number } ): ReactNode {

	return (
		<mesh position={[ x, 2, 0 ]}>
			<boxGeometry args={[ 10, 4, 8 ]} />
			{WALLS.map( ( color, i ) => <meshLambertMaterial key={i} attach={`material-${i}`} color={color} side={BackSide} /> )}
		</mesh>
	);

}

function Ball( { options, x = 0 }: { options: LocalCubemapMaterialOptions; x?: number } ): ReactNode {

	const bind = useLocalCubemapMaterial( options );
	return (
		<mesh position={[ x, 1.4, 0 ]}>
			<sphereGeometry args={[ 0.8, 16, 8 ]} />
			<meshStandardMaterial ref={bind} metalness={1} roughness={0} />
		</mesh>
	);

}

function Subject( { position, resolution, ball, full }: Case ): ReactNode {

	const room = (
		<LocalCubemap position={position} box={BOX} resolution={resolution}>
			<Room />
			<ambientLight intensity={0.6} />
			<pointLight position={[ 0, 3.5, 0 ]} intensity={30} />
			<Ball options={ball} />
			{full && <LocalCubemapHelper />}
			{full && <StereoReflector combined textureWidth={16} textureHeight={16} position={[ 0, 0.01, 0 ]} rotation={[ - Math.PI / 2, 0, 0 ]} />}
		</LocalCubemap>
	);
	if ( ! full ) return room;
	return (
		<LocalCubemapGroup>
			{room}
			<LocalCubemap position={[ 10.5, 1.4, 0 ]} box={[[ 5, 0, - 4 ], [ 15, 4, 4 ]]} resolution={resolution}>
				<Room x={10} />
			</LocalCubemap>
			<Ball options={{ reflections: true }} x={2} />
		</LocalCubemapGroup>
	);

}

let show: ( next: Case | null ) => void = () => {};

let renderer: WebGLRenderer | null = null;

function App(): ReactNode {

	const [ shown, setShown ] = useState<Case | null>( null );
	show = setShown;
	const anchors = new URLSearchParams( location.search ).has( 'anchors' );
	return (
		<Canvas flat dpr={1} camera={{ fov: 50, near: 0.1, far: 100, position: [ 0, 1.4, 3.5 ] }}
			onCreated={( state ) => {

				state.camera.lookAt( 0, 1.4, 0 );
				renderer = state.gl;

			}}>
			{anchors && <Subject {...A} />}
			{anchors && <Subject {...B} />}
			{shown && <Subject {...shown} />}
		</Canvas>
	);

}

const strict = new URLSearchParams( location.search ).has( 'strict' );
createRoot( document.getElementById( 'root' )! ).render( strict ? <StrictMode><App /></StrictMode> : <App /> );

const canvas = () => document.querySelector( 'canvas' );
const frames = ( count: number ) => waitFrames( canvas, count );
const counts = (): Counts => ( {
	programs: renderer!.info.programs!.length, textures: renderer!.info.memory.textures, geometries: renderer!.info.memory.geometries,
} );
/** Until `count` bakes were made in all (a bake more than asked for is counted all the same), or `patience` frames. */
async function bakes( count: number, patience = 60 ): Promise<void> {

	for ( let i = 0; i < patience && captures.length < count; i ++ ) await frames( 1 );

}

/** Until renderer.info is back to `start` (R3F disposes what it made at the scheduler's idle time), or `patience` frames. */
async function settle( start: Counts, patience = 30 ): Promise<void> {

	for ( let i = 0; i < patience && JSON.stringify( counts() ) !== JSON.stringify( start ); i ++ ) await frames( 1 );

}

window.reactLifecycle = {
	async cycles( count ) {

		await frames( 1 );
		const start = counts();
		const [ capturesBefore, disposalsBefore ] = [ captures.length, disposals ];
		for ( let i = 0; i < count; i ++ ) {

			const before = captures.length;
			show( A );
			await bakes( before + 2 ); // React commits when its scheduler runs: a frame or a few later
			show( B ); // C moved (a bake), the ball refracting too (a rebinding)
			await bakes( before + 3 );
			await frames( 1 );
			show( null );
			await settle( start );

		}

		return { start, end: counts(), captures: captures.length - capturesBefore, disposals: disposals - disposalsBefore, errors };

	},
	async movePosition() {

		const simple = { ...A, full: false };
		show( simple );
		await frames( 4 );
		const capturesBefore = captures.length;
		const programs = [ counts().programs ];
		const hashes = [ frameHash( pixelsOf( canvas()! ) ) ];
		for ( const position of [[ - 1.5, 1.4, 0.3 ], A.position ] as Array<Case[ 'position' ]> ) {

			show( { ...simple, position } );
			await frames( 3 );
			programs.push( counts().programs );
			hashes.push( frameHash( pixelsOf( canvas()! ) ) );

		}

		show( null );
		await frames( 2 );
		return { programs, hashes, captures: captures.length - capturesBefore, errors };

	},
};
