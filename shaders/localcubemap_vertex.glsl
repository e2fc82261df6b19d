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

#endif
