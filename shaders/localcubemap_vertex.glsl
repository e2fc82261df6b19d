#ifdef USE_LOCAL_CUBEMAP

	// Own world position: three computes worldPosition only under some defines (envmap, shadows…).
	vec4 localCubemapWorldPosition = vec4( transformed, 1.0 );

	#ifdef USE_BATCHING

		localCubemapWorldPosition = batchingMatrix * localCubemapWorldPosition;

	#endif

	#ifdef USE_INSTANCING

		localCubemapWorldPosition = instanceMatrix * localCubemapWorldPosition;

	#endif

	vLocalCubemapWorldPosition = ( modelMatrix * localCubemapWorldPosition ).xyz;

	#ifdef LOCAL_CUBEMAP_WORLD_NORMAL

		// MeshBasicMaterial reflects per vertex (vReflect); the correction needs the reflection per fragment.
		vLocalCubemapWorldNormal = normalize( ( vec4( transformedNormal, 0.0 ) * viewMatrix ).xyz );

	#endif

	#if defined( LOCAL_CUBEMAP_SHADOWS ) && LOCAL_CUBEMAP_SHADOWS <= 4

		// The same for every vertex of the draw: the fragment's light loops compare with these.
		for ( int i = 0; i < LOCAL_CUBEMAP_SHADOWS; i ++ ) {

			vec3 localCubemapShadowView = ( viewMatrix * vec4( localCubemapShadowLights[ i ].position, 1.0 ) ).xyz;
			float localCubemapShadowTolerance = LOCAL_CUBEMAP_SHADOW_MATCH * ( 1.0 + length( localCubemapShadowView ) );
			float localCubemapShadowSquaredTolerance = localCubemapShadowTolerance * localCubemapShadowTolerance;
			// w: -1 where the light is not of the loop's type (point for the position, spot for the direction).
			vLocalCubemapShadowViewPosition[ i ] = vec4( localCubemapShadowView, localCubemapShadowLights[ i ].type == LOCAL_CUBEMAP_POINT_LIGHT ? localCubemapShadowSquaredTolerance : - 1.0 );
			vLocalCubemapShadowViewDirection[ i ] = vec4( normalize( mat3( viewMatrix ) * localCubemapShadowLights[ i ].direction ), localCubemapShadowLights[ i ].type == LOCAL_CUBEMAP_SPOT_LIGHT ? localCubemapShadowSquaredTolerance : - 1.0 );

		}

	#endif

#endif
