#ifdef USE_STEREO_REFLECTOR

	vec4 reflectorPlanar = texture2DProj( tDiffuse, vReflectorCoord );

	#if defined( STEREO_REFLECTOR_PROBE ) && defined( USE_LOCAL_CUBEMAP )

		vec3 reflectorView = isOrthographic
			? normalize( vec3( - viewMatrix[ 0 ][ 2 ], - viewMatrix[ 1 ][ 2 ], - viewMatrix[ 2 ][ 2 ] ) )
			: normalize( vLocalCubemapWorldPosition - cameraPosition );
		vec3 reflectorReflected = reflect( reflectorView, reflectorNormal );

		#ifdef LOCAL_CUBEMAP_GROUP

			// A group: each probe's lookup exactly the one-probe lookup below, blended by the shares
			// (every slot fetched: implicit derivatives need uniform control flow).
			float reflectorShares[ LOCAL_CUBEMAP_GROUP ];
			localCubemapGroupShares( vLocalCubemapWorldPosition, reflectorShares );
			vec3 reflectorStatic = vec3( 0.0 );
			#define STEREO_REFLECTOR_GROUP_STEP( i ) reflectorStatic += reflectorShares[ i ] * textureCube( localCubemapGroupMaps[ i ], \
				localCubemapGroupDirection( localCubemaps[ i ], localCubemapGroupFlipX[ i ], vLocalCubemapWorldPosition, reflectorReflected ) ).rgb;
			STEREO_REFLECTOR_GROUP_STEP( 0 )
			#if LOCAL_CUBEMAP_GROUP > 1
			STEREO_REFLECTOR_GROUP_STEP( 1 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 2
			STEREO_REFLECTOR_GROUP_STEP( 2 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 3
			STEREO_REFLECTOR_GROUP_STEP( 3 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 4
			STEREO_REFLECTOR_GROUP_STEP( 4 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 5
			STEREO_REFLECTOR_GROUP_STEP( 5 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 6
			STEREO_REFLECTOR_GROUP_STEP( 6 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 7
			STEREO_REFLECTOR_GROUP_STEP( 7 )
			#endif
			#undef STEREO_REFLECTOR_GROUP_STEP

		#else

			vec3 reflectorDirection = localCubemapCorrectDirection( vLocalCubemapWorldPosition, reflectorReflected );
			vec3 reflectorStatic = textureCube( reflectorProbeMap, vec3( reflectorProbeFlip * reflectorDirection.x, reflectorDirection.yz ) ).rgb;

		#endif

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
