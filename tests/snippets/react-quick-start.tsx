import { createRoot } from 'react-dom/client';
import { Canvas } from '@react-three/fiber';
import { BackSide } from 'three';
import { LocalCubemap, useLocalCubemapMaterial } from 'three-local-cubemap/react';

// The static shell: a room whose walls (+x, −x, ceiling, floor, +z, −z) have six colours.
const WALLS = [ 0xcc3333, 0x33cc33, 0xeeeeee, 0x777777, 0x3366ee, 0xeecc33 ];

function Room() {

	return (
		<mesh position={[ 0, 2, 0 ]}>
			<boxGeometry args={[ 10, 4, 8 ]} />
			{WALLS.map( ( color, i ) => <meshLambertMaterial key={i} attach={`material-${i}`} color={color} side={BackSide} /> )}
		</mesh>
	);

}

// A mirror ball bound to the probe around it (the capture leaves out what binds to the probe).
function MirrorBall() {

	const bind = useLocalCubemapMaterial(); // { reflections, shadows, refraction } as applyLocalCubemap takes them
	return (
		<mesh position={[ 0, 1.4, 0 ]}>
			<sphereGeometry args={[ 0.8, 64, 32 ]} />
			<meshStandardMaterial ref={bind} metalness={1} roughness={0} />
		</mesh>
	);

}

// Baked once from C at the first frame: the children are what the probe captures.
createRoot( document.body.appendChild( document.createElement( 'div' ) ) ).render(
	<Canvas flat style={{ width: '100vw', height: '100vh' }} camera={{ fov: 50, near: 0.1, far: 100, position: [ 0, 1.4, 3.5 ] }}
		onCreated={( { camera } ) => camera.lookAt( 0, 1.4, 0 )}>
		<LocalCubemap position={[ 0.5, 1.4, 0.3 ]} box={[ [ - 5, 0, - 4 ], [ 5, 4, 4 ] ]} resolution={256}>
			<Room />
			<ambientLight intensity={0.6} />
			<pointLight position={[ 0, 3.5, 0 ]} intensity={30} />
			<MirrorBall />
		</LocalCubemap>
	</Canvas>,
);
