import { describe, expect, it } from 'vitest';
import { Box3, Matrix4, Vector3 } from 'three';
import { probeJSON } from '../../src/core/files/probeFile.js';
import { parseGroupJSON, parseProbeJSON } from '../../src/core/files/probeParse.js';

const FACES = [ 'px.png', 'nx.png', 'py.png', 'ny.png', 'pz.png', 'nz.png' ];

function sample() {

	return probeJSON( {
		position: new Vector3( 1, 2, 3 ), box: new Box3( new Vector3( - 1, 0, - 2 ), new Vector3( 4, 3, 5 ) ),
		boxMatrix: new Matrix4().makeRotationY( 0.3 ).setPosition( 1, 0, 0 ), influence: new Box3( new Vector3( - 2, - 1, - 3 ),
			new Vector3( 5, 4, 6 ) ),
		blendDistance: 0.5, priority: 2, near: 0.05, far: 100,
	}, 128, FACES );

}

describe( 'probe files', () => {

	it( 'round-trips every setting through JSON text', () => {

		const parsed = parseProbeJSON( 'test', JSON.parse( JSON.stringify( sample() ) ) );
		expect( parsed.position.toArray() ).toEqual( [ 1, 2, 3 ] );
		expect( parsed.box.max.toArray() ).toEqual( [ 4, 3, 5 ] );
		expect( parsed.boxMatrix.equals( new Matrix4().makeRotationY( 0.3 ).setPosition( 1, 0, 0 ) ) ).toBe( true );
		expect( parsed.influence!.min.toArray() ).toEqual( [ - 2, - 1, - 3 ] );
		expect( [ parsed.blendDistance, parsed.priority, parsed.near, parsed.far, parsed.resolution ] ).toEqual( [ 0.5, 2, 0.05, 100, 128 ] );
		expect( parsed.faces ).toEqual( FACES );
		expect( parseProbeJSON( 'test', { ...sample(), influence: null } ).influence ).toBeNull();

	} );

	it( 'names what is wrong in a bad file', () => {

		expect( () => parseProbeJSON( 'LocalCubemap.load(a.json)', null ) ).toThrow( /three-local-cubemap: LocalCubemap.load\(a.json\): a probe file must hold a JSON object, got null/ );
		expect( () => parseProbeJSON( 'w', { ...sample(), format: 'x' } ) ).toThrow( /not a probe file: format is "x"/ );
		expect( () => parseProbeJSON( 'w', { ...sample(), version: 2 } ) ).toThrow( /version 2 is not supported/ );
		expect( () => parseProbeJSON( 'w', { ...sample(), position: [ 1, 2 ] } ) ).toThrow( /position must be three finite numbers/ );
		expect( () => parseProbeJSON( 'w', { ...sample(), faces: FACES.slice( 1 ) } ) ).toThrow( /faces must be six URLs/ );
		expect( () => parseProbeJSON( 'w', { ...sample(), boxMatrix: [ 1 ] } ) ).toThrow( /boxMatrix must be 16 finite numbers/ );
		expect( () => parseProbeJSON( 'w', { ...sample(), blendDistance: 'a' } ) ).toThrow( /blendDistance must be a finite number, got the string 'a'/ );
		expect( () => parseProbeJSON( 'w', { ...sample(), resolution: 1.5 } ) ).toThrow( /resolution must be a positive integer/ );

	} );

	it( 'reads group files and names the bad probe', () => {

		const group = { format: 'three-local-cubemap/group', version: 1, maxProbesPerMaterial: 4, probes: [ sample(), sample() ] };
		expect( parseGroupJSON( 'g', group ).probes ).toHaveLength( 2 );
		expect( () => parseGroupJSON( 'g', { ...group, probes: [] } ) ).toThrow( /probes must be a non-empty array/ );
		expect( () => parseGroupJSON( 'g', { ...group, probes: [ sample(), { ...sample(), near: null } ] } ) ).toThrow( /g probes\[1\]: near must be a finite number/ );

	} );

} );
