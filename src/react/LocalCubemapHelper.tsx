import { useLayoutEffect, useState, type ReactNode, type Ref, useImperativeHandle } from 'react';
import { LocalCubemapHelper as Helper, type LocalCubemap, type LocalCubemapGroup, type LocalCubemapHelperOptions } from '../index.js';
import { useProbeScope } from './context.js';
import { asComponent, sameValue, tag, useInsideCanvas } from './props.js';
import { fail } from '../core/utils/validation.js';

const COMPONENT = 'LocalCubemapHelper';

export interface LocalCubemapHelperProps extends LocalCubemapHelperOptions {
	/** What it draws: this probe or group, or (left out) the nearest `<LocalCubemap>` / `<LocalCubemapGroup>`'s. */
	source?: LocalCubemap | LocalCubemapGroup;
	ref?: Ref<Helper | null>;
}

/**
 * The main entry's `LocalCubemapHelper` (boxes, influence, blend zones, C) for a probe or group,
 * following it: redrawn when it is updated or re-baked. Options as props (a change makes a new helper).
 */
export function LocalCubemapHelper( props: LocalCubemapHelperProps ): ReactNode {

	useInsideCanvas( COMPONENT );
	const scope = useProbeScope();
	const { source: given, ref, ...options } = props;
	if ( given === undefined && ! scope ) fail( tag( COMPONENT ), 'found no probe: put it inside a <LocalCubemap> or <LocalCubemapGroup>, or give it source' );
	const source = given ?? scope?.source ?? null;
	const [ helper, setHelper ] = useState<Helper | null>( null );
	const [ stableOptions, setStableOptions ] = useState( options );
	if ( ! sameValue( stableOptions, options ) ) setStableOptions( options );

	useLayoutEffect( () => {

		if ( ! source ) return;
		const made = asComponent( COMPONENT, () => new Helper( source, stableOptions ) );
		const redraw = () => made.update();
		source.addEventListener( 'update', redraw );
		source.addEventListener( 'capture', redraw );
		setHelper( made );
		return () => {

			source.removeEventListener( 'update', redraw );
			source.removeEventListener( 'capture', redraw );
			made.dispose();
			setHelper( ( current ) => current === made ? null : current );

		};

	}, [ source, stableOptions ] );

	useImperativeHandle<Helper | null, Helper | null>( ref, () => helper, [ helper ] );
	return helper ? <primitive object={helper} /> : null;

}
