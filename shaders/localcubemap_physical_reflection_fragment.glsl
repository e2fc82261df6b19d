#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFLECTION )

	// After the roughness bend and the move to world space, before the PMREM lookup:
	// roughness still picks the blur, the correction picks the direction.
	reflectVec = localCubemapCorrectDirection( vLocalCubemapWorldPosition, reflectVec );

#endif
