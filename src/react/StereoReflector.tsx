import { useImperativeHandle, useLayoutEffect, useState, type ReactNode, type Ref } from 'react';
import type { ThreeElements } from '@react-three/fiber';
import type { BufferGeometry } from 'three';
import { StereoReflector as Reflector, type LocalCubemap, type LocalCubemapGroup, type StereoReflectorOptions } from '../index.js';
import { useProbeScope } from './context.js';
import { asComponent, sameValue, tag, useInsideCanvas } from './props.js';
import { fail } from '../core/utils/validation.js';

const COMPONENT = 'StereoReflector';

/** What R3F sets on the mirror's mesh (position, rotation, scale, name, renderOrder, …). */
type MeshProps = Omit<ThreeElements[ 'mesh' ], 'ref' | 'args' | 'children' | 'geometry' | 'material' | 'layers'>;

export interface StereoReflectorProps extends Omit<StereoReflectorOptions, 'probe'>, MeshProps {
	/** The mirror's shape, in its local z = 0 plane (default a 1 × 1 PlaneGeometry, the reflector's own). */
	geometry?: BufferGeometry;
	/** Combined mode with the nearest `<LocalCubemap>` / `<LocalCubemapGroup>`: the static room from the probe, moving things planar. */
	combined?: boolean;
	/** Combined mode with this probe or group instead. */
	probe?: LocalCubemap | LocalCubemapGroup | null;
	ref?: Ref<Reflector | null>;
}

const OPTION_KEYS = [ 'color', 'tint', 'blend', 'textureWidth', 'textureHeight', 'resolutionScale', 'clipBias', 'multisample', 'samples', 'shader', 'layers' ] as const;

/**
 * The main entry's `StereoReflector` (per-eye planar reflections in WebXR, a drop-in for three's
 * Reflector), its options as props; `combined` takes the probe from context. A change of an option
 * makes a new reflector; of the probe, rebinds it (one recompile, as `reflector.probe = …`).
 */
export function StereoReflector( props: StereoReflectorProps ): ReactNode {

	useInsideCanvas( COMPONENT );
	const scope = useProbeScope();
	const { geometry, combined, probe: given, ref, ...rest } = props;
	const options: Record<string, unknown> = {};
	const meshProps: Record<string, unknown> = {};
	for ( const [ key, value ] of Object.entries( rest ) ) {

		( ( OPTION_KEYS as readonly string[] ).includes( key ) ? options : meshProps )[ key ] = value;

	}

	if ( combined && given === undefined && ! scope ) {

		fail( tag( COMPONENT ), 'combined needs a probe: put it inside a <LocalCubemap> or <LocalCubemapGroup>, or give it probe' );

	}

	const probe = given !== undefined ? given : combined ? scope?.source ?? null : null;
	const [ stableOptions, setStableOptions ] = useState( options );
	if ( ! sameValue( stableOptions, options ) ) setStableOptions( options );
	const [ reflector, setReflector ] = useState<Reflector | null>( null );

	useLayoutEffect( () => {

		const made = asComponent( COMPONENT, () => new Reflector( geometry, stableOptions as StereoReflectorOptions ) );
		setReflector( made );
		return () => {

			made.removeFromParent();
			made.dispose();

		};

	}, [ geometry, stableOptions ] );

	useLayoutEffect( () => {

		if ( reflector && reflector.probe !== probe ) asComponent( COMPONENT, () => {

			reflector.probe = probe;

		} );

	}, [ reflector, probe ] );

	// Combined mode lets go of a probe from context before its provider disposes of it (else the
	// main entry warns); the probe's bake leaves the mirror out (its pass would run for each face).
	useLayoutEffect( () => {

		if ( ! reflector || ! scope ) return;
		const letGo = ( source: unknown ) => {

			if ( reflector.probe === source ) reflector.probe = null;

		};

		scope.users.add( letGo );
		scope.bound.set( reflector.material, { captured: false } );
		return () => {

			scope.users.delete( letGo );
			scope.bound.delete( reflector.material );

		};

	}, [ reflector, scope ] );

	useImperativeHandle<Reflector | null, Reflector | null>( ref, () => reflector, [ reflector ] );
	return reflector ? <primitive object={reflector} {...meshProps} /> : null;

}
