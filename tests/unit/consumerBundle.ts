// What a consumer's bundle carries of the package: tiny apps importing the installed package, each
// bundled (minified, three external, dynamic imports split off) by esbuild, as size-limit does.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';

const PROBE = `
	const box = new Box3( new Vector3( - 2, 0, - 2 ), new Vector3( 2, 3, 2 ) );
	const probe = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box, resolution: 128 } );
	probe.capture( renderer, scene );`;

/** The README's quick start: a probe, captured, bound to a material (the line every other app adds to). */
const QUICK_START = `
	import { Box3, MeshStandardMaterial, PointLight, Scene, Vector3, WebGLRenderer } from 'three';
	import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';
	const renderer = new WebGLRenderer();
	const scene = new Scene();
	${PROBE}
	const material = applyLocalCubemap( new MeshStandardMaterial(), probe );`;

/** three alone, the same objects without the package: what the quick start adds is measured against it. */
const WITHOUT = `
	import { Box3, MeshStandardMaterial, PointLight, Scene, Vector3, WebGLRenderer } from 'three';
	const renderer = new WebGLRenderer();
	const scene = new Scene();
	const material = new MeshStandardMaterial();
	export { renderer, scene, material, Box3, Vector3, PointLight };`;

/** The WebGPU entry's quick start (what 'WebGPU group' adds to is measured against it). */
const WEBGPU_QUICK_START = `
	import { Box3, Vector3 } from 'three';
	import { MeshStandardNodeMaterial, Scene, WebGPURenderer } from 'three/webgpu';
	import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap/webgpu';
	const renderer = new WebGPURenderer();
	const scene = new Scene();
	${PROBE}
	const material = applyLocalCubemap( new MeshStandardNodeMaterial(), probe );`;

export interface ConsumerApp {
	name: string;
	/**
	 * The app's source; `quick start` is measured against `three only`, `WebGPU group` against
	 * `WebGPU entry` (alone), every other app against the quick start.
	 */
	source: string;
}

export const CONSUMER_APPS: ConsumerApp[] = [
	{ name: 'three only', source: WITHOUT },
	{ name: 'quick start', source: `${QUICK_START}\n\texport { material };` },
	{ name: 'group', source: `${QUICK_START}
		import { LocalCubemapGroup } from 'three-local-cubemap';
		const group = new LocalCubemapGroup( [ probe ] );
		export const grouped = applyLocalCubemap( new MeshStandardMaterial(), group );` },
	{ name: 'shadows', source: `${QUICK_START}
		export const shadowed = applyLocalCubemap( new MeshStandardMaterial(), probe, { shadows: [ { light: new PointLight() } ] } );` },
	{ name: 'refraction', source: `${QUICK_START}
		export const glass = applyLocalCubemap( new MeshStandardMaterial(), probe, { refraction: { ior: 1.5 } } );` },
	{ name: 'StereoReflector', source: `${QUICK_START}
		import { StereoReflector } from 'three-local-cubemap';
		export const mirror = new StereoReflector( undefined, { probe } );` },
	{ name: 'toFiles/load', source: `${QUICK_START}
		export const files = probe.toFiles( renderer );
		export const loaded = LocalCubemap.load( 'probe.json', { renderer } );` },
	{ name: 'WebGPU entry', source: `${WEBGPU_QUICK_START}
	export { material };` },
	{ name: 'WebGPU group', source: `${WEBGPU_QUICK_START}
		import { LocalCubemapGroup } from 'three-local-cubemap/webgpu';
		const group = new LocalCubemapGroup( [ probe ] );
		export const grouped = applyLocalCubemap( new MeshStandardNodeMaterial(), group );` },
	{ name: 'React entry', source: `
		import { jsx, jsxs } from 'react/jsx-runtime';
		import { LocalCubemap, useLocalCubemapMaterial } from 'three-local-cubemap/react';
		function Ball() {

			const bind = useLocalCubemapMaterial();
			return jsx( 'mesh', { children: jsx( 'meshStandardMaterial', { ref: bind, metalness: 1, roughness: 0 } ) } );

		}
		export const Room = () => jsxs( LocalCubemap, { position: [ 0, 1, 0 ], box: [ [ - 2, 0, - 2 ], [ 2, 3, 2 ] ], children: [ jsx( Ball, {} ) ] } );` },
];

/** What a consumer installs beside the package (its peers): not part of what the package adds. */
const PEERS = [ 'three', 'three/*', 'react', 'react/*', 'react-dom', 'react-dom/*', '@react-three/*' ];

export interface BundleSize {
	/** The entry chunk, minified: what the page loads up front. */
	minified: number;
	gzip: number;
	/** Chunks split off at dynamic imports (loaded when a call needs them), minified. */
	lazyMinified: number;
	lazyGzip: number;
	/** The up-front and the lazy code, to look for a capability's markers. */
	text: string;
	lazyText: string;
}

/** Bundles `app` in `project` (whose node_modules has the package installed) and measures it. */
export async function bundleApp( project: string, app: ConsumerApp ): Promise<BundleSize> {

	const dir = join( project, 'apps', app.name.replace( /\W+/g, '-' ) );
	mkdirSync( dir, { recursive: true } );
	writeFileSync( join( dir, 'main.js' ), app.source );
	const result = await build( {
		entryPoints: [ join( dir, 'main.js' ) ], bundle: true, minify: true, format: 'esm', splitting: true, metafile: true,
		outdir: join( dir, 'out' ), write: false, external: PEERS, logLevel: 'silent', absWorkingDir: project,
	} );
	// Up front: the entry chunk and what it imports statically (shared chunks), transitively.
	const outputs = result.metafile.outputs;
	const entry = Object.keys( outputs ).find( ( path ) => outputs[ path ].entryPoint !== undefined )!;
	const eager = new Set<string>();
	const visit = ( path: string ) => {

		if ( eager.has( path ) ) return;
		eager.add( path );
		for ( const imported of outputs[ path ].imports ) {

			if ( imported.kind === 'import-statement' && ! imported.external ) visit( imported.path );

		}

	};

	visit( entry );
	const size: BundleSize = { minified: 0, gzip: 0, lazyMinified: 0, lazyGzip: 0, text: '', lazyText: '' };
	for ( const file of result.outputFiles ) {

		const upFront = eager.has( relative( project, file.path ) );
		size[ upFront ? 'minified' : 'lazyMinified' ] += file.contents.length;
		size[ upFront ? 'gzip' : 'lazyGzip' ] += gzipSync( file.contents, { level: 9 } ).length;
		size[ upFront ? 'text' : 'lazyText' ] += file.text;

	}

	return size;

}

/** A string of the group slots' code (both entries): up front only in an app that binds a group. */
export const GROUP_SLOTS_MARKER = 'more than its maxProbesPerMaterial';
/** A string of the probe file parser: only in the chunk a load imports. */
export const PARSER_MARKER = 'must be three finite numbers';

/**
 * For each app using a capability of the main entry, a string of that capability's code (GLSL or
 * script) that the quick start must not carry: the group blend's GLSL, StereoReflector's.
 */
export const CAPABILITY_MARKERS: Array<[ app: string, marker: string ]> = [
	[ 'group', 'localCubemapGroupRadiance' ],
	[ 'group', GROUP_SLOTS_MARKER ],
	[ 'StereoReflector', 'reflectorPlanar' ],
];

/** What each app measured, and what it adds to the app it builds on (see ConsumerApp.source), one line each. */
export function bundleTable( sizes: Record<string, BundleSize> ): string[] {

	const baseOf = ( name: string ) => {

		if ( name === 'quick start' ) return sizes[ 'three only' ];
		if ( name === 'WebGPU group' ) return sizes[ 'WebGPU entry' ];
		return name === 'three only' || name === 'WebGPU entry' ? null : sizes[ 'quick start' ];

	};

	return Object.entries( sizes ).map( ( [ name, size ] ) => {

		const base = baseOf( name );
		const adds = base ? `+${size.minified - base.minified} B min, +${size.gzip - base.gzip} B gzip` : 'alone';
		return `${name.padEnd( 16 )} ${size.minified} B min, ${size.gzip} B gzip up front (${adds}); lazy ${size.lazyMinified} B min, ${size.lazyGzip} B gzip`;

	} );

}
