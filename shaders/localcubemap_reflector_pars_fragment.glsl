#ifdef USE_STEREO_REFLECTOR

	// The eye's planar reflection; in combined mode only the dynamic layer, over alpha 0.
	uniform sampler2D reflectorMap;
	uniform vec3 reflectorTint;

	varying vec4 vReflectorCoord;

	#if defined( STEREO_REFLECTOR_PROBE ) && defined( USE_LOCAL_CUBEMAP )

		// The static surroundings: the probe's cubemap, parallax-corrected against its box.
		uniform samplerCube reflectorProbeMap;
		// -1 for a CubeTexture made of images (three.js mirrors those on x), 1 for a render target.
		uniform float reflectorProbeFlip;
		// The mirror's world normal, facing the viewer.
		uniform vec3 reflectorNormal;

	#endif

#endif
