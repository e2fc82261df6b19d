// A slow scripted fly-through of the cave, and the fixed views the README and the tests use.
// The camera's place is a function of time alone: a test that gives the time gets the same frame.
import { CatmullRomCurve3, Vector3 } from 'three';

/** One lap, seconds: slow enough to look at the walls, the shafts and the pool on the way. */
export const TOUR_SECONDS = 90;

// Eye positions round the cave, clear of the statue, the crystal clusters and the walls.
const eyes = new CatmullRomCurve3( [
	new Vector3( - 3.8, 1.7, 3.2 ),
	new Vector3( - 4.3, 1.4, - 0.2 ),
	new Vector3( - 2.6, 1.9, - 3.3 ),
	new Vector3( 1.9, 2.2, - 3.2 ),
	new Vector3( 4.3, 1.6, - 0.6 ),
	new Vector3( 3.7, 1.2, 2.9 ),
	new Vector3( - 1.2, 1.6, 3.7 ),
], true, 'centripetal' );

// What the eye looks at meanwhile: the statue, the pool, the shafts, in turn.
const targets = new CatmullRomCurve3( [
	new Vector3( 1.0, 0.7, - 0.4 ),
	new Vector3( 0.6, 1.1, - 1.7 ),
	new Vector3( 1.3, 0.3, 1.5 ),
	new Vector3( 0.3, 2.4, - 0.4 ),
	new Vector3( - 1.0, 0.8, 0.2 ),
	new Vector3( 0.6, 1.2, - 1.7 ),
	new Vector3( 1.3, 0.1, 1.5 ),
], true, 'centripetal' );

/** The tour's camera at `time` seconds: writes the eye position and the point it looks at. */
export function tourPose( time: number, position: Vector3, target: Vector3 ): void {

	const u = ( ( time / TOUR_SECONDS ) % 1 + 1 ) % 1;
	eyes.getPointAt( u, position );
	targets.getPointAt( u, target );

}

/** Fixed views (?view=name): the first picture and the README's strip of three. */
export const VIEWS: Record<string, { position: Vector3; target: Vector3; time: number }> = {
	/** The frozen pool: the walls, the statue and the moving things in it. */
	pool: { position: new Vector3( 2.6, 0.9, 4.3 ), target: new Vector3( 0.9, 0.2, 0.6 ), time: 2 },
	/** The ice statue in the sun, the cave behind it. */
	statue: { position: new Vector3( - 1.4, 1.5, 0.9 ), target: new Vector3( 0.6, 1.1, - 1.7 ), time: 5.9 }, // the shard out of the way
	/** The sunlit floor under the shafts: sharp near the opening, soft far away. */
	floor: { position: new Vector3( - 3.0, 2.6, 1.8 ), target: new Vector3( 0.4, 0.4, - 0.4 ), time: 0 },
};
