import { useCallback, useLayoutEffect, useRef, useState } from 'react';
import {
	applyLocalCubemap, getLocalCubemap, removeLocalCubemap,
	type LocalCubemap, type LocalCubemapGroup, type LocalCubemapMaterial, type LocalCubemapMaterialOptions,
} from '../index.js';
import { useProbeScope } from './context.js';
import { asComponent, sameValue, tag } from './props.js';
import { describeValue, fail } from '../core/utils/validation.js';

const HOOK = 'useLocalCubemapMaterial';

/** The binding last made, to tell whether a render asks for another. */
interface Applied<M> {
	material: M | null;
	source: unknown;
	binding: LocalCubemapMaterialOptions | null;
}

export interface LocalCubemapMaterialProps extends LocalCubemapMaterialOptions {
	/** Bind to this probe or group instead of the nearest `<LocalCubemap>` / `<LocalCubemapGroup>`. */
	probe?: LocalCubemap | LocalCubemapGroup;
	/**
	 * Whether the capture of the probe it binds to sees the material's meshes. Default false: a
	 * reflective object captured into its own cubemap would reflect its inside. True for surfaces
	 * the room's second bounce should show (`bounces`).
	 */
	captured?: boolean;
}

/**
 * Binds a material to the probe (or group) of the `<LocalCubemap>` it is inside, with
 * applyLocalCubemap's options: `<meshStandardMaterial ref={ useLocalCubemapMaterial() } />`.
 * Returns a ref for the material. Changing the options or the probe rebinds (the main entry's
 * rebinding: a program three has is reused); unmounting unbinds. Throws, naming the hook, when
 * there is no probe to bind to.
 */
export function useLocalCubemapMaterial<M extends LocalCubemapMaterial>(
	options: LocalCubemapMaterialProps = {},
): ( material: M | null ) => void {

	const scope = useProbeScope();
	if ( options === null || typeof options !== 'object' ) fail( tag( HOOK ), `options must be an object, got ${describeValue( options )}` );
	const { probe: given, captured = false, ...binding } = options;
	if ( given === undefined && ! scope ) {

		fail( tag( HOOK ), 'found no probe: use it inside a <LocalCubemap> or <LocalCubemapGroup>, or give it { probe }' );

	}

	const source = given ?? scope?.source ?? null;
	const [ material, setMaterial ] = useState<M | null>( null );
	const last = useRef<Applied<M>>( { material: null, source: null, binding: null } );

	// Known to the scope from the start, so that the probe's first bake already leaves it out.
	useLayoutEffect( () => {

		if ( ! material || ! scope ) return;
		scope.bound.set( material, { captured } );
		return () => {

			scope.bound.delete( material );

		};

	}, [ material, scope, captured ] );

	useLayoutEffect( () => {

		const was = last.current;
		if ( ! material || ! source ) return;
		const same = was.material === material && was.source === source && sameValue( was.binding, binding );
		if ( same && getLocalCubemap( material ) === source ) return;
		asComponent( HOOK, () => applyLocalCubemap( material, source as LocalCubemap, binding ) );
		last.current = { material, source, binding: structuredCloneOptions( binding ) };

	} );

	// Unbinding when the material or the probe goes (not when the options change: that rebinds above).
	useLayoutEffect( () => {

		if ( ! material || ! source ) return;
		return () => {

			if ( getLocalCubemap( material ) === source ) removeLocalCubemap( material );
			last.current = { material: null, source: null, binding: null };

		};

	}, [ material, source ] );

	return useCallback( ( next: M | null ) => setMaterial( next ), [] );

}

/** The options as they are now (plain parts copied, lights and textures kept), to compare the next render's with. */
function structuredCloneOptions( options: LocalCubemapMaterialOptions ): LocalCubemapMaterialOptions {

	const copy = ( value: unknown ): unknown => {

		if ( Array.isArray( value ) ) return value.map( copy );
		if ( value && typeof value === 'object' && Object.getPrototypeOf( value ) === Object.prototype ) {

			return Object.fromEntries( Object.entries( value ).map( ( [ key, v ] ) => [ key, copy( v ) ] ) );

		}

		return value;

	};

	return copy( options ) as LocalCubemapMaterialOptions;

}
