#ifdef USE_STEREO_REFLECTOR

	// Per vertex is exact: the coordinates are linear in the position before the divide.
	vReflectorCoord = textureMatrix * vec4( transformed, 1.0 );

#endif
