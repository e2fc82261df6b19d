#ifdef USE_STEREO_REFLECTOR

	// World position → projective coordinates into the reflection texture of the eye being drawn.
	uniform mat4 reflectorTextureMatrix;

	varying vec4 vReflectorCoord;

#endif
