// When a probe's PMREM is made: left out of a bake nothing asked it of, made on the first request,
// and from then on refreshed by every bake (a material holding the texture never asks again).
import { describe, expect, it } from 'vitest';
import { LazyPrefilter } from '../../src/core/probe/lazyPrefilter.js';

function counted() {

	const calls: string[] = [];
	return { calls, pmrem: new LazyPrefilter<string>( ( renderer ) => calls.push( renderer ) ) };

}

describe( 'LazyPrefilter', () => {

	it( 'leaves the prefilter out of a bake until the PMREM is asked for, then makes it once with the bake\'s renderer', () => {

		const { calls, pmrem } = counted();
		pmrem.baked( 'first' );
		pmrem.baked( 'second' );
		expect( calls ).toEqual( [] );
		pmrem.request();
		pmrem.request();
		expect( calls ).toEqual( [ 'second' ] );

	} );

	it( 'refreshes the PMREM at every bake once it was asked for, and makes nothing before any bake', () => {

		const { calls, pmrem } = counted();
		pmrem.request();
		expect( calls ).toEqual( [] );
		pmrem.baked( 'a' );
		pmrem.baked( 'b' );
		expect( calls ).toEqual( [ 'a', 'b' ] );

	} );

	it( 'forgets the request on reset (a disposed pipeline)', () => {

		const { calls, pmrem } = counted();
		pmrem.request();
		pmrem.reset();
		pmrem.baked( 'a' );
		expect( calls ).toEqual( [] );

	} );

} );
