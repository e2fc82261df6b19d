#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFLECTION )

	// Inside getIBLRadiance, before the correction: reflectVec is still the uncorrected world direction.
	float localCubemapRoughness = localCubemapLookupRoughness( vLocalCubemapWorldPosition, reflectVec, roughness );

#else

	float localCubemapRoughness = roughness;

#endif
