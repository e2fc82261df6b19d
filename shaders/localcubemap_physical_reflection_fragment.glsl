#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFLECTION )

	// After the roughness bend and the move to world space, before the PMREM lookup:
	// roughness still picks the blur, the correction picks the direction.
	#ifndef LOCAL_CUBEMAP_GROUP

		// A group corrects per probe, in its blend.
		reflectVec = localCubemapCorrectDirection( vLocalCubemapWorldPosition, reflectVec );

	#endif

#endif
