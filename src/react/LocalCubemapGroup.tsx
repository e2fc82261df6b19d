import { useImperativeHandle, useLayoutEffect, useMemo, useState, type ReactNode, type Ref } from 'react';
import type { Texture } from 'three';
import { LocalCubemapGroup as Group, type LocalCubemap } from '../index.js';
import { GroupContext, ProbeContext, newScopeParts, unbindScope, type GroupMembers, type ProbeScope } from './context.js';
import { asComponent, useInsideCanvas } from './props.js';

const COMPONENT = 'LocalCubemapGroup';

export interface LocalCubemapGroupProps {
	/** What gets the share the probes leave (`LocalCubemapGroupOptions.fallback`). A change makes a new group. */
	fallback?: Texture | null;
	/** The most probes a material blends per pixel, 1 to 8. Default 4. A change makes a new group. */
	maxProbesPerMaterial?: number;
	/** Its `<LocalCubemap>` probes, and what binds to the group. */
	children?: ReactNode;
	/** The group (the main entry's LocalCubemapGroup). */
	ref?: Ref<Group | null>;
}

/** The probes mounted inside, whether or not the group exists yet (they mount first), kept in step with it. */
class Members implements GroupMembers {

	readonly probes = new Set<LocalCubemap>();
	/** The members that came with their cubemap (loaded, or a texture given). */
	readonly ready = new Set<LocalCubemap>();
	group: Group | null = null;

	join( probe: LocalCubemap, ready = false ): void {

		if ( this.group ) asComponent( COMPONENT, () => this.group!.add( probe ) );
		this.probes.add( probe );
		if ( ready ) this.ready.add( probe );

	}

	leave( probe: LocalCubemap ): void {

		this.probes.delete( probe );
		this.ready.delete( probe );
		this.group?.remove( probe );

	}

}

/**
 * Probes blended per pixel (the main entry's `LocalCubemapGroup`): its `<LocalCubemap>` children
 * join it while they are mounted, and materials inside it (outside any one probe) bind to the
 * group. Each probe bakes itself (its own children, or the scene on its `layers`). Unmounting
 * disposes the group, not the probes: their components do.
 */
export function LocalCubemapGroup( props: LocalCubemapGroupProps ): ReactNode {

	useInsideCanvas( COMPONENT );
	const { fallback, maxProbesPerMaterial, children } = props;
	const [ members ] = useState( () => new Members() );
	const [ parts ] = useState( newScopeParts );
	const [ group, setGroup ] = useState<Group | null>( null );

	useLayoutEffect( () => {

		const options = Object.fromEntries( Object.entries( { fallback, maxProbesPerMaterial } ).filter( ( [ , v ] ) => v !== undefined ) );
		const made = asComponent( COMPONENT, () => new Group( [ ...members.probes ], options ) );
		members.group = made;
		setGroup( made );
		return () => {

			unbindScope( parts, made );
			members.group = null;
			// The probes are their components' to dispose.
			for ( const probe of [ ...made.probes ] ) made.remove( probe );
			made.dispose();

		};

	}, [ members, parts, fallback, maxProbesPerMaterial ] );

	// What binds to the group waits for its first capture event (one of its probes baked or loaded),
	// as a probe's scope waits for the probe's: bound before, a PBR material would have no envMap.
	const [ ready, setReady ] = useState<Group | null>( null );
	useLayoutEffect( () => {

		if ( ! group ) return;
		if ( members.ready.size > 0 ) setReady( group );
		const onCapture = () => setReady( group );
		group.addEventListener( 'capture', onCapture );
		return () => {

			group.removeEventListener( 'capture', onCapture );
			setReady( ( current ) => current === group ? null : current );

		};

	}, [ group, members ] );

	useImperativeHandle<Group | null, Group | null>( props.ref, () => group, [ group ] );
	const scope = useMemo<ProbeScope>( () => ( { component: COMPONENT, source: ready, ...parts } ), [ ready, parts ] );
	return (
		<GroupContext value={members}>
			<ProbeContext value={scope}>{children}</ProbeContext>
		</GroupContext>
	);

}
