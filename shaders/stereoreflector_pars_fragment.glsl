#ifdef USE_STEREO_REFLECTOR

	// The eye's planar reflection (three's Reflector's `tDiffuse`); in combined mode only the
	// dynamic layer, over alpha 0.
	uniform sampler2D tDiffuse;
	// Blended with the reflection: overlay as three's Reflector does, or multiplied (STEREO_REFLECTOR_MULTIPLY).
	uniform vec3 color;

	varying vec4 vReflectorCoord;

	#ifndef STEREO_REFLECTOR_MULTIPLY

		// three's Reflector's blendOverlay, under a name of its own.
		float stereoReflectorBlendOverlay( float base, float blend ) {

			return( base < 0.5 ? ( 2.0 * base * blend ) : ( 1.0 - 2.0 * ( 1.0 - base ) * ( 1.0 - blend ) ) );

		}

		vec3 stereoReflectorBlendOverlay( vec3 base, vec3 blend ) {

			return vec3( stereoReflectorBlendOverlay( base.r, blend.r ), stereoReflectorBlendOverlay( base.g, blend.g ), stereoReflectorBlendOverlay( base.b, blend.b ) );

		}

	#endif

	#if defined( STEREO_REFLECTOR_PROBE ) && defined( USE_LOCAL_CUBEMAP )

		// The static surroundings: the probe's cubemap, parallax-corrected against its box.
		uniform samplerCube reflectorProbeMap;
		// -1 for a CubeTexture made of images (three.js mirrors those on x), 1 for a render target.
		uniform float reflectorProbeFlip;
		// The mirror's world normal, facing the viewer.
		uniform vec3 reflectorNormal;

	#endif

#endif
