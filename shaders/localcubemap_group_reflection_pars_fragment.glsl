#if defined( LOCAL_CUBEMAP_GROUP ) && ( defined( LOCAL_CUBEMAP_REFLECTION ) || defined( LOCAL_CUBEMAP_REFRACTION ) )

	// Slot i's cubemap (rgb radiance; the PMREM for Standard and Physical) and the x sign of its
	// lookup (-1 for a CubeTexture of images, which three mirrors; 1 for a render target); its box
	// and C are localCubemaps[ i ].
	uniform samplerCube localCubemapGroupMaps[ LOCAL_CUBEMAP_GROUP ];
	uniform float localCubemapGroupFlipX[ LOCAL_CUBEMAP_GROUP ];

	#ifdef LOCAL_CUBEMAP_GROUP_FALLBACK

		// The group's fallback environment, resampled to the probes' face size (a render target:
		// no flip); infinitely far away, so looked up along the uncorrected direction.
		uniform samplerCube localCubemapGroupFallback;

	#endif

	// Exactly what that probe alone gives: its own box, C and correction.
	vec3 localCubemapGroupDirection( const in LocalCubemap probe, const in float flipX, const in vec3 worldPosition, const in vec3 worldDir ) {

		vec3 dir = localCubemapCorrectDirection( probe, worldPosition, worldDir );
		return vec3( flipX * dir.x, dir.yz );

	}

	#ifdef ENVMAP_TYPE_CUBE

	// Basic, Lambert, Phong: the weighted mix of the probes' mirror lookups, each exactly
	// localCubemapSampleMirror's on that probe (a group of one is its probe, bit for bit). Every
	// slot's direction and level in uniform control flow (derivatives); the fetch only with a share.
	#define LOCAL_CUBEMAP_GROUP_MIRROR_STEP( i ) { \
		vec3 direction = normalize( localCubemapGroupDirection( localCubemaps[ i ], localCubemapGroupFlipX[ i ], worldPosition, worldDir ) ); \
		float level = localCubemapMirrorLevel( localCubemapGroupMaps[ i ], direction ); \
		if ( shares[ i ] > 0.0 ) color += shares[ i ] * textureLod( localCubemapGroupMaps[ i ], direction, level ); \
	}

	vec4 localCubemapGroupColor( const in vec3 worldPosition, const in vec3 worldDir ) {

		float shares[ LOCAL_CUBEMAP_GROUP ];
		float rest = localCubemapGroupShares( worldPosition, shares );
		vec4 color = vec4( 0.0 );

		#ifdef LOCAL_CUBEMAP_GROUP_FALLBACK

			vec3 fallbackDirection = normalize( worldDir );
			float fallbackLevel = localCubemapMirrorLevel( localCubemapGroupFallback, fallbackDirection );
			if ( rest > 0.0 ) color += rest * textureLod( localCubemapGroupFallback, fallbackDirection, fallbackLevel );

		#endif

		LOCAL_CUBEMAP_GROUP_MIRROR_STEP( 0 )
		#if LOCAL_CUBEMAP_GROUP > 1
		LOCAL_CUBEMAP_GROUP_MIRROR_STEP( 1 )
		#endif
		#if LOCAL_CUBEMAP_GROUP > 2
		LOCAL_CUBEMAP_GROUP_MIRROR_STEP( 2 )
		#endif
		#if LOCAL_CUBEMAP_GROUP > 3
		LOCAL_CUBEMAP_GROUP_MIRROR_STEP( 3 )
		#endif
		#if LOCAL_CUBEMAP_GROUP > 4
		LOCAL_CUBEMAP_GROUP_MIRROR_STEP( 4 )
		#endif
		#if LOCAL_CUBEMAP_GROUP > 5
		LOCAL_CUBEMAP_GROUP_MIRROR_STEP( 5 )
		#endif
		#if LOCAL_CUBEMAP_GROUP > 6
		LOCAL_CUBEMAP_GROUP_MIRROR_STEP( 6 )
		#endif
		#if LOCAL_CUBEMAP_GROUP > 7
		LOCAL_CUBEMAP_GROUP_MIRROR_STEP( 7 )
		#endif

		return color;

	}

	#undef LOCAL_CUBEMAP_GROUP_MIRROR_STEP

	#endif

	// Standard, Physical: the weighted mix of the probes' PMREMs at the roughness's mip (an explicit
	// level, so a probe without a share costs no fetch).
	vec4 localCubemapGroupRadiance( const in vec3 worldPosition, const in vec3 worldDir, const in float mip ) {

		float shares[ LOCAL_CUBEMAP_GROUP ];
		float rest = localCubemapGroupShares( worldPosition, shares );
		vec4 color = vec4( 0.0 );

		#ifdef LOCAL_CUBEMAP_GROUP_FALLBACK

			if ( rest > 0.0 ) color += rest * textureLod( localCubemapGroupFallback, worldDir, mip );

		#endif

		if ( shares[ 0 ] > 0.0 ) color += shares[ 0 ] * textureLod( localCubemapGroupMaps[ 0 ], localCubemapGroupDirection( localCubemaps[ 0 ], localCubemapGroupFlipX[ 0 ], worldPosition, worldDir ), mip );
		#if LOCAL_CUBEMAP_GROUP > 1
		if ( shares[ 1 ] > 0.0 ) color += shares[ 1 ] * textureLod( localCubemapGroupMaps[ 1 ], localCubemapGroupDirection( localCubemaps[ 1 ], localCubemapGroupFlipX[ 1 ], worldPosition, worldDir ), mip );
		#endif
		#if LOCAL_CUBEMAP_GROUP > 2
		if ( shares[ 2 ] > 0.0 ) color += shares[ 2 ] * textureLod( localCubemapGroupMaps[ 2 ], localCubemapGroupDirection( localCubemaps[ 2 ], localCubemapGroupFlipX[ 2 ], worldPosition, worldDir ), mip );
		#endif
		#if LOCAL_CUBEMAP_GROUP > 3
		if ( shares[ 3 ] > 0.0 ) color += shares[ 3 ] * textureLod( localCubemapGroupMaps[ 3 ], localCubemapGroupDirection( localCubemaps[ 3 ], localCubemapGroupFlipX[ 3 ], worldPosition, worldDir ), mip );
		#endif
		#if LOCAL_CUBEMAP_GROUP > 4
		if ( shares[ 4 ] > 0.0 ) color += shares[ 4 ] * textureLod( localCubemapGroupMaps[ 4 ], localCubemapGroupDirection( localCubemaps[ 4 ], localCubemapGroupFlipX[ 4 ], worldPosition, worldDir ), mip );
		#endif
		#if LOCAL_CUBEMAP_GROUP > 5
		if ( shares[ 5 ] > 0.0 ) color += shares[ 5 ] * textureLod( localCubemapGroupMaps[ 5 ], localCubemapGroupDirection( localCubemaps[ 5 ], localCubemapGroupFlipX[ 5 ], worldPosition, worldDir ), mip );
		#endif
		#if LOCAL_CUBEMAP_GROUP > 6
		if ( shares[ 6 ] > 0.0 ) color += shares[ 6 ] * textureLod( localCubemapGroupMaps[ 6 ], localCubemapGroupDirection( localCubemaps[ 6 ], localCubemapGroupFlipX[ 6 ], worldPosition, worldDir ), mip );
		#endif
		#if LOCAL_CUBEMAP_GROUP > 7
		if ( shares[ 7 ] > 0.0 ) color += shares[ 7 ] * textureLod( localCubemapGroupMaps[ 7 ], localCubemapGroupDirection( localCubemaps[ 7 ], localCubemapGroupFlipX[ 7 ], worldPosition, worldDir ), mip );
		#endif

		return color;

	}

#endif
