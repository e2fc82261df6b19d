#ifdef USE_LOCAL_CUBEMAP

	varying vec3 vLocalCubemapWorldPosition;

	#ifdef LOCAL_CUBEMAP_WORLD_NORMAL

		varying vec3 vLocalCubemapWorldNormal;

	#endif

#endif
