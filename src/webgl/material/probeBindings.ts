import type { Material } from 'three';
import { reportUnbound } from '../../core/probe/disposeWarning.js';
import type { LocalCubemap } from '../probe/LocalCubemap.js';

/** What a binding does when its probe dispatches an event. */
export interface ProbeEventHandlers {
	captured( material: Material ): void;
	updated( material: Material ): void;
	disposed( material: Material ): void;
}

/** The materials bound to one probe, and the one pair of listeners that serves them all. */
interface ProbeListeners {
	materials: Set<Material>;
	onCapture: () => void;
	onUpdate: () => void;
	onDispose: () => void;
}

const listeners = new WeakMap<LocalCubemap, ProbeListeners>();

/**
 * Listens to the probe for this material: after each capture the material refreshes its own envMap,
 * after each update its box define;
 * when the probe is disposed under it, it is unbound (one warning per probe: src/core/probe/disposeWarning.ts).
 */
export function bindToProbe( probe: LocalCubemap, material: Material, handlers: ProbeEventHandlers ): void {

	let entry = listeners.get( probe );
	if ( ! entry ) {

		const materials = new Set<Material>();
		entry = {
			materials,
			onCapture: () => {

				for ( const m of [ ...materials ] ) handlers.captured( m );

			},
			onUpdate: () => {

				for ( const m of materials ) handlers.updated( m );

			},
			onDispose: () => {

				for ( const m of [ ...materials ] ) {

					reportUnbound( probe, m );
					handlers.disposed( m );

				}

			},
		};
		listeners.set( probe, entry );
		probe.addEventListener( 'capture', entry.onCapture );
		probe.addEventListener( 'update', entry.onUpdate );
		probe.addEventListener( 'dispose', entry.onDispose );

	}

	entry.materials.add( material );

}

/** Stops listening for this material; the probe's listeners go with its last material. */
export function unbindFromProbe( probe: LocalCubemap, material: Material ): void {

	const entry = listeners.get( probe );
	if ( ! entry || ! entry.materials.delete( material ) ) return;
	if ( entry.materials.size > 0 ) return;
	probe.removeEventListener( 'capture', entry.onCapture );
	probe.removeEventListener( 'update', entry.onUpdate );
	probe.removeEventListener( 'dispose', entry.onDispose );
	listeners.delete( probe );

}

/** How many materials are bound to the probe (for tests and diagnostics). */
export function boundMaterialCount( probe: LocalCubemap ): number {

	return listeners.get( probe )?.materials.size ?? 0;

}
