// npm pack produces a package that a separate project installs, imports and type-checks.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';

const ROOT = resolve( import.meta.dirname, '../..' );
const work = mkdtempSync( join( tmpdir(), 'three-local-cubemap-pack-' ) );
const npm = ( args: string[], cwd: string ) => execFileSync( 'npm', args, { cwd, encoding: 'utf8', stdio: [ 'ignore', 'pipe', 'pipe' ] } );

afterAll( () => rmSync( work, { recursive: true, force: true } ) );

describe( 'the packed package', () => {

	let tarball = '';
	let files: string[] = [];

	it( 'packs dist, shaders and the README, and nothing of the sources or tests', () => {

		npm( [ 'run', 'build' ], ROOT );
		const report = JSON.parse( npm( [ 'pack', '--json', '--ignore-scripts', '--pack-destination', work ], ROOT ) ) as Array<{ filename: string; files: Array<{ path: string }> }>;
		tarball = join( work, report[ 0 ].filename );
		files = report[ 0 ].files.map( ( f ) => f.path );
		for ( const expected of [ 'package.json', 'README.md', 'dist/three-local-cubemap.js', 'dist/index.d.ts', 'dist/shaders.js', 'dist/shaders/index.d.ts', 'shaders/localcubemap_pars_fragment.glsl' ] ) {

			expect( files ).toContain( expected );

		}

		expect( files.filter( ( f ) => /^(src|tests|examples|node_modules)\//.test( f ) ) ).toEqual( [] );

	} );

	it( 'installs into a fresh project, imports by name and type-checks', () => {

		const app = join( work, 'app' );
		execFileSync( 'mkdir', [ '-p', app ] );
		writeFileSync( join( app, 'package.json' ), JSON.stringify( { name: 'consumer', private: true, type: 'module' } ) );
		// three and its types from this checkout: no registry needed.
		npm( [ 'install', '--offline', '--no-audit', '--no-fund', tarball, join( ROOT, 'node_modules/three' ), join( ROOT, 'node_modules/@types/three' ) ], app );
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
		writeFileSync( join( app, 'tsconfig.json' ), JSON.stringify( {
			compilerOptions: { target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext', strict: true, noEmit: true, skipLibCheck: false, types: [] },
			files: [ 'consumer.ts' ],
		} ) );

		const out = execFileSync( 'node', [ 'consumer.mjs' ], { cwd: app, encoding: 'utf8' } );
		expect( JSON.parse( out.trim() ) ).toEqual( { ok: true } );
		execFileSync( 'node', [ join( ROOT, 'node_modules/typescript/bin/tsc' ), '-p', 'tsconfig.json' ], { cwd: app, encoding: 'utf8' } );

	} );

} );
