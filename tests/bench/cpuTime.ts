// CPU time of the browser's processes, read from Linux /proc. On a shared machine, wall-clock
// frame times swing with everybody else's load; the CPU time SwiftShader spends drawing a frame
// swings far less, so the ratios are taken from it wherever /proc exists.
import { existsSync, readdirSync, readFileSync } from 'node:fs';

export const HAS_PROC = existsSync( '/proc/self/task' );

/** PIDs of every process below `root` (Chromium's browser, GPU and renderer processes under this worker). */
export function descendants( root: number ): number[] {

	const children = new Map<number, number[]>();
	for ( const entry of readdirSync( '/proc' ) ) {

		if ( ! /^\d+$/.test( entry ) ) continue;
		let stat: string;
		try {

			stat = readFileSync( `/proc/${entry}/stat`, 'utf8' );

		} catch {

			continue; // gone meanwhile

		}

		// "pid (comm) state ppid ...": comm may hold spaces and parentheses.
		const ppid = Number( stat.slice( stat.lastIndexOf( ')' ) + 2 ).split( ' ' )[ 1 ] );
		const list = children.get( ppid ) ?? [];
		list.push( Number( entry ) );
		children.set( ppid, list );

	}

	const out: number[] = [];
	const stack = [ root ];
	while ( stack.length ) {

		for ( const child of children.get( stack.pop()! ) ?? [] ) {

			out.push( child );
			stack.push( child );

		}

	}

	return out;

}

/** Nanoseconds on a CPU so far, summed over every thread of these processes (schedstat: exact, not in ticks). */
export function cpuNanoseconds( pids: number[] ): number {

	let total = 0;
	for ( const pid of pids ) {

		let tasks: string[];
		try {

			tasks = readdirSync( `/proc/${pid}/task` );

		} catch {

			continue;

		}

		for ( const task of tasks ) {

			try {

				total += Number( readFileSync( `/proc/${pid}/task/${task}/schedstat`, 'utf8' ).split( ' ' )[ 0 ] );

			} catch {

				// thread ended meanwhile

			}

		}

	}

	return total;

}

/** The Chromium GPU process among `pids` (where SwiftShader draws), or null. */
export function gpuProcess( pids: number[] ): number | null {

	for ( const pid of pids ) {

		try {

			if ( readFileSync( `/proc/${pid}/cmdline`, 'utf8' ).includes( '--type=gpu-process' ) ) return pid;

		} catch {

			// gone meanwhile

		}

	}

	return null;

}
