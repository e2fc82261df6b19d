// The three.js matrix really runs the release it names (THREE_VERSION=170: three 0.170).
import { REVISION } from 'three';
import { describe, expect, it } from 'vitest';
import { THREE_REVISION } from '../../three-versions.config.js';

describe( 'the three.js release under test', () => {

	it( `is r${THREE_REVISION}`, () => {

		expect( REVISION ).toBe( THREE_REVISION );

	} );

} );
