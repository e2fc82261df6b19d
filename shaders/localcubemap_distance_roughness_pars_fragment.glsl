#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFLECTION )

	// The probe's distanceRoughness (0..1); the twin of src/probe/distanceRoughness.ts.
	uniform float localCubemapDistanceRoughness;

	// HDRP: newPR = clamp( |hit − x| / |hit − C| · PR, 0, PR ), PR' = mix( newPR, PR, PR ),
	// PR'' = mix( PR, PR', distanceRoughness ). Near the contact the reflection sharpens.
	float localCubemapLookupRoughness( const in vec3 worldPosition, const in vec3 worldDir, const in float roughness ) {

		if ( localCubemapDistanceRoughness <= 0.0 || ! localCubemapContains( worldPosition ) ) return roughness;

		vec3 hit = localCubemapExitPoint( worldPosition, worldDir );
		float toProbe = distance( hit, localCubemap.position );
		float near = toProbe > 1e-6 ? clamp( distance( hit, worldPosition ) / toProbe * roughness, 0.0, roughness ) : roughness;

		return mix( roughness, mix( near, roughness, roughness ), localCubemapDistanceRoughness );

	}

#endif
