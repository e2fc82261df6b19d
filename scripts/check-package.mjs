// npm run check:package: the ecosystem's own checks on the package as packed, offline. Builds dist/,
// packs it, then publint (package.json against the packed files), attw (every entry's types
// resolve, ESM-only profile) and size-limit (gzip budgets per entry and for the quick start,
// .size-limit.json). Exits non-zero on the first that fails.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const root = resolve( import.meta.dirname, '..' );
const bin = ( name ) => join( root, 'node_modules', '.bin', name );
const run = ( command, args ) => {

	console.log( `check:package: ${[ command, ...args ].join( ' ' )}` );
	execFileSync( command, args, { cwd: root, stdio: 'inherit' } );

};

const work = mkdtempSync( join( tmpdir(), 'three-local-cubemap-check-' ) );
try {

	if ( ! process.argv.includes( '--no-build' ) ) run( 'npm', [ 'run', 'build' ] );
	const pack = [ 'pack', '--json', '--ignore-scripts', '--pack-destination', work ];
	const packed = JSON.parse( execFileSync( 'npm', pack, { cwd: root, encoding: 'utf8' } ) );
	const tarball = join( work, packed[ 0 ].filename );
	run( bin( 'publint' ), [ '--strict' ] );
	run( bin( 'attw' ), [ tarball, '--profile', 'esm-only' ] );
	run( bin( 'size-limit' ), [] );

} finally {

	rmSync( work, { recursive: true, force: true } );

}
