// The box around the coverage copy's cube camera: each fragment's direction from the centre is the
// lookup direction in both cubes.
varying vec3 vDirection;

void main() {

	vDirection = position;
	gl_Position = projectionMatrix * modelViewMatrix * vec4( position, 1.0 );

}
