// User docs (README.md, docs/*.md, CONTRIBUTING.md, CHANGELOG.md) speak to users: no notes about how
// the work was done (time, sessions, helpers, branches, merges, commit hashes). The matcher is run on
// samples it must catch and on legitimate wording it must let through, so it can fail.
import { readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve( import.meta.dirname, '../..' );

/** What counts as a note about the work, each with a name for the failure message. */
const WORK_NOTES: Array<[ string, RegExp ]> = [
	[ 'time as a reason', /\b(?:for lack of time|lack of time|no time|out of time|not enough time)\b|\(time\)|: time\)/i ],
	[ 'a session of work', /(?<!(?:XR|VR|emulated|immersive|iwer)\b[^.]{0,30})\bsessions?\b/i ],
	[ 'helpers (who did the work)', /\bhelpers\b(?!\/)|\b(?:another|other|by a|each|every|the \w+) helper\b(?! (?:on|with|draws|shows))/i ],
	[ 'a branch', /\bbranch(?:es)?\b(?!-free|less)|\bwgpufx\b|\bcore-move\b|\bmain's\b/i ],
	[ 'a merge', /\bmerg(?:e|ed|ing)\b/i ],
	[ 'a commit hash', /(?<![\w#])(?=[0-9a-f]*[a-f])(?=[0-9a-f]*\d)[0-9a-f]{7,40}(?![\w])/ ],
	[ 'an issue number', /\bissue \d+\b/i ],
	[ 'the report or the lead', /\bthe report\b|\bthe lead\b|\bfrom here\b/i ],
	[ 'first person', /(?<![\w`'])I (?:wrote|did|tried|measured|found|ran|added|left)\b/ ],
];

/** Every work note in `text`: its kind, line and the words matched (a note may wrap across lines). */
export function workNotes( text: string ): Array<{ kind: string; line: number; match: string }> {

	const flat = text.replace( /\n/g, ' ' );
	const found: Array<{ kind: string; line: number; match: string }> = [];
	for ( const [ kind, pattern ] of WORK_NOTES ) {

		for ( const match of flat.matchAll( new RegExp( pattern.source, pattern.flags + 'g' ) ) ) {

			found.push( { kind, line: text.slice( 0, match.index ).split( '\n' ).length, match: match[ 0 ] } );

		}

	}

	return found;

}

function userDocs(): string[] {

	const docs = readdirSync( resolve( ROOT, 'docs' ) ).filter( ( name ) => name.endsWith( '.md' ) ).map( ( name ) => `docs/${name}` );
	return [ 'README.md', 'CONTRIBUTING.md', 'CHANGELOG.md', ...docs ];

}

describe( 'the user docs', () => {

	it( 'carry no notes about how the work was done', () => {

		const files = userDocs();
		expect( files.length ).toBeGreaterThan( 8 );
		const notes = files.flatMap( ( file ) => workNotes( readFileSync( resolve( ROOT, file ), 'utf8' ) )
			.map( ( n ) => `${file}:${n.line} ${n.kind}: "${n.match}"` ) );
		expect( notes ).toEqual( [] );

	} );

	it( 'the matcher catches each kind of note (negative control)', () => {

		const samples: Array<[ string, string ]> = [
			[ 'not built for lack of time; bind one probe', 'time as a reason' ],
			[ 'no browser test of the fallback on WebGPU (time)', 'time as a reason' ],
			[ 'the tests are not: time)', 'time as a reason' ],
			[ 'the machine was shared by ~5 sessions', 'a session of work' ],
			[ 'arrived at the end of this session', 'a session of work' ],
			[ 'another helper wrote the shaders', 'helpers (who did the work)' ],
			[ 'eight helpers share the machine', 'helpers (who did the work)' ],
			[ 'those are wgpufx\'s', 'a branch' ],
			[ 'on the probes branch', 'a branch' ],
			[ 'as main\'s change does', 'a branch' ],
			[ 'Group shadows arrived with the merge of `probes`', 'a merge' ],
			[ 'as f7e38a8 does for WebGL', 'a commit hash' ],
			[ 'fixed in 25f268e1c0ffee', 'a commit hash' ],
			[ 'Targets (issue 11): within 1.02×', 'an issue number' ],
			[ 'see the report for the runs', 'the report or the lead' ],
			[ 'I wrote none for this section', 'first person' ],
		];
		for ( const [ sample, kind ] of samples ) expect( workNotes( sample ).map( ( n ) => n.kind ), sample ).toContain( kind );

	} );

	it( 'the matcher lets legitimate wording through', () => {

		const clean = [
			'In a WebXR session that grants multiview, and in 20 XR sessions without leaks.',
			'The emulated session renders 3 more frames; the immersive-vr session ends.',
			'`LocalCubemapHelper` is a three.js-style helper; the helper on a toggle draws the boxes.',
			'const walls = [ 0xcc3333, 0x33cc33, 0xeeeeee ]; tint: \'#d4ecff\'; color 0x7F7F7F.',
			'branch-free selection of the light; 1024² at 2026-12-13; 4 096 random points; 1e-4.',
			'See `src/core/helpers/` and the validation in `src/core/utils/`.',
		];
		for ( const text of clean ) expect( workNotes( text ), text ).toEqual( [] );

	} );

} );
