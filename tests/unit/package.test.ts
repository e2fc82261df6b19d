// npm pack produces a package that a separate project installs, imports and type-checks.
import { execFileSync, spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { build as viteBuild } from 'vite';
import { afterAll, describe, expect, it } from 'vitest';
import { THREE_PACKAGE, THREE_REVISION } from '../../three-versions.config.js';
import { compactGLSL } from '../../scripts/compactGLSL.mjs';
import { CAPABILITY_MARKERS, CONSUMER_APPS, GROUP_SLOTS_MARKER, PARSER_MARKER, bundleApp, bundleTable, type BundleSize } from './consumerBundle.js';

const ROOT = resolve( import.meta.dirname, '../..' );
/** Builds and installs run minutes on a loaded machine. */
const SLOW = 900_000;
const work = mkdtempSync( join( tmpdir(), 'three-local-cubemap-pack-' ) );
const npm = ( args: string[], cwd: string ) => execFileSync( 'npm', args, { cwd, encoding: 'utf8', stdio: [ 'ignore', 'pipe', 'pipe' ] } );

afterAll( () => rmSync( work, { recursive: true, force: true } ) );

const README = readFileSync( join( ROOT, 'README.md' ), 'utf8' );
const PACKAGE = JSON.parse( readFileSync( join( ROOT, 'package.json' ), 'utf8' ) ) as { name: string; version: string };

/** The text of a README section: from its `## heading` line to the next `## ` heading. */
function readmeSection( heading: string ): string {

	const start = README.indexOf( `\n## ${heading}\n` );
	if ( start < 0 ) throw new Error( `README.md has no "## ${heading}" section` );
	const end = README.indexOf( '\n## ', start + 1 );
	return README.slice( start, end < 0 ? undefined : end );

}

/** The first fenced block of a language in a piece of Markdown. */
function fencedBlock( markdown: string, lang: string ): string {

	const match = new RegExp( `\n\`\`\`${lang}\n([\\s\\S]*?)\n\`\`\`` ).exec( markdown );
	if ( ! match ) throw new Error( `no \`\`\`${lang} block` );
	return match[ 1 ];

}

/** Every file under `dir` (relative paths, / separated). */
function filesUnder( dir: string, base = dir ): string[] {

	return readdirSync( dir, { withFileTypes: true } ).flatMap( ( entry ) => entry.isDirectory()
		? filesUnder( join( dir, entry.name ), base )
		: [ relative( base, join( dir, entry.name ) ).split( '\\' ).join( '/' ) ] );

}

/**
 * The files the tarball must hold, from the sources: the four entries, one declaration per source
 * module, the GLSL files, the README, the LICENSE and package.json. Shared chunks (named by the
 * bundler) are checked apart: ES modules under dist/chunks/.
 */
function expectedPackedFiles(): string[] {

	const declarations = filesUnder( join( ROOT, 'src' ) )
		.filter( ( f ) => /\.tsx?$/.test( f ) && ! f.endsWith( '.d.ts' ) )
		.map( ( f ) => `dist/${f.replace( /\.tsx?$/, '.d.ts' )}` );
	const glsl = readdirSync( join( ROOT, 'shaders' ) ).filter( ( f ) => f.endsWith( '.glsl' ) ).map( ( f ) => `shaders/${f}` );
	const entries = [ 'dist/three-local-cubemap.js', 'dist/shaders.js', 'dist/webgpu.js', 'dist/react.js' ];
	// The bake command (package.json's bin) and the page it opens.
	const bin = readdirSync( join( ROOT, 'bin' ) ).map( ( f ) => `bin/${f}` );
	return [ 'LICENSE', 'README.md', 'package.json', ...entries, ...declarations, ...glsl, ...bin ].sort();

}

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

/** The names a built file and the chunks it pulls in import from one bare module (`three`). */
function namesImportedFrom( entry: string, module: string ): Set<string> {

	const names = new Set<string>();
	const seen = new Set<string>();
	const visit = ( file: string ) => {

		if ( seen.has( file ) ) return;
		seen.add( file );
		const text = readFileSync( file, 'utf8' );
		for ( const m of text.matchAll( /import\s*\{([^}]*)\}\s*from\s*["']([^"']+)["']/g ) ) {

			if ( m[ 2 ].startsWith( '.' ) ) visit( resolve( dirname( file ), m[ 2 ] ) );
			else if ( m[ 2 ] === module ) for ( const name of m[ 1 ].split( ',' ) ) names.add( name.trim().split( /\s+as\s+/ )[ 0 ] );

		}

		for ( const m of text.matchAll( /(?:\bfrom\s*|\bimport\s*\(?\s*)["'](\.[^"']+)["']/g ) ) visit( resolve( dirname( file ), m[ 1 ] ) );

	};

	visit( entry );
	names.delete( '' );
	return names;

}

/**
 * Signs of React in a built file: an import of react, react-dom or @react-three/*, or React's own
 * code inlined (its element symbols, its hooks' dispatcher, the JSX runtime).
 */
const REACT_SIGNS = [ /["'](react|react-dom|@react-three\/[\w-]+)(\/[\w/-]*)?["']/, /Symbol\.for\(\s*["']react\./, /__CLIENT_INTERNALS|ReactCurrentDispatcher|jsx-runtime/ ];

/** The files a built entry loads (itself and the chunks it imports, transitively) that show a sign of React. */
function reactIn( entry: string ): string[] {

	const found: string[] = [];
	const seen = new Set<string>();
	const visit = ( file: string ) => {

		if ( seen.has( file ) ) return;
		seen.add( file );
		const text = readFileSync( file, 'utf8' );
		if ( REACT_SIGNS.some( ( sign ) => sign.test( text ) ) ) found.push( relative( ROOT, file ) );
		for ( const m of text.matchAll( /(?:\bfrom\s*|\bimport\s*\(?\s*)["'](\.[^"']+)["']/g ) ) visit( resolve( dirname( file ), m[ 1 ] ) );

	};

	visit( entry );
	return found;

}

/** Classes of three only WebGLRenderer uses: the WebGPU bundle must pull in none (tests/unit/layers.test.ts checks the sources). */
const WEBGL_ONLY = [ 'WebGLRenderer', 'WebGLRenderTarget', 'WebGLCubeRenderTarget', 'PMREMGenerator', 'ShaderChunk', 'ShaderLib', 'UniformsLib', 'ShaderMaterial' ];

describe( 'the packed package', () => {

	let tarball = '';
	let files: string[] = [];

	it( 'packs dist, shaders, the bake command, the README and the LICENSE, and nothing of the sources or tests', () => {

		npm( [ 'run', 'build' ], ROOT );
		const report = JSON.parse( npm( [ 'pack', '--json', '--ignore-scripts', '--pack-destination', work ], ROOT ) ) as Array<{ filename: string; size: number; files: Array<{ path: string }> }>;
		tarball = join( work, report[ 0 ].filename );
		files = report[ 0 ].files.map( ( f ) => f.path );
		for ( const expected of [ 'package.json', 'README.md', 'LICENSE', 'dist/three-local-cubemap.js', 'dist/index.d.ts', 'dist/shaders.js', 'dist/webgl/shaders/index.d.ts', 'shaders/localcubemap_pars_fragment.glsl' ] ) {

			expect( files ).toContain( expected );

		}

		expect( files.filter( ( f ) => /^(src|tests|examples|node_modules)\//.test( f ) ) ).toEqual( [] );
		for ( const expected of [ 'dist/webgpu.js', 'dist/webgpu/index.d.ts' ] ) expect( files ).toContain( expected );

		// Exactly the library: nothing of public/ (probes, icons, manifest), no source maps.
		const chunks = files.filter( ( f ) => f.startsWith( 'dist/chunks/' ) );
		expect( chunks.length ).toBeGreaterThan( 0 );
		for ( const chunk of chunks ) expect( chunk ).toMatch( /^dist\/chunks\/[\w-]+\.js$/ );
		expect( files.filter( ( f ) => ! f.startsWith( 'dist/chunks/' ) ).sort() ).toEqual( expectedPackedFiles() );
		// The check can fail: the list of a build that copied public/ and wrote maps.
		const publicFiles = filesUnder( join( ROOT, 'public' ) ).map( ( f ) => `dist/${f}` );
		expect( publicFiles.length ).toBeGreaterThan( 0 );
		expect( [ ...expectedPackedFiles(), ...publicFiles, 'dist/webgpu.js.map' ].sort() ).not.toEqual( expectedPackedFiles() );
		// The size the README gives.
		const bound = /The tarball is under (\d+) kB/.exec( readmeSection( 'Install' ) );
		expect( bound, 'README: "The tarball is under N kB"' ).not.toBeNull();
		expect( report[ 0 ].size ).toBeLessThan( Number( bound![ 1 ] ) * 1000 );

	}, SLOW );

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

		// The WebGPU bundle takes no WebGL-only class from three (its own PMREMGenerator comes from three/webgpu).
		expect( [ ...namesImportedFrom( join( ROOT, 'dist/webgpu.js' ), 'three' ) ].filter( ( n ) => WEBGL_ONLY.includes( n ) ) ).toEqual( [] );
		expect( namesImportedFrom( join( ROOT, 'dist/three-local-cubemap.js' ), 'three' ).has( 'PMREMGenerator' ) ).toBe( true );
		// The check itself can fail: a WebGPU bundle whose shared chunk takes WebGLCubeRenderTarget.
		writeFileSync( join( fake, 'gpu.js' ), 'import { a } from "./chunk-2.js";\nexport { a };\n' );
		writeFileSync( join( fake, 'chunk-2.js' ), 'import { Vector3, WebGLCubeRenderTarget as W } from "three";\nexport const a = [ Vector3, W ];\n' );
		expect( [ ...namesImportedFrom( join( fake, 'gpu.js' ), 'three' ) ].filter( ( n ) => WEBGL_ONLY.includes( n ) ) ).toEqual( [ 'WebGLCubeRenderTarget' ] );

	} );

	it( 'the main and WebGPU entries (and their chunks) carry no React code; the React entry imports React and the main entry\'s chunks', () => {

		expect( reactIn( join( ROOT, 'dist/three-local-cubemap.js' ) ) ).toEqual( [] );
		expect( reactIn( join( ROOT, 'dist/webgpu.js' ) ) ).toEqual( [] );
		expect( reactIn( join( ROOT, 'dist/shaders.js' ) ) ).toEqual( [] );
		const react = bareImportsOf( join( ROOT, 'dist/react.js' ) );
		expect( [ ...react ].sort() ).toEqual( [ '@react-three/fiber', 'react', 'react/jsx-runtime', 'three' ] );
		expect( reactIn( join( ROOT, 'dist/react.js' ) ) ).toEqual( [ 'dist/react.js' ] );
		// It shares the main entry's chunks (one copy of the probes in an app that imports both), never the WebGPU entry's code.
		expect( namesImportedFrom( join( ROOT, 'dist/react.js' ), 'three' ).has( 'PMREMGenerator' ) ).toBe( true );
		expect( react.has( 'three/webgpu' ) || react.has( 'three/tsl' ) ).toBe( false );

		// The check itself can fail: a main bundle whose shared chunk inlined React, one that imports the JSX runtime.
		const fake = join( work, 'fake-react' );
		mkdirSync( fake, { recursive: true } );
		writeFileSync( join( fake, 'main.js' ), 'import { a } from "./chunk-1.js";\nexport { a };\n' );
		writeFileSync( join( fake, 'chunk-1.js' ), 'const REACT_ELEMENT_TYPE = Symbol.for("react.transitional.element");\nexport const a = REACT_ELEMENT_TYPE;\n' );
		writeFileSync( join( fake, 'jsx.js' ), 'import { jsx } from "react/jsx-runtime";\nexport const b = jsx;\n' );
		expect( reactIn( join( fake, 'main.js' ) ) ).toEqual( [ relative( ROOT, join( fake, 'chunk-1.js' ) ) ] );
		expect( reactIn( join( fake, 'jsx.js' ) ) ).toHaveLength( 1 );

	} );

	it( `installs into a fresh project with three r${THREE_REVISION} and its types, imports by name and type-checks (skipLibCheck false)`, () => {

		const app = join( work, 'app' );
		execFileSync( 'mkdir', [ '-p', app ] );
		writeFileSync( join( app, 'package.json' ), JSON.stringify( { name: 'consumer', private: true, type: 'module' } ) );
		// three and its types from this checkout, the release under test (THREE_VERSION): no registry needed.
		const types = THREE_PACKAGE === 'three' ? '@types/three' : `@types/${THREE_PACKAGE}`;
		npm( [ 'install', '--offline', '--no-audit', '--no-fund', tarball, join( ROOT, 'node_modules', THREE_PACKAGE ), join( ROOT, 'node_modules', types ) ], app );
		const installed = ( name: string ) => JSON.parse( readFileSync( join( app, 'node_modules', name, 'package.json' ), 'utf8' ) ) as { version: string };
		expect( installed( 'three' ).version ).toBe( `0.${THREE_REVISION}.0` );
		expect( installed( '@types/three' ).version.startsWith( `0.${THREE_REVISION}.` ) ).toBe( true );
		expect( readdirSync( join( app, 'node_modules' ) ) ).toContain( 'three-local-cubemap' );

		const consumer = `
			import { Box3, MeshStandardMaterial, ShaderLib, Vector3 } from 'three';
			import { LocalCubemap, applyLocalCubemap, removeLocalCubemap } from 'three-local-cubemap';
			import { localcubemap_pars_fragment } from 'three-local-cubemap/shaders';
			const probe = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box: new Box3( new Vector3( -2, 0, -2 ), new Vector3( 2, 3, 2 ) ), resolution: 16 } );
			const material = applyLocalCubemap( new MeshStandardMaterial(), probe );
			const shader = { vertexShader: ShaderLib.standard.vertexShader, fragmentShader: ShaderLib.standard.fragmentShader, uniforms: {} };
			material.onBeforeCompile( shader as never, {} as never );
			removeLocalCubemap( material );
			const ok: boolean = shader.fragmentShader.includes( 'localcubemap_pars_fragment' ) && localcubemap_pars_fragment.includes( 'struct LocalCubemap' );
			console.log( JSON.stringify( { ok } ) );
		`;
		writeFileSync( join( app, 'consumer.ts' ), consumer );
		writeFileSync( join( app, 'consumer.mjs' ), consumer.replace( / as never/g, '' ).replace( 'const ok: boolean', 'const ok' ) );

		const out = execFileSync( 'node', [ 'consumer.mjs' ], { cwd: app, encoding: 'utf8' } );
		expect( JSON.parse( out.trim() ) ).toEqual( { ok: true } );

		// The GLSL files are exported as written; the shaders module has the same programs, compacted.
		writeFileSync( join( app, 'glsl.mjs' ), `
			import { readFileSync } from 'node:fs';
			import { localcubemap_pars_fragment } from 'three-local-cubemap/shaders';
			const file = readFileSync( new URL( import.meta.resolve( 'three-local-cubemap/shaders/localcubemap_pars_fragment.glsl' ) ), 'utf8' );
			console.log( JSON.stringify( { file, module: localcubemap_pars_fragment } ) );
		` );
		const glsl = JSON.parse( execFileSync( 'node', [ 'glsl.mjs' ], { cwd: app, encoding: 'utf8' } ).trim() ) as { file: string; module: string };
		expect( glsl.file ).toBe( readFileSync( join( ROOT, 'shaders/localcubemap_pars_fragment.glsl' ), 'utf8' ) );
		expect( glsl.module ).toBe( compactGLSL( glsl.file ) );
		expect( glsl.module.length ).toBeLessThan( glsl.file.length );
		// The WebGPU entry (three r187 and later): imports by name, makes a probe and a node material binding, type-checks.
		const consumerFiles = [ 'consumer.ts' ];
		if ( Number( THREE_REVISION ) >= 187 ) {

			const webgpu = `
				import { Box3, Vector3 } from 'three';
				import { MeshStandardNodeMaterial, MeshBasicNodeMaterial } from 'three/webgpu';
				import { LocalCubemap, applyLocalCubemap, removeLocalCubemap, localCubemapCorrectDirection, WEBGPU_MIN_REVISION } from 'three-local-cubemap/webgpu';
				const probe = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box: new Box3( new Vector3( -2, 0, -2 ), new Vector3( 2, 3, 2 ) ), resolution: 16 } );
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
			compilerOptions: { target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext', strict: true, noEmit: true, skipLibCheck: false, types: [] },
			files: consumerFiles,
		} ) );
		const tsc = spawnSync( 'node', [ join( ROOT, 'node_modules/typescript/bin/tsc' ), '-p', 'tsconfig.json' ], { cwd: app, encoding: 'utf8' } );
		expect( `${tsc.stdout}${tsc.stderr}`, 'tsc of the consumer, declarations included' ).toBe( '' );
		expect( tsc.status ).toBe( 0 );

	}, SLOW );

	// The same install in both legs of the matrix (it installs the registry's three): run once, in the default one.
	it.runIf( THREE_PACKAGE === 'three' )( 'installs as the README\'s Install section says, and the quick start\'s import type-checks (skipLibCheck false)', () => {

		const block = fencedBlock( readmeSection( 'Install' ), 'sh' );
		const lines = block.split( '\n' ).map( ( line ) => line.trim() ).filter( ( line ) => line.length > 0 );
		const file = `${PACKAGE.name}-${PACKAGE.version}.tgz`;
		// The tarball is the one npm pack writes in the checkout (this test packed it the same way).
		expect( lines ).toContain( 'npm pack' );
		expect( lines.some( ( line ) => line.startsWith( 'cp ' ) && line.includes( file ) ) ).toBe( true );
		const installs = lines.filter( ( line ) => line.startsWith( 'npm install' ) );
		expect( installs[ 0 ] ).toBe( `npm install ./${file} three` );
		expect( tarball.endsWith( file ) ).toBe( true );

		const app = join( work, 'readme-app' );
		mkdirSync( app, { recursive: true } );
		writeFileSync( join( app, 'package.json' ), JSON.stringify( { name: 'your-app', private: true, type: 'module' } ) );
		copyFileSync( tarball, join( app, file ) );
		// The lines as written, through a shell (three and @types/three from the registry, as on a fresh machine).
		const env = { ...process.env, npm_config_prefer_offline: 'true', npm_config_audit: 'false', npm_config_fund: 'false' };
		for ( const line of installs ) execFileSync( 'sh', [ '-c', line ], { cwd: app, encoding: 'utf8', stdio: [ 'ignore', 'pipe', 'pipe' ], env } );
		type Manifest = { dependencies: Record<string, string>; devDependencies: Record<string, string> };
		const manifest = JSON.parse( readFileSync( join( app, 'package.json' ), 'utf8' ) ) as Manifest;
		expect( Object.keys( manifest.dependencies ).sort() ).toEqual( [ 'three', 'three-local-cubemap' ] );
		expect( Object.keys( manifest.devDependencies ) ).toEqual( [ '@types/three' ] );

		writeFileSync( join( app, 'main.ts' ), `
			import { Box3, MeshStandardMaterial, Vector3 } from 'three';
			import { LocalCubemap, applyLocalCubemap } from 'three-local-cubemap';
			const box = new Box3( new Vector3( -2, 0, -2 ), new Vector3( 2, 3, 2 ) );
			const probe = new LocalCubemap( { position: new Vector3( 0, 1, 0 ), box, resolution: 16 } );
			export const material: MeshStandardMaterial = applyLocalCubemap( new MeshStandardMaterial(), probe );
		` );
		writeFileSync( join( app, 'tsconfig.json' ), JSON.stringify( {
			compilerOptions: {
				target: 'ES2022', module: 'ESNext', moduleResolution: 'Bundler', strict: true, noEmit: true, skipLibCheck: false, types: [],
			},
			files: [ 'main.ts' ],
		} ) );
		const typecheck = () => spawnSync( 'node', [ join( ROOT, 'node_modules/typescript/bin/tsc' ), '-p', 'tsconfig.json' ], { cwd: app, encoding: 'utf8' } );
		const tsc = typecheck();
		expect( `${tsc.stdout}${tsc.stderr}`, 'tsc of the README install' ).toBe( '' );
		// The check can fail: a name the package does not export.
		writeFileSync( join( app, 'main.ts' ), 'import { LocalCubemapp } from \'three-local-cubemap\';\nexport { LocalCubemapp };\n' );
		const wrong = typecheck();
		expect( wrong.stdout ).toContain( 'LocalCubemapp' );

	}, SLOW );

	it( 'the WebGPU entry on three 0.170: vite build fails with the errors the README quotes', async () => {

		const app = join( work, 'webgpu-r170' );
		mkdirSync( app, { recursive: true } );
		writeFileSync( join( app, 'package.json' ), JSON.stringify( { name: 'consumer', private: true, type: 'module' } ) );
		npm( [ 'install', '--offline', '--no-audit', '--no-fund', tarball, join( ROOT, 'node_modules/three-r170' ) ], app );
		writeFileSync( join( app, 'index.html' ), '<script type="module" src="./main.js"></script>\n' );
		writeFileSync( join( app, 'main.js' ), 'import { LocalCubemap } from \'three-local-cubemap/webgpu\';\nconsole.log( LocalCubemap );\n' );
		let message = '';
		try {

			await viteBuild( { root: app, configFile: false, logLevel: 'silent', build: { write: false } } );

		} catch ( error ) {

			message = ( error as Error ).message;

		}

		// three's file as a consumer's node_modules has it (this install links the checkout's copy).
		const errors = [ ...message.matchAll( /\[MISSING_EXPORT\] "\w+" is not exported by "[^"]*three\.webgpu\.js"\./g ) ]
			.map( ( m ) => m[ 0 ].replace( /by "[^"]*three\.webgpu\.js"/, 'by "node_modules/three/build/three.webgpu.js"' ) );
		expect( errors.length, message ).toBeGreaterThan( 0 );
		const quoted = fencedBlock( readmeSection( 'Install' ), 'text' ).split( '\n' );
		expect( [ ...new Set( errors ) ].sort() ).toEqual( [ ...quoted ].sort() );

	}, SLOW );

	it( 'a consumer bundle carries what its imports use: the quick start and each capability within budget', async () => {

		const app = join( work, 'app' );
		// Up front (bytes; minified / gzip, the entry chunk and its static imports, three external): the
		// measured sizes + 5 %. The quick start's goal is 12 kB gzip; what keeps it above is in docs/testing.md.
		const BUDGET: Record<string, { minified: number; gzip: number }> = {
			'quick start': { minified: 71_900, gzip: 20_900 },
			'group': { minified: 91_300, gzip: 25_600 },
			'shadows': { minified: 72_000, gzip: 20_900 },
			'refraction': { minified: 72_000, gzip: 20_900 },
			'StereoReflector': { minified: 101_700, gzip: 28_600 },
			'toFiles/load': { minified: 72_000, gzip: 20_900 },
			'WebGPU entry': { minified: 37_600, gzip: 13_100 },
			'WebGPU group': { minified: 51_900, gzip: 17_300 },
			'React entry': { minified: 78_200, gzip: 23_500 },
		};
		const sizes: Record<string, BundleSize> = {};
		for ( const consumer of CONSUMER_APPS ) {

			// The WebGPU entry needs r187 (the test above shows what 0.170 gives).
			if ( consumer.name.startsWith( 'WebGPU' ) && Number( THREE_REVISION ) < 187 ) continue;
			sizes[ consumer.name ] = await bundleApp( app, consumer );

		}

		console.log( `consumer bundles (esbuild, minified, three external):\n${bundleTable( sizes ).join( '\n' )}` );
		for ( const [ name, budget ] of Object.entries( BUDGET ) ) {

			if ( ! sizes[ name ] ) continue;
			expect( sizes[ name ].minified, `${name}: minified` ).toBeLessThanOrEqual( budget.minified );
			expect( sizes[ name ].gzip, `${name}: gzip` ).toBeLessThanOrEqual( budget.gzip );

		}

		// A capability's code is up front only in the apps that use it (each marker is a string of its
		// code, so each check can fail: the app that uses the capability has it).
		const quick = sizes[ 'quick start' ];
		for ( const [ app, marker ] of CAPABILITY_MARKERS ) {

			expect( quick.text, `the quick start carries ${app}'s ${marker}` ).not.toContain( marker );
			expect( sizes[ app ].text, `${app} carries ${marker}` ).toContain( marker );

		}

		if ( sizes[ 'WebGPU group' ] ) {

			expect( sizes[ 'WebGPU entry' ].text ).not.toContain( GROUP_SLOTS_MARKER );
			expect( sizes[ 'WebGPU group' ].text ).toContain( GROUP_SLOTS_MARKER );

		}

		// The KTX2 and PNG code, the probe file's fetch and parser come with a bake or a load only: not
		// up front, and in the lazy chunks of an app that bakes and loads.
		expect( quick.lazyMinified ).toBeGreaterThan( 0 );
		const files = sizes[ 'toFiles/load' ];
		for ( const marker of [ 'IHDR', 'KTX 20', PARSER_MARKER ] ) {

			expect( files.text, `up front: ${marker}` ).not.toContain( marker );
			expect( files.lazyText, `lazy: ${marker}` ).toContain( marker );

		}

	} );

} );
