// The benchmark's report: medians, ratios to each variant's baseline, targets, JSON and an SVG chart.
import { VARIANTS } from './variants.js';
import type { FrameBudget } from '../../examples/ice-cave/budget.js';

export interface VariantResult {
	name: string;
	label: string;
	baseline: string;
	/** Per round: ms per frame on the run's clock (CPU time of the browser's processes, or wall time). */
	repetitions: number[];
	medianMs: number;
	/** Per round: wall-clock ms per frame, whatever the clock. */
	wall: number[];
	medianWallMs: number;
	/** Median ms over the baseline's median ms. */
	ratio: number;
	/** Lowest and highest per-round ratio (round r's ms over the baseline's ms in round r): the spread. */
	ratioRange: [ number, number ];
	/** The minimal reference (spheres scene) and the ratio of the medians to it, with its per-round spread. */
	reference?: string;
	ratioToReference?: number;
	referenceRange?: [ number, number ];
	/** The demo's budget for this variant (one frame, every pass counted). */
	budget: FrameBudget;
}

export interface Target {
	what: string;
	/** The measured ratio the target is about. */
	measured: number;
	limit: string;
	met: boolean;
}

export function median( values: number[] ): number {

	const sorted = [ ...values ].sort( ( a, b ) => a - b );
	const mid = sorted.length >> 1;
	return sorted.length % 2 ? sorted[ mid ] : ( sorted[ mid - 1 ] + sorted[ mid ] ) / 2;

}

/** Min and max of a / b taken round by round (the rounds interleave, so round r of both ran side by side). */
function perRoundRange( a: number[], b: number[] ): [ number, number ] {

	const ratios = a.map( ( ms, i ) => ms / b[ i ] ).filter( Number.isFinite );
	return ratios.length ? [ Math.min( ...ratios ), Math.max( ...ratios ) ] : [ NaN, NaN ];

}

export function summarise( runs: Map<string, { repetitions: number[]; wall: number[]; budget: FrameBudget }> ): VariantResult[] {

	const medians = new Map( [ ...runs ].map( ( [ name, r ] ) => [ name, median( r.repetitions ) ] ) );
	return VARIANTS.filter( ( v ) => runs.has( v.name ) ).map( ( v ) => {

		const run = runs.get( v.name )!;
		const medianMs = medians.get( v.name )!;
		const result: VariantResult = {
			name: v.name, label: v.label, baseline: v.baseline, repetitions: run.repetitions, medianMs, wall: run.wall,
			medianWallMs: median( run.wall ),
			ratio: medianMs / medians.get( v.baseline )!,
			ratioRange: perRoundRange( run.repetitions, runs.get( v.baseline )!.repetitions ),
			budget: run.budget,
		};
		const reference = v.reference !== undefined ? runs.get( v.reference ) : undefined;
		if ( reference ) {

			result.reference = v.reference;
			result.ratioToReference = medianMs / medians.get( v.reference! )!;
			result.referenceRange = perRoundRange( run.repetitions, reference.repetitions );

		}

		return result;

	} );

}

export function targets( results: VariantResult[] ): Target[] {

	const r = ( name: string ) => results.find( ( v ) => v.name === name )?.ratio ?? NaN;
	const ms = ( name: string ) => results.find( ( v ) => v.name === name )?.medianMs ?? NaN;
	const toReference = ( name: string ) => results.find( ( v ) => v.name === name )?.ratioToReference ?? NaN;
	const list: Target[] = [
		// Issue 11: the package within a hair of the least its technique can cost.
		{ what: 'spheres: package reflections vs the minimal box correction', measured: toReference( 'spheres-package' ), limit: '≤ 1.02',
			met: toReference( 'spheres-package' ) <= 1.02 },
		{ what: 'spheres: package reflections + shadowed light vs the minimal references', measured: toReference( 'spheres-package-shadow' ),
			limit: '≤ 1.03', met: toReference( 'spheres-package-shadow' ) <= 1.03 },
		{ what: 'local reflections vs baseline', measured: r( 'local-reflections' ), limit: '≤ 1.05', met: r( 'local-reflections' ) <= 1.05 },
		{ what: 'reflections + shadows vs baseline', measured: r( 'local-reflections-shadows' ), limit: '≤ 1.10',
			met: r( 'local-reflections-shadows' ) <= 1.10 },
		{ what: 'per-frame CubeCamera vs local reflections', measured: ms( 'cube-camera' ) / ms( 'local-reflections' ), limit: '≥ 5',
			met: ms( 'cube-camera' ) / ms( 'local-reflections' ) >= 5 },
		// Both eyes' reflection passes against one: the extra cost over each baseline.
		{ what: 'stereo reflection cost vs mono (extra over baseline)',
			measured: ( ms( 'xr-stereo-reflector' ) - ms( 'xr-baseline' ) ) / ( ms( 'stereo-reflector-mono' ) - ms( 'baseline' ) ), limit: '≤ 2',
			met: ( ms( 'xr-stereo-reflector' ) - ms( 'xr-baseline' ) ) / ( ms( 'stereo-reflector-mono' ) - ms( 'baseline' ) ) <= 2 },
		{ what: 'XR combined vs XR full mirror', measured: ms( 'xr-combined' ) / ms( 'xr-stereo-reflector' ), limit: '< 1',
			met: ms( 'xr-combined' ) / ms( 'xr-stereo-reflector' ) < 1 },
	];
	return list;

}

export interface Comparison {
	what: string;
	ratio: number;
}

/**
 * Ratios across variants that the rows do not show by themselves: the same technique on the two renderers. No target: what they are, side
 * by side.
 */
export function comparisons( results: VariantResult[] ): Comparison[] {

	const ms = ( name: string ) => results.find( ( v ) => v.name === name )?.medianMs ?? NaN;
	return [
		{ what: 'WebGLRenderer: package reflections / plain envMap', ratio: ms( 'spheres-package' ) / ms( 'spheres-plain' ) },
		{ what: 'WebGPURenderer (WebGL2): package reflections / plain envMap',
			ratio: ms( 'webgpu-spheres-package' ) / ms( 'webgpu-spheres-plain' ) },
		{ what: 'WebGPURenderer / WebGLRenderer, plain envMap', ratio: ms( 'webgpu-spheres-plain' ) / ms( 'spheres-plain' ) },
		{ what: 'WebGPURenderer / WebGLRenderer, package reflections', ratio: ms( 'webgpu-spheres-package' ) / ms( 'spheres-package' ) },
		{ what: 'WebGPURenderer package reflections / WebGLRenderer minimal box correction',
			ratio: ms( 'webgpu-spheres-package' ) / ms( 'spheres-minimal' ) },
	].filter( ( c ) => Number.isFinite( c.ratio ) );

}

export function table( results: VariantResult[], clock: 'cpu' | 'wall' ): string {

	const rows = results.map( ( v ) => {

		const b = v.budget;
		const of = v.name.startsWith( 'webgpu-' ) ? ' (of the same on WebGLRenderer)' : v.baseline === 'baseline' ? ''
			: v.baseline === 'xr-baseline' ? ' (of XR baseline)' : v.baseline === 'spheres-package' ? ' (of one probe)' : ' (of plain envMap)';
		const range = ( r: [ number, number ] ) => `${r[ 0 ].toFixed( 3 )}–${r[ 1 ].toFixed( 3 )}`;
		const reference = v.ratioToReference !== undefined ? `${v.ratioToReference.toFixed( 3 )}× (${range( v.referenceRange! )})` : '';
		return `| ${v.label} | ${v.medianMs.toFixed( 1 )} | ${v.medianWallMs.toFixed( 1 )} | ${v.ratio.toFixed( 3 )}×${of} | ` +
			`${range( v.ratioRange )} | ${reference} | ${b.drawCallsPerEye.toFixed( 1 )} | ${( b.trianglesPerEye / 1000 ).toFixed( 1 )}k | ` +
				`${b.programs} | ${b.textureMegabytes.toFixed( 1 )} | ${b.shadowMaps} | ${b.cubemapsRenderedPerFrame} |`;

	} );
	return [
		`| variant | median ${clock === 'cpu' ? 'CPU' : 'wall'} ms / frame | median wall ms / frame | ratio | per-round ratios | ratio to ` +
			'minimal reference (per-round) | draw calls / eye | triangles / eye | programs | texture MB | shadow maps | cubemaps / frame |',
		'| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
		...rows,
	].join( '\n' );

}

function escape( text: string ): string {

	return text.replace( /&/g, '&amp;' ).replace( /</g, '&lt;' ).replace( />/g, '&gt;' );

}

/** Horizontal bars of the ratios, a line at 1×. */
export function chart( results: VariantResult[], title: string ): string {

	const rowHeight = 26, left = 420, barWidth = 380, top = 40;
	const max = Math.max( 2, ...results.map( ( v ) => v.ratio ) );
	const scale = ( x: number ) => left + ( x / max ) * barWidth;
	const height = top + results.length * rowHeight + 30;
	const bars = results.map( ( v, i ) => {

		const y = top + i * rowHeight;
		const colour = v.name.includes( 'local' ) || v.name.includes( 'combined' ) || v.name.includes( 'stereo' )
			|| v.name.includes( 'package' ) ? '#3a8fd8'
			: v.name.includes( 'baseline' ) || v.name === 'spheres-plain' ? '#888' : v.name.includes( 'minimal' ) ? '#5a5' : '#d86a3a';
		const reference = v.ratioToReference !== undefined ? ` (${v.ratioToReference.toFixed( 3 )}× of the minimal reference)` : '';
		return `<text x="${left - 8}" y="${y + 16}" text-anchor="end">${escape( v.label )}</text>` +
			`<rect x="${left}" y="${y + 4}" width="${( scale( v.ratio ) - left ).toFixed( 1 )}" height="${rowHeight - 8}" fill="${colour}"/>` +
			`<text x="${( scale( v.ratio ) + 6 ).toFixed( 1 )}" y="${y + 16}">${v.ratio.toFixed( 2 )}×${escape( reference )}</text>`;

	} ).join( '\n' );
	const one = scale( 1 ).toFixed( 1 );
	return `<svg xmlns="http://www.w3.org/2000/svg" width="${left + barWidth + 280}" height="${height}" font-family="system-ui, sans-serif" font-size="12">
<rect width="100%" height="100%" fill="#fff"/>
<text x="12" y="22" font-size="14" font-weight="bold">${escape( title )}</text>
${bars}
<line x1="${one}" y1="${top}" x2="${one}" y2="${height - 24}" stroke="#000" stroke-dasharray="3 3"/>
<text x="${one}" y="${height - 8}" text-anchor="middle">1× (baseline)</text>
</svg>
`;

}
