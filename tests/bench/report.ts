// The benchmark's report: per page, each variant's per-round ratios to the page's baseline (and to
// its minimal reference), their median and spread, targets, JSON and an SVG chart.
import { VARIANTS } from './variants.js';
import type { FrameBudget } from '../../examples/ice-cave/budget.js';

/** The clocks a round is timed on: CPU time of the GPU process (SwiftShader's threads), of every browser process, and wall time. */
export type Clock = 'gpu' | 'browser' | 'wall';
export const CLOCKS: Clock[] = [ 'gpu', 'browser', 'wall' ];

/** One variant's rounds on one page: ms per frame on each clock, round by round. */
export interface VariantRounds {
	gpu: number[];
	browser: number[];
	wall: number[];
	budget: FrameBudget;
}

/** A ratio taken round by round (round r of a variant over round r of another on the same page). */
export interface RoundRatio {
	/** Median over the rounds. */
	ratio: number;
	/** Highest minus lowest per-round ratio. */
	spread: number;
	perRound: number[];
	/** Whether the spread is no wider than the gap the ratio claims (|ratio − 1|); if not, the ratio is not reported. */
	measurable: boolean;
}

export interface VariantResult {
	page: string;
	name: string;
	label: string;
	baseline: string;
	/** The clock the ratios are taken on. */
	clock: Clock;
	/** Per round: ms per frame on the run's clock. */
	repetitions: number[];
	medianMs: number;
	wall: number[];
	medianWallMs: number;
	/** The median per-round ratio to the page's baseline, and the same on every clock (to compare their spreads). */
	ratio: number;
	toBaseline: RoundRatio;
	toBaselineByClock: Record<Clock, RoundRatio>;
	/** The minimal reference on the same page and the ratio to it. */
	reference?: string;
	ratioToReference?: number;
	toReference?: RoundRatio;
	toReferenceByClock?: Record<Clock, RoundRatio>;
	budget: FrameBudget;
}

export type Verdict = 'met' | 'not met' | 'undecided';

export interface Target {
	what: string;
	/** The measured ratio the target is about. */
	measured: number;
	spread: number;
	limit: string;
	/** met: the median and half the spread above it within the limit; not met: the median minus half the spread beyond it; else undecided. */
	verdict: Verdict;
	met: boolean;
}

export function median( values: number[] ): number {

	const sorted = [ ...values ].sort( ( a, b ) => a - b );
	const mid = sorted.length >> 1;
	return sorted.length % 2 ? sorted[ mid ] : ( sorted[ mid - 1 ] + sorted[ mid ] ) / 2;

}

export function roundRatio( a: number[], b: number[] ): RoundRatio {

	const perRound = a.map( ( ms, i ) => ms / b[ i ] ).filter( Number.isFinite );
	if ( perRound.length === 0 ) return { ratio: NaN, spread: NaN, perRound, measurable: false };
	const ratio = median( perRound );
	const spread = Math.max( ...perRound ) - Math.min( ...perRound );
	return { ratio, spread, perRound, measurable: spread <= Math.abs( ratio - 1 ) };

}

/** "1.134× (spread 0.021)", or "not measurable: spread 0.210 (median 1.05×)" when the rounds spread wider than the gap. */
export function formatRatio( r: RoundRatio ): string {

	if ( ! Number.isFinite( r.ratio ) ) return '—';
	return r.measurable ? `${r.ratio.toFixed( 3 )}× (spread ${r.spread.toFixed( 3 )})` : `not measurable: spread ${r.spread.toFixed( 3 )} (median ${r.ratio.toFixed( 3 )}×)`;

}

function byClock( a: VariantRounds, b: VariantRounds ): Record<Clock, RoundRatio> {

	return { gpu: roundRatio( a.gpu, b.gpu ), browser: roundRatio( a.browser, b.browser ), wall: roundRatio( a.wall, b.wall ) };

}

/** One page's rows: every variant of it against the page's first variant (and its reference, when on the page). */
export function summarisePage( page: string, order: string[], runs: Map<string, VariantRounds>, clock: Clock ): VariantResult[] {

	const baseline = order[ 0 ];
	return order.map( ( name ) => {

		const v = VARIANTS.find( ( w ) => w.name === name )!;
		const run = runs.get( name )!;
		const toBaselineByClock = byClock( run, runs.get( baseline )! );
		const result: VariantResult = {
			page, name, label: v.label, baseline, clock,
			repetitions: run[ clock ], medianMs: median( run[ clock ] ), wall: run.wall, medianWallMs: median( run.wall ),
			ratio: toBaselineByClock[ clock ].ratio, toBaseline: toBaselineByClock[ clock ], toBaselineByClock,
			budget: run.budget,
		};
		if ( v.reference !== undefined && runs.has( v.reference ) ) {

			const toReferenceByClock = byClock( run, runs.get( v.reference )! );
			result.reference = v.reference;
			result.toReferenceByClock = toReferenceByClock;
			result.toReference = toReferenceByClock[ clock ];
			result.ratioToReference = toReferenceByClock[ clock ].ratio;

		}

		return result;

	} );

}

function verdict( measured: number, spread: number, limit: number, atMost: boolean ): Verdict {

	if ( ! Number.isFinite( measured ) ) return 'undecided';
	const half = Number.isFinite( spread ) ? spread / 2 : Infinity;
	if ( atMost ) return measured + half <= limit ? 'met' : measured - half > limit ? 'not met' : 'undecided';
	return measured - half >= limit ? 'met' : measured + half < limit ? 'not met' : 'undecided';

}

export function targets( results: VariantResult[] ): Target[] {

	const row = ( name: string, page?: string ) => results.find( ( v ) => v.name === name && ( page === undefined || v.page === page ) );
	const ms = ( name: string ) => row( name )?.medianMs ?? NaN;
	type Goal = { what: string; r: RoundRatio | undefined; limit: number; atMost: boolean }
		| { what: string; measured: number; limit: number; atMost: boolean };
	const list: Goal[] = [
		// Issue 19: one probe within a hair of the least its technique can cost, on both entries.
		{ what: 'WebGLRenderer: package reflections ÷ minimal box correction', r: row( 'spheres-package', 'spheres-reflections' )?.toReference, limit: 1.02, atMost: true },
		{ what: 'WebGLRenderer: package + one shadowed light ÷ minimal shadow reference', r: row( 'spheres-package-shadow', 'spheres-shadow' )?.toReference, limit: 1.03, atMost: true },
		{ what: 'WebGPURenderer: package reflections ÷ minimal box correction (TSL)', r: row( 'webgpu-spheres-package', 'webgpu-reflections' )?.toReference, limit: 1.02, atMost: true },
		{ what: 'WebGPURenderer: package + one shadowed light ÷ minimal shadow reference (TSL)', r: row( 'webgpu-spheres-package-shadow', 'webgpu-shadow' )?.toReference, limit: 1.03, atMost: true },
		{ what: 'local reflections vs baseline', r: row( 'local-reflections' )?.toBaseline, limit: 1.05, atMost: true },
		{ what: 'reflections + shadows vs baseline', r: row( 'local-reflections-shadows' )?.toBaseline, limit: 1.10, atMost: true },
		{ what: 'per-frame CubeCamera vs local reflections', measured: ms( 'cube-camera' ) / ms( 'local-reflections' ), limit: 5, atMost: false },
		// Both eyes' reflection passes against one: the extra cost over each baseline (medians across pages).
		{ what: 'stereo reflection cost vs mono (extra over baseline)', measured: ( ms( 'xr-stereo-reflector' ) - ms( 'xr-baseline' ) ) / ( ms( 'stereo-reflector-mono' ) - ms( 'baseline' ) ), limit: 2, atMost: true },
		{ what: 'XR combined vs XR full mirror', r: row( 'xr-combined' ) && row( 'xr-stereo-reflector' ) ? roundRatio( row( 'xr-combined' )!.repetitions, row( 'xr-stereo-reflector' )!.repetitions ) : undefined, limit: 1, atMost: true },
	];
	return list.map( ( t ) => {

		const measured = 'r' in t ? t.r?.ratio ?? NaN : t.measured;
		const spread = 'r' in t ? t.r?.spread ?? NaN : NaN;
		const v = verdict( measured, spread, t.limit, t.atMost );
		return { what: t.what, measured, spread, limit: `${t.atMost ? '≤' : '≥'} ${t.limit}`, verdict: v, met: v === 'met' };

	} ).filter( ( t ) => Number.isFinite( t.measured ) );

}

export interface Comparison {
	what: string;
	ratio: number;
}

/** Ratios of medians across pages (not round by round: say so), the same technique on the two renderers. No target. */
export function comparisons( results: VariantResult[] ): Comparison[] {

	const ms = ( name: string ) => results.find( ( v ) => v.name === name )?.medianMs ?? NaN;
	return [
		{ what: 'WebGPURenderer / WebGLRenderer, plain envMap (medians across pages)', ratio: ms( 'webgpu-spheres-plain' ) / ms( 'spheres-plain' ) },
		{ what: 'WebGPURenderer / WebGLRenderer, package reflections (medians across pages)', ratio: ms( 'webgpu-spheres-package' ) / ms( 'spheres-package' ) },
	].filter( ( c ) => Number.isFinite( c.ratio ) );

}

export function table( results: VariantResult[], clock: Clock ): string {

	const clockName = { gpu: 'GPU-process CPU', browser: 'browser CPU', wall: 'wall' }[ clock ];
	const rows = results.map( ( v ) => {

		const b = v.budget;
		const toBaseline = v.name === v.baseline ? '1' : formatRatio( v.toBaseline );
		const reference = v.toReference ? formatRatio( v.toReference ) : '';
		return `| ${v.page} | ${v.label} | ${v.medianMs.toFixed( 1 )} | ${v.medianWallMs.toFixed( 1 )} | ${toBaseline} | ${reference} | ${b.drawCallsPerEye.toFixed( 1 )} | ${( b.trianglesPerEye / 1000 ).toFixed( 1 )}k | ${b.programs} | ${b.textureMegabytes.toFixed( 1 )} |`;

	} );
	return [
		`| page | variant | median ${clockName} ms / frame | median wall ms / frame | ÷ page baseline (spread) | ÷ minimal reference (spread) | draw calls / eye | triangles / eye | programs | texture MB |`,
		'| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
		...rows,
	].join( '\n' );

}

function escape( text: string ): string {

	return text.replace( /&/g, '&amp;' ).replace( /</g, '&lt;' ).replace( />/g, '&gt;' );

}

/** Horizontal bars of the ratios to each page's baseline, a line at 1×. */
export function chart( results: VariantResult[], title: string ): string {

	const rowHeight = 26, left = 520, barWidth = 380, top = 40;
	const max = Math.max( 2, ...results.map( ( v ) => v.ratio ).filter( Number.isFinite ) );
	const scale = ( x: number ) => left + ( Math.max( 0, x ) / max ) * barWidth;
	const height = top + results.length * rowHeight + 30;
	const bars = results.map( ( v, i ) => {

		const y = top + i * rowHeight;
		const colour = v.name === v.baseline ? '#888' : v.name.includes( 'minimal' ) ? '#5a5'
			: v.name.includes( 'local' ) || v.name.includes( 'combined' ) || v.name.includes( 'stereo' ) || v.name.includes( 'package' ) || v.name.includes( 'group' ) ? '#3a8fd8' : '#d86a3a';
		const reference = v.toReference ? ` (${formatRatio( v.toReference )} of the minimal reference)` : '';
		const ratio = Number.isFinite( v.ratio ) ? v.ratio : 0;
		return `<text x="${left - 8}" y="${y + 16}" text-anchor="end">${escape( `${v.page}: ${v.label}` )}</text>` +
			`<rect x="${left}" y="${y + 4}" width="${( scale( ratio ) - left ).toFixed( 1 )}" height="${rowHeight - 8}" fill="${colour}"/>` +
			`<text x="${( scale( ratio ) + 6 ).toFixed( 1 )}" y="${y + 16}">${ratio.toFixed( 2 )}× ±${( v.toBaseline.spread / 2 ).toFixed( 2 )}${escape( reference )}</text>`;

	} ).join( '\n' );
	const one = scale( 1 ).toFixed( 1 );
	return `<svg xmlns="http://www.w3.org/2000/svg" width="${left + barWidth + 420}" height="${height}" font-family="system-ui, sans-serif" font-size="12">
<rect width="100%" height="100%" fill="#fff"/>
<text x="12" y="22" font-size="14" font-weight="bold">${escape( title )}</text>
${bars}
<line x1="${one}" y1="${top}" x2="${one}" y2="${height - 24}" stroke="#000" stroke-dasharray="3 3"/>
<text x="${one}" y="${height - 8}" text-anchor="middle">1× (the page's baseline)</text>
</svg>
`;

}
