import { createContext, useContext } from 'react';
import type { Material } from 'three';
import { removeLocalCubemap, getLocalCubemap, type LocalCubemap, type LocalCubemapGroup } from '../index.js';

/** What a `<LocalCubemap>` or `<LocalCubemapGroup>` gives the materials, reflectors and helpers inside it. */
export interface ProbeScope {
	/** The component that provides it (for the errors of what uses it). */
	readonly component: string;
	/** The probe or group to bind to; null until it has a cubemap (made after the first render, baked at the first frame). */
	readonly source: LocalCubemap | LocalCubemapGroup | null;
	/** Materials bound through this scope, and whether the probe's own capture sees them. */
	readonly bound: Map<Material, { captured: boolean }>;
	/** What else uses the source (a combined-mode reflector): each lets go of it before the provider disposes of it. */
	readonly users: Set<( source: LocalCubemap | LocalCubemapGroup ) => void>;
}

export const ProbeContext = createContext<ProbeScope | null>( null );

/** A `<LocalCubemapGroup>`'s side of its probes: each `<LocalCubemap>` inside joins while it lives. */
export interface GroupMembers {
	/** `ready`: the probe has its cubemap already (loaded, or a texture given): the group need not wait for a bake. */
	join( probe: LocalCubemap, ready?: boolean ): void;
	leave( probe: LocalCubemap ): void;
}

export const GroupContext = createContext<GroupMembers | null>( null );

/** The nearest probe scope, or null. */
export function useProbeScope(): ProbeScope | null {

	return useContext( ProbeContext );

}

/** A provider's scope's parts that outlive its source (the probe or group is made again when its options change). */
export function newScopeParts(): Pick<ProbeScope, 'bound' | 'users'> {

	return { bound: new Map(), users: new Set() };

}

/**
 * Unbinds what the scope bound to `source`, before the provider disposes of it: the main entry
 * would unbind them too, with a warning for a probe disposed while in use. (React cleans a
 * parent up before its children: the provider goes first.)
 */
export function unbindScope( scope: Pick<ProbeScope, 'bound' | 'users'>, source: LocalCubemap | LocalCubemapGroup ): void {

	for ( const material of scope.bound.keys() ) if ( getLocalCubemap( material ) === source ) removeLocalCubemap( material );
	for ( const user of scope.users ) user( source );

}
