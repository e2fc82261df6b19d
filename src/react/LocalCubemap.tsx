import { use, useContext, useImperativeHandle, useLayoutEffect, useMemo, useRef, useState, type ReactNode, type Ref } from 'react';
import { useFrame, useThree } from '@react-three/fiber';
import type { CubeTexture, Group, Layers, Material, Matrix4, Mesh, Object3D, TextureDataType, WebGLCubeRenderTarget } from 'three';
import { LocalCubemap as Probe, type LocalCubemapOptions } from '../index.js';
import { GroupContext, ProbeContext, newScopeParts, unbindScope, type ProbeScope } from './context.js';
import { claimProbe, loadProbe } from './loadedProbes.js';
import { asComponent, checkFrames, sameValue, tag, toBox, toVector, useInsideCanvas, type BoxProp, type VectorProp } from './props.js';
import { describeValue, fail } from '../core/utils/validation.js';

const COMPONENT = 'LocalCubemap';

export interface LocalCubemapProps {
	/** C, where the cubemap is baked (`LocalCubemapOptions.position`); a Vector3 or `[ x, y, z ]`. */
	position?: VectorProp;
	/** The proxy box: a Box3 or `[ min, max ]`. */
	box?: BoxProp;
	boxMatrix?: Matrix4;
	/** Face size of the cubemap. Default 256. A change makes a new probe. */
	resolution?: number;
	/** Texel type. Default HalfFloatType. A change makes a new probe. */
	type?: TextureDataType;
	/** A cubemap made elsewhere. A change makes a new probe. */
	texture?: CubeTexture | WebGLCubeRenderTarget;
	near?: number;
	far?: number;
	/** In a `<LocalCubemapGroup>`: where the probe applies, the fade's width, the blend order. */
	influence?: BoxProp;
	blendDistance?: number;
	priority?: number;
	/** The probe's distanceRoughness (0 to 1). */
	distanceRoughness?: number;
	/**
	 * What the capture sees. Without it the capture sees the children only (the static shell);
	 * with it, the whole scene on these layers (`capture( renderer, scene, { layers } )`).
	 */
	layers?: Layers;
	/** capture()'s bounces. Default 1. */
	bounces?: number;
	/**
	 * How many frames bake: 1 (default) bakes once, at the first frame after mount and after a
	 * change of what the capture depends on; Infinity every frame; 0 never (bake through the ref).
	 * With `files`, default 0.
	 */
	frames?: number;
	/** The URL of a baked probe's JSON (`toFiles()`): loaded instead of captured, suspending until it is (`<Suspense>`). */
	files?: string;
	/** The static shell (captured), and the things that bind to the probe. */
	children?: ReactNode;
	/** The probe (the main entry's LocalCubemap). */
	ref?: Ref<Probe | null>;
}

/** The options a probe is made with: a change of any makes a new probe. */
type MadeWith = Pick<LocalCubemapOptions, 'resolution' | 'type' | 'texture' | 'near' | 'far'>;
/** What a probe takes after it is made (then update()). */
interface Shape {
	position: LocalCubemapOptions[ 'position' ] | undefined;
	box: LocalCubemapOptions[ 'box' ] | undefined;
	boxMatrix: Matrix4 | undefined;
	influence: LocalCubemapOptions[ 'influence' ] | undefined;
	blendDistance: number | undefined;
	priority: number | undefined;
}

/** Drops the options left undefined, so the probe's defaults apply. */
function defined<T extends object>( options: T ): Partial<T> {

	return Object.fromEntries( Object.entries( options ).filter( ( [ , value ] ) => value !== undefined ) ) as Partial<T>;

}

/** A copy of the shape's values, to tell a later render's from (a Vector3 changed in place included). */
function snapshot( shape: Shape ): Shape {

	return {
		position: shape.position?.clone?.(), box: shape.box?.clone?.(), boxMatrix: shape.boxMatrix?.clone?.(),
		influence: shape.influence?.clone?.(), blendDistance: shape.blendDistance, priority: shape.priority,
	};

}

/**
 * Puts the props' shape on a probe and refreshes its uniforms (moving C moves the correction;
 * no recompile). A loaded probe keeps what its file says where a prop is left out.
 */
function reshape( probe: Probe, shape: Shape, loaded: boolean ): void {

	asComponent( COMPONENT, () => {

		if ( shape.position ) probe.position.copy( shape.position );
		if ( shape.box ) probe.box.copy( shape.box );
		if ( shape.boxMatrix ) probe.boxMatrix.copy( shape.boxMatrix );
		if ( shape.influence || ! loaded ) probe.influence = shape.influence ?? null;
		if ( shape.blendDistance !== undefined ) probe.blendDistance = shape.blendDistance;
		if ( shape.priority !== undefined ) probe.priority = shape.priority;
		probe.update();

	} );

}

/** Bakes `probe` from `root`, with the meshes whose materials bind to it (unless they asked to be captured) hidden. */
function bake( probe: Probe, renderer: Parameters<Probe[ 'capture' ]>[ 0 ], root: Object3D, bound: ProbeScope[ 'bound' ],
	options: { layers?: Layers; bounces?: number } ): void {

	const hidden: Object3D[] = [];
	root.traverseVisible( ( object ) => {

		const material = ( object as Mesh ).material as Material | Material[] | undefined;
		const materials = Array.isArray( material ) ? material : material ? [ material ] : [];
		if ( materials.some( ( m ) => bound.get( m )?.captured === false ) ) hidden.push( object );

	} );
	for ( const object of hidden ) object.visible = false;
	try {

		asComponent( COMPONENT, () => probe.capture( renderer, root, defined( options ) ) );

	} finally {

		for ( const object of hidden ) object.visible = true;

	}

}

/**
 * A local cubemap probe (the main entry's `LocalCubemap`, its options as props). Its children
 * are the static shell it captures and what binds to it (`useLocalCubemapMaterial`,
 * `<StereoReflector combined>`, `<LocalCubemapHelper>`): materials bound to it stay out of its
 * capture. Bakes at the first frame after mount, again when what the bake depends on changes
 * (`frames` says how often), or loads `files` (suspending). Unmounting disposes what it made.
 */
export function LocalCubemap( props: LocalCubemapProps ): ReactNode {

	useInsideCanvas( COMPONENT );
	const renderer = useThree( ( state ) => state.gl );
	const scene = useThree( ( state ) => state.scene );
	const members = useContext( GroupContext );
	const { files, layers, bounces, children } = props;
	const frames = checkFrames( COMPONENT, props.frames ?? ( files === undefined ? 1 : 0 ) );
	if ( files !== undefined && typeof files !== 'string' ) {

		fail( tag( COMPONENT ), `files must be the URL of a baked probe's JSON (a string), got ${describeValue( files )}` );

	}

	const loaded = files === undefined ? null : use( loadProbe( renderer, files ) );

	const shape: Shape = {
		position: toVector( props.position ), box: toBox( props.box ), boxMatrix: props.boxMatrix,
		influence: toBox( props.influence ), blendDistance: props.blendDistance, priority: props.priority,
	};
	const madeWith: MadeWith = { resolution: props.resolution, type: props.type, texture: props.texture, near: props.near, far: props.far };
	const shapeNow = useRef( shape );
	shapeNow.current = shape;

	const [ parts ] = useState( newScopeParts );
	const [ probe, setProbe ] = useState<Probe | null>( null );
	const shell = useRef<Group>( null );
	const framesLeft = useRef( 0 );

	// The probe: made (or adopted, when loaded) here and disposed on cleanup, so StrictMode's
	// second mount has its own and nothing of the first is left. The shape at that moment goes in
	// (later changes go through update(), below).
	useLayoutEffect( () => {

		let made: Probe;
		let release: () => void;
		if ( loaded ) {

			made = loaded;
			release = claimProbe( renderer, files as string );

		} else {

			made = asComponent( COMPONENT, () => new Probe( defined( { ...shapeNow.current, ...madeWith } ) as LocalCubemapOptions ) );
			release = () => made.dispose();

		}

		try {

			members?.join( made, Boolean( loaded || madeWith.texture ) );

		} catch ( error ) {

			release();
			throw error;

		}

		setProbe( made );
		return () => {

			members?.leave( made );
			unbindScope( parts, made );
			release();

		};

	}, [ loaded, renderer, members, parts, madeWith.resolution, madeWith.type, madeWith.texture, madeWith.near, madeWith.far ] );

	// The shape, each time it says something new: the uniforms follow, and the cubemap is baked again.
	const applied = useRef<{ probe: Probe | null; shape: Shape | null }>( { probe: null, shape: null } );
	useLayoutEffect( () => {

		if ( ! probe ) return;
		const last = applied.current;
		const fresh = last.probe !== probe;
		if ( ! fresh && sameValue( { ...last.shape }, { ...shape } ) ) return;
		if ( ! fresh || loaded ) reshape( probe, shape, loaded !== null );
		applied.current = { probe, shape: snapshot( shape ) };
		framesLeft.current = frames;

	} );

	// What the bake depends on besides the shape: a new one bakes again.
	useLayoutEffect( () => {

		framesLeft.current = frames;

	}, [ frames, layers?.mask, bounces ] );

	useLayoutEffect( () => {

		if ( probe && props.distanceRoughness !== undefined ) asComponent( COMPONENT, () => {

			probe.distanceRoughness = props.distanceRoughness as number;

		} );

	}, [ probe, props.distanceRoughness ] );

	// What binds to the probe waits for its first cubemap (a bake, a file, a texture given): bound
	// before, a PBR material would have no envMap for a frame (the main entry warns of it).
	const [ ready, setReady ] = useState<Probe | null>( null );
	useLayoutEffect( () => {

		if ( ! probe ) return;
		if ( loaded || props.texture ) setReady( probe );
		const onCapture = () => setReady( probe );
		probe.addEventListener( 'capture', onCapture );
		return () => {

			probe.removeEventListener( 'capture', onCapture );
			setReady( ( current ) => current === probe ? null : current );

		};

	}, [ probe, loaded, props.texture ] );

	useImperativeHandle<Probe | null, Probe | null>( props.ref, () => probe, [ probe ] );

	useFrame( () => {

		if ( ! probe || framesLeft.current <= 0 ) return;
		framesLeft.current -= 1;
		const root = layers ? scene : shell.current;
		if ( root ) bake( probe, renderer, root, parts.bound, { layers, bounces } );

	} );

	const scope = useMemo<ProbeScope>( () => ( { component: COMPONENT, source: ready, ...parts } ), [ ready, parts ] );
	return (
		<ProbeContext value={scope}>
			<group ref={shell}>{children}</group>
		</ProbeContext>
	);

}
