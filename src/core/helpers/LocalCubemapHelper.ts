import {
	BufferGeometry, Color, Float32BufferAttribute, LineBasicMaterial, LineSegments, Mesh, MeshBasicMaterial, Object3D,
	SphereGeometry, Vector3, type Box3, type ColorRepresentation, type CubeTexture, type Matrix4,
} from 'three';
import { assertKnownKeys, describeValue, fail } from '../utils/validation.js';

/** What the helper reads of a probe (a LocalCubemap has all of it). */
export interface LocalCubemapHelperProbe {
	/** C. */
	readonly position: Vector3;
	/** The projection (proxy) box, in the space of boxMatrix. */
	readonly box: Box3;
	readonly boxMatrix: Matrix4;
	/** Where the probe applies, in the same space as the box; absent or null: the box itself. */
	readonly influence?: Box3 | null;
	/** Width of the fade inside the influence box; 0 or absent: no blend zone. */
	readonly blendDistance?: number;
	/** The cubemap the mirror ball shows. */
	readonly texture?: CubeTexture | null;
}

/** A probe group, as far as the helper cares. */
export interface LocalCubemapHelperGroup {
	readonly probes: readonly LocalCubemapHelperProbe[];
}

export interface LocalCubemapHelperOptions {
	/** Colour of the projection boxes. Default yellow. */
	boxColor?: ColorRepresentation;
	/** Colour of the influence boxes. Default cyan. */
	influenceColor?: ColorRepresentation;
	/** Colour of the inner edge of the blend zones (where the weight reaches 1). Default dark cyan. */
	blendColor?: ColorRepresentation;
	/** Colour of the cross at C. Default magenta. */
	centerColor?: ColorRepresentation;
	/** Half-length of the arms of the cross at C, world units. Default 0.15. */
	centerSize?: number;
	/** Radius of a mirror ball at C showing each probe's cubemap; 0 for none. Default 0. */
	mirrorBall?: number;
}

const WHERE = 'LocalCubemapHelper';
const KNOWN_OPTIONS = [ 'boxColor', 'influenceColor', 'blendColor', 'centerColor', 'centerSize', 'mirrorBall' ] as const;

/** Line segments per probe: three boxes of 12 edges and the 3 arms of the cross at C. */
export const HELPER_SEGMENTS_PER_PROBE = 3 * 12 + 3;

/** The 12 edges of a box as pairs of corner indices (corner bit 0: x, bit 1: y, bit 2: z at max). */
const BOX_EDGES = [ 0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7 ];

const _corner = new Vector3();
const _min = new Vector3();
const _max = new Vector3();
const _middle = new Vector3();

/** Writes line vertices (position and colour) one after the other into the attributes' arrays. */
class SegmentWriter {

	private readonly positions: Float32Array;
	private readonly colours: Float32Array;
	private next = 0;

	constructor( positions: Float32Array, colours: Float32Array ) {

		this.positions = positions;
		this.colours = colours;

	}

	vertex( p: Vector3, c: Color ): void {

		const i = this.next * 3;
		this.positions[ i ] = p.x; this.positions[ i + 1 ] = p.y; this.positions[ i + 2 ] = p.z;
		this.colours[ i ] = c.r; this.colours[ i + 1 ] = c.g; this.colours[ i + 2 ] = c.b;
		this.next ++;

	}

	/** The 12 edges of the box from `min` to `max`, in the space of `matrix`. */
	box( min: Vector3, max: Vector3, matrix: Matrix4, c: Color ): void {

		for ( const corner of BOX_EDGES ) {

			_corner.set( corner & 1 ? max.x : min.x, corner & 2 ? max.y : min.y, corner & 4 ? max.z : min.z );
			this.vertex( _corner.applyMatrix4( matrix ), c );

		}

	}

	/** Segments drawn as points at `at`: nothing to see, and the vertex count stays fixed per probe. */
	collapse( segments: number, at: Vector3, c: Color ): void {

		for ( let i = 0; i < segments * 2; i ++ ) this.vertex( at, c );

	}

}

function isProbe( value: unknown ): value is LocalCubemapHelperProbe {

	const p = value as LocalCubemapHelperProbe;
	if ( ! p || typeof p !== 'object' ) return false;
	return p.position?.isVector3 === true && p.box?.isBox3 === true && ( p.boxMatrix as { isMatrix4?: boolean } )?.isMatrix4 === true;

}

/**
 * Draws probes the three.js way (like Box3Helper or CameraHelper): each probe's projection box
 * (yellow), influence box (cyan), the inner edge of its blend zone (dark cyan) and a cross at C
 * (magenta), optionally a small mirror ball at C showing its cubemap. Give it a probe or a group;
 * call `update()` after moving, resizing, adding or removing probes, `dispose()` when done. The
 * lines are in world space: add the helper to the scene itself, not to a moved parent.
 */
export class LocalCubemapHelper extends Object3D {

	readonly isLocalCubemapHelper = true;
	override readonly type: string = 'LocalCubemapHelper';

	/** What the helper shows: one probe or a group. */
	readonly source: LocalCubemapHelperProbe | LocalCubemapHelperGroup;
	readonly lines: LineSegments<BufferGeometry, LineBasicMaterial>;
	/** The mirror balls, one per probe (empty unless the mirrorBall option is set). */
	readonly balls: Mesh<SphereGeometry, MeshBasicMaterial>[] = [];

	private readonly colors: { box: Color; influence: Color; blend: Color; center: Color };
	private readonly centerSize: number;
	private readonly ballRadius: number;
	private ballGeometry: SphereGeometry | null = null;

	constructor( source: LocalCubemapHelperProbe | LocalCubemapHelperGroup, options: LocalCubemapHelperOptions = {} ) {

		super();

		if ( ! isProbe( source ) && ! ( source && Array.isArray( ( source as LocalCubemapHelperGroup ).probes ) ) ) {

			fail( WHERE, `source must be a LocalCubemap or a LocalCubemapGroup, got ${describeValue( source )}` );

		}

		if ( options === null || typeof options !== 'object' ) fail( WHERE, `options must be an object, got ${describeValue( options )}` );
		assertKnownKeys( WHERE, 'options', options, KNOWN_OPTIONS );

		this.source = source;
		this.colors = {
			box: new Color( options.boxColor ?? 0xffff00 ),
			influence: new Color( options.influenceColor ?? 0x00ffff ),
			blend: new Color( options.blendColor ?? 0x008888 ),
			center: new Color( options.centerColor ?? 0xff00ff ),
		};
		this.centerSize = options.centerSize ?? 0.15;
		if ( ! ( this.centerSize > 0 ) || ! Number.isFinite( this.centerSize ) ) {

			fail( WHERE, `centerSize must be a positive number, got ${describeValue( options.centerSize )}` );

		}

		this.ballRadius = options.mirrorBall ?? 0;
		if ( ! ( this.ballRadius >= 0 ) || ! Number.isFinite( this.ballRadius ) ) {

			fail( WHERE, `mirrorBall must be a radius >= 0, got ${describeValue( options.mirrorBall )}` );

		}


		this.lines = new LineSegments( new BufferGeometry(), new LineBasicMaterial( { vertexColors: true, toneMapped: false } ) );
		this.lines.name = 'LocalCubemapHelper.lines';
		this.add( this.lines );

		// World-space lines: the helper itself stays at the origin.
		this.matrixAutoUpdate = false;
		this.update();

	}

	/** The probes shown, in order. */
	get probes(): readonly LocalCubemapHelperProbe[] {

		return isProbe( this.source ) ? [ this.source ] : ( this.source as LocalCubemapHelperGroup ).probes;

	}

	/** Redraws from the probes' current state (also after probes were added or removed). */
	update(): this {

		const probes = this.probes;
		const lines = this.lineAttributes( probes.length * HELPER_SEGMENTS_PER_PROBE * 2 );
		const writer = new SegmentWriter( lines.position.array as Float32Array, lines.color.array as Float32Array );
		for ( const probe of probes ) {

			if ( ! isProbe( probe ) ) fail( WHERE, `update(): every probe needs position, box and boxMatrix, got ${describeValue( probe )}` );
			this.writeProbe( writer, probe );

		}

		lines.position.needsUpdate = true;
		lines.color.needsUpdate = true;
		this.lines.geometry.computeBoundingSphere();
		this.updateBalls( probes );
		this.updateMatrixWorld( true );
		return this;

	}

	/** The line geometry's position and colour attributes, remade when the vertex count changes. */
	private lineAttributes( vertexCount: number ): { position: Float32BufferAttribute; color: Float32BufferAttribute } {

		const geometry = this.lines.geometry;
		const position = geometry.getAttribute( 'position' ) as Float32BufferAttribute | undefined;
		const color = geometry.getAttribute( 'color' ) as Float32BufferAttribute | undefined;
		if ( position && color && position.count === vertexCount ) return { position, color };

		const lines = {
			position: new Float32BufferAttribute( new Float32Array( vertexCount * 3 ), 3 ),
			color: new Float32BufferAttribute( new Float32Array( vertexCount * 3 ), 3 ),
		};
		geometry.setAttribute( 'position', lines.position );
		geometry.setAttribute( 'color', lines.color );
		return lines;

	}

	/** One probe's HELPER_SEGMENTS_PER_PROBE segments: projection box, influence box, blend zone, cross at C. */
	private writeProbe( writer: SegmentWriter, probe: LocalCubemapHelperProbe ): void {

		const { colors } = this;
		writer.box( probe.box.min, probe.box.max, probe.boxMatrix, colors.box );

		// No influence box of its own: it is the box (drawn once, in the box colour).
		const influence = probe.influence ?? probe.box;
		if ( influence === probe.box ) writer.collapse( 12, probe.position, colors.box );
		else writer.box( influence.min, influence.max, probe.boxMatrix, colors.influence );

		// The blend zone's inner edge; an axis thinner than twice the blend distance collapses to its middle.
		const blend = probe.blendDistance ?? 0;
		if ( blend > 0 ) {

			_middle.copy( influence.min ).add( influence.max ).multiplyScalar( 0.5 );
			_min.copy( influence.min ).addScalar( blend ).min( _middle );
			_max.copy( influence.max ).subScalar( blend ).max( _middle );
			writer.box( _min, _max, probe.boxMatrix, colors.blend );

		} else {

			writer.collapse( 12, probe.position, colors.box );

		}

		for ( let axis = 0; axis < 3; axis ++ ) {

			const at = probe.position.getComponent( axis );
			writer.vertex( _corner.copy( probe.position ).setComponent( axis, at - this.centerSize ), colors.center );
			writer.vertex( _corner.copy( probe.position ).setComponent( axis, at + this.centerSize ), colors.center );

		}

	}

	private updateBalls( probes: readonly LocalCubemapHelperProbe[] ): void {

		if ( this.ballRadius === 0 ) return;
		const geometry = this.ballGeometry ??= new SphereGeometry( this.ballRadius, 32, 16 );
		while ( this.balls.length > probes.length ) {

			const ball = this.balls.pop()!;
			this.remove( ball );
			ball.material.dispose();

		}

		while ( this.balls.length < probes.length ) {

			const ball = new Mesh( geometry, new MeshBasicMaterial() );
			ball.name = 'LocalCubemapHelper.mirrorBall';
			this.balls.push( ball );
			this.add( ball );

		}

		probes.forEach( ( probe, i ) => {

			const ball = this.balls[ i ];
			ball.position.copy( probe.position );
			const envMap = probe.texture ?? null;
			if ( ball.material.envMap !== envMap ) {

				ball.material.envMap = envMap;
				// No cubemap yet: a grey ball rather than a white one pretending to reflect.
				ball.material.color.set( envMap ? 0xffffff : 0x808080 );
				ball.material.needsUpdate = true;

			}

		} );

	}

	/** Frees the helper's geometry and materials (not the probes' textures). */
	dispose(): void {

		this.lines.geometry.dispose();
		this.lines.material.dispose();
		for ( const ball of this.balls ) {

			this.remove( ball );
			ball.material.dispose();

		}

		this.balls.length = 0;
		this.ballGeometry?.dispose();
		this.ballGeometry = null;

	}

}
