#ifdef USE_STEREO_REFLECTOR

	// Mirror-local position → projective coordinates into the reflection texture of the eye being
	// drawn: three's Reflector's `textureMatrix`, set per eye.
	uniform mat4 textureMatrix;

	varying vec4 vReflectorCoord;

#endif
