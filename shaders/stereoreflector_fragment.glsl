#ifdef USE_STEREO_REFLECTOR

	vec4 reflectorPlanar = texture2DProj( tDiffuse, vReflectorCoord );

	#if defined( STEREO_REFLECTOR_PROBE ) && defined( USE_LOCAL_CUBEMAP )

		vec3 reflectorView = isOrthographic
			? normalize( vec3( - viewMatrix[ 0 ][ 2 ], - viewMatrix[ 1 ][ 2 ], - viewMatrix[ 2 ][ 2 ] ) )
			: normalize( vLocalCubemapWorldPosition - cameraPosition );
		vec3 reflectorDirection = localCubemapCorrectDirection( vLocalCubemapWorldPosition, reflect( reflectorView, reflectorNormal ) );
		vec3 reflectorStatic = textureCube( reflectorProbeMap, vec3( reflectorProbeFlip * reflectorDirection.x, reflectorDirection.yz ) ).rgb;

		// The planar pass was cleared to (0, 0, 0, 0), so its rgb is already weighted by its alpha.
		vec3 reflectorBase = reflectorStatic * ( 1.0 - reflectorPlanar.a ) + reflectorPlanar.rgb;

	#else

		vec3 reflectorBase = reflectorPlanar.rgb;

	#endif

	#ifdef STEREO_REFLECTOR_MULTIPLY

		vec3 reflectorColor = color * reflectorBase;

	#else

		vec3 reflectorColor = stereoReflectorBlendOverlay( reflectorBase, color );

	#endif

#endif
