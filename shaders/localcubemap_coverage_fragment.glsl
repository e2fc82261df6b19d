// The probe cubemap's alpha (coverage) in every channel, for the 8-bit copy shadow lookups sample.
uniform samplerCube source;
varying vec3 vDirection;

void main() {

	gl_FragColor = vec4( textureLod( source, vDirection, 0.0 ).a );

}
