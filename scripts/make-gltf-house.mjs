// Writes public/gltf/house.glb, the glTF example's scene (examples/gltf/): the house example with
// its probes as extras. Bundles scripts/gltf-house/houseToGLTF.ts with esbuild (three stays
// external) and runs it in node. Usage: node scripts/make-gltf-house.mjs [out.glb]
import { build } from 'esbuild';
import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

// Inside the repository, so that the bundle's imports of three resolve to its node_modules.
mkdirSync( 'node_modules/.cache', { recursive: true } );
const dir = mkdtempSync( join( 'node_modules/.cache', 'gltf-house-' ) );
const bundle = join( dir, 'houseToGLTF.mjs' );
try {

	await build( {
		entryPoints: [ 'scripts/gltf-house/houseToGLTF.ts' ], bundle: true, platform: 'node', format: 'esm', outfile: bundle,
		external: [ 'three', 'three/*' ], logLevel: 'warning',
	} );
	process.argv[ 2 ] ??= 'public/gltf/house.glb';
	await import( pathToFileURL( bundle ).href );

} finally {

	rmSync( dir, { recursive: true, force: true } );

}
