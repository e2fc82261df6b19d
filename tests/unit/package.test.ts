// npm pack produces a package that a separate project installs, imports and type-checks.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { THREE_PACKAGE, THREE_REVISION } from '../../three-versions.config.js';

const ROOT = resolve( import.meta.dirname, '../..' );
const work = mkdtempSync( join( tmpdir(), 'three-local-cubemap-pack-' ) );
const npm = ( args: string[], cwd: string ) => execFileSync( 'npm', args, { cwd, encoding: 'utf8', stdio: [ 'ignore', 'pipe', 'pipe' ] } );

afterAll( () => rmSync( work, { recursive: true, force: true } ) );

/**
 * Every bare module a built file pulls in, following its relative imports (shared chunks)
 * transitively: what a bundler would load for `import … from '<entry>'`.
 */
function bareImportsOf( entry: string ): Set<string> {

	const bare = new Set<string>();
	const seen = new Set<string>();
	const visit = ( file: string ) => {

		if ( seen.has( file ) ) return;
		seen.add( file );
		const text = readFileSync( file, 'utf8' );
		for ( const m of text.matchAll( /(?:\bfrom\s*|\bimport\s*\(?\s*)["']([^"']+)["']/g ) ) {

			const specifier = m[ 1 ];
			if ( specifier.startsWith( '.' ) ) visit( resolve( dirname( file ), specifier ) );
			else bare.add( specifier );

		}

	};

	visit( entry );
	return bare;

}

describe( 'the packed package', () => {

	let tarball = '';
	let files: string[] = [];

	it( 'packs dist, shaders, the README and the LICENSE, and nothing of the sources or tests', () => {

		npm( [ 'run', 'build' ], ROOT );
		const report = JSON.parse( npm( [ 'pack', '--json', '--ignore-scripts', '--pack-destination', work ],
			ROOT ) ) as Array<{ filename: string; files: Array<{ path: string }> }>;
		tarball = join( work, report[ 0 ].filename );
		files = report[ 0 ].files.map( ( f ) => f.path );
		const packed = [
			'package.json', 'README.md', 'LICENSE', 'dist/three-local-cubemap.js', 'dist/index.d.ts', 'dist/shaders.js',
			'dist/webgl/shaders/index.d.ts', 'shaders/localcubemap_pars_fragment.glsl',
		];
		for ( const expected of packed ) {

			expect( files ).toContain( expected );

		}

		expect( files.filter( ( f ) => /^(src|tests|examples|node_modules)\//.test( f ) ) ).toEqual( [] );
		for ( const expected of [ 'dist/webgpu.js', 'dist/webgpu/index.d.ts' ] ) expect( files ).toContain( expected );

	} );

	it( 'the main entry pulls in no three/webgpu or three/tsl code (the WebGPU entry does)', () => {

		const main = bareImportsOf( join( ROOT, 'dist/three-local-cubemap.js' ) );
		expect( [ ...main ] ).toEqual( [ 'three' ] );
		expect( [ ...bareImportsOf( join( ROOT, 'dist/shaders.js' ) ) ] ).toEqual( [] );
		const webgpu = bareImportsOf( join( ROOT, 'dist/webgpu.js' ) );
		expect( webgpu.has( 'three/webgpu' ) || webgpu.has( 'three/tsl' ) ).toBe( true );

		// The check itself can fail: a main bundle whose shared chunk imports three/webgpu.
		const fake = join( work, 'fake-dist' );
		mkdirSync( fake, { recursive: true } );
		writeFileSync( join( fake, 'main.js' ), 'import { a } from "./chunk-1.js";\nimport { Vector3 } from "three";\nexport { a, Vector3 };\n' );
		writeFileSync( join( fake, 'chunk-1.js' ), 'import { WebGPURenderer } from "three/webgpu";\nexport const a = WebGPURenderer;\n' );
		expect( [ ...bareImportsOf( join( fake, 'main.js' ) ) ].sort() ).toEqual( [ 'three', 'three/webgpu' ] );

	} );

	it( `installs into a fresh project with three r${THREE_REVISION} and its types, imports by name and type-checks (skipLibCheck false)`, () => {

		const app = join( work, 'app' );
		execFileSync( 'mkdir', [ '-p', app ] );
		writeFileSync( join( app, 'package.json' ), JSON.stringify( { name: 'consumer', private: true, type: 'module' } ) );
		// three and its types from this checkout, the release under test (THREE_VERSION): no registry needed.
		const types = THREE_PACKAGE === 'three' ? '@types/three' : `@types/${THREE_PACKAGE}`;
		npm( [ 'install', '--offline', '--no-audit', '--no-fund', tarball, join( ROOT, 'node_modules', THREE_PACKAGE ),
			join( ROOT, 'node_modules', types ) ], app );
		const installed = ( name: string ) => JSON.parse( readFileSync( join( app, 'node_modules', name, 'package.json' ),
			'utf8' ) ) as { version: string };
		expect( installed( 'three' ).version ).toBe( `0.${THREE_REVISION}.0` );
		expect( installed( '@types/three' ).version.startsWith( `0.${THREE_REVISION}.` ) ).toBe( true );
		expect( readdirSync( join( app, 'node_modules' ) ) ).toContain( 'three-local-cubemap' );

		const consumer = `
			import { Box3, MeshStandardMaterial, ShaderLib, Vector3 } from 'three';
			import { LocalCubemap, applyLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';
			import { localcubemap_pars_fragment } from 'three-local-cubemap/shaders';
			const probe = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box: new Box3( new Vector3( -2, 0, -2 ), new Vector3( 2, 3, 2 ) ),
				resolution: 16 } );
			const material = applyLocalCubemap( new MeshStandardMaterial(), probe );
			const shader = { vertexShader: ShaderLib.standard.vertexShader, fragmentShader: ShaderLib.standard.fragmentShader, uniforms: {} };
			material.onBeforeCompile( shader as never, {} as never );
			removeLocalCubemap( material );
			const ok: boolean = shader.fragmentShader.includes( 'localcubemap_pars_fragment' )
				&& localcubemap_pars_fragment.includes( 'struct LocalCubemap' );
			console.log( JSON.stringify( { ok } ) );
		`;
		writeFileSync( join( app, 'consumer.ts' ), consumer );
		writeFileSync( join( app, 'consumer.mjs' ), consumer.replace( / as never/g, '' ).replace( 'const ok: boolean', 'const ok' ) );

		const out = execFileSync( 'node', [ 'consumer.mjs' ], { cwd: app, encoding: 'utf8' } );
		expect( JSON.parse( out.trim() ) ).toEqual( { ok: true } );

		// The GLSL files are exported as they are: the same text as the shaders module's strings.
		writeFileSync( join( app, 'glsl.mjs' ), `
			import { readFileSync } from 'node:fs';
			import { localcubemap_pars_fragment } from 'three-local-cubemap/shaders';
			const file = readFileSync( new URL( import.meta.resolve( 'three-local-cubemap/shaders/localcubemap_pars_fragment.glsl' ) ), 'utf8' );
			console.log( JSON.stringify( { same: file === localcubemap_pars_fragment } ) );
		` );
		expect( JSON.parse( execFileSync( 'node', [ 'glsl.mjs' ], { cwd: app, encoding: 'utf8' } ).trim() ) ).toEqual( { same: true } );
		// The WebGPU entry (three r187 and later): imports by name, makes a probe and a node material binding, type-checks.
		const consumerFiles = [ 'consumer.ts' ];
		if ( Number( THREE_REVISION ) >= 187 ) {

			const webgpu = `
				import { Box3, Vector3 } from 'three';
				import { MeshStandardNodeMaterial, MeshBasicNodeMaterial } from 'three/webgpu';
				import { LocalCubemap, applyLocalCubemap, removeLocalCubemap, localCubemapCorrectDirection,
					WEBGPU_MIN_REVISION } from 'three-local-cubemap/webgpu';
				const probe = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box: new Box3( new Vector3( -2, 0, -2 ), new Vector3( 2, 3, 2 ) ),
					resolution: 16 } );
				const material = applyLocalCubemap( new MeshBasicNodeMaterial(), probe );
				const bound: boolean = material.envNode !== null;
				removeLocalCubemap( applyLocalCubemap( new MeshStandardNodeMaterial(), probe ) );
				const ok: boolean = bound && typeof localCubemapCorrectDirection === 'function' && WEBGPU_MIN_REVISION === 187;
				console.log( JSON.stringify( { ok } ) );
			`;
			writeFileSync( join( app, 'webgpu-consumer.ts' ), webgpu );
			writeFileSync( join( app, 'webgpu-consumer.mjs' ), webgpu.replace( /: boolean/g, '' ) );
			expect( JSON.parse( execFileSync( 'node', [ 'webgpu-consumer.mjs' ], { cwd: app, encoding: 'utf8' } ).trim() ) ).toEqual( { ok: true } );
			consumerFiles.push( 'webgpu-consumer.ts' );

		}

		writeFileSync( join( app, 'tsconfig.json' ), JSON.stringify( {
			compilerOptions: { target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext', strict: true, noEmit: true, skipLibCheck: false,
				types: [] },
			files: consumerFiles,
		} ) );
		const tsc = spawnSync( 'node', [ join( ROOT, 'node_modules/typescript/bin/tsc' ), '-p', 'tsconfig.json' ],
			{ cwd: app, encoding: 'utf8' } );
		expect( `${tsc.stdout}${tsc.stderr}`, 'tsc of the consumer, declarations included' ).toBe( '' );
		expect( tsc.status ).toBe( 0 );

	} );

} );
