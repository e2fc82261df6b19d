#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFLECTION ) && defined( LOCAL_CUBEMAP_DISTANCE_ROUGHNESS )

	// Inside getIBLRadiance, before the correction: reflectVec is still the uncorrected world direction.
	// LOCAL_CUBEMAP_DISTANCE_ROUGHNESS: set by applyLocalCubemap while the probe's distanceRoughness is above 0.
	float localCubemapRoughness = localCubemapLookupRoughness( vLocalCubemapWorldPosition, reflectVec, roughness );

#else

	float localCubemapRoughness = roughness;

#endif
