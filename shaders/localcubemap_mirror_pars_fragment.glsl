#if defined( USE_LOCAL_CUBEMAP ) && defined( ENVMAP_TYPE_CUBE )

	// A mirror's lookup in a probe's (mipmapped) cubemap, for Basic, Lambert and Phong. The GPU's
	// own level comes from the longer axis of the pixel's footprint and blurs a curved mirror far
	// more than a supersampled truth (the footprint is long and thin where the mirror curves away);
	// the shorter axis keeps it sharp, and still filters where both axes minify (no sparkle).
	// Texel angle: a face spans 2 units of tangent over its size. The level takes derivatives, so
	// it is computed in uniform control flow; the fetch may then sit in a branch (a group's blend).
	float localCubemapMirrorLevel( const in samplerCube map, const in vec3 direction ) {

		float footprint = min( length( dFdx( direction ) ), length( dFdy( direction ) ) ) * 0.5 * float( textureSize( map, 0 ).x );
		return max( log2( max( footprint, 1e-8 ) ), 0.0 );

	}

	// `environmentDirection`: the world direction through LOCAL_CUBEMAP_ENVMAP_DIRECTION (three's
	// rotation and flip of the envMap).
	vec4 localCubemapSampleMirror( const in vec3 environmentDirection ) {

		vec3 direction = normalize( environmentDirection );
		return textureLod( envMap, direction, localCubemapMirrorLevel( envMap, direction ) );

	}

#endif
