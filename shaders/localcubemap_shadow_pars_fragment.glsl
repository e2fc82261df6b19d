#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_SHADOWS )

	// A light the cubemap shadows, in world space. three's own light uniforms are in view space and
	// sorted by three (shadow casters first), so a light is recognised by where it is, not by index.
	struct LocalCubemapShadowLight {
		vec3 position; // point, spot: the light's world position
		vec3 direction; // spot, directional: unit vector from the target towards the light
		float softness; // mip levels per world unit between the fragment and the opening
		int type; // 0 point, 1 spot, 2 directional
	};

	uniform LocalCubemapShadowLight localCubemapShadowLights[ LOCAL_CUBEMAP_SHADOWS ];

	// The probe's raw cubemap with its mipmaps (alpha = coverage seen from C), not the PMREM.
	uniform samplerCube localCubemapShadowMap;
	uniform float localCubemapShadowMaxLevel;
	// -1 for a CubeTexture loaded from images (three mirrors those in x), 1 for a render target.
	uniform float localCubemapShadowFlipX;

	// How close (relative) three's view-space light must be to ours to be the same light.
	#define LOCAL_CUBEMAP_SHADOW_MATCH 1e-3

	// 1 - alpha where the ray from the fragment towards the light leaves the box at P, looked up
	// along C→P at a mip level that grows with |P - fragment|: sharp near the opening, soft far away.
	// toLight need not be unit length; for a positional light it ends at the light.
	float localCubemapShadowVisibility( const in vec3 worldPosition, const in vec3 toLight, const in bool positional, const in float softness ) {

		// Outside the box the cubemap says nothing about what lies between fragment and light.
		if ( ! localCubemapContains( worldPosition ) ) return 1.0;

		float exitDistance = localCubemapExitDistance( worldPosition, toLight );

		// A light inside the box: no wall between them, the alpha would be that of the wall behind it.
		if ( positional && exitDistance >= 1.0 ) return 1.0;

		vec3 exitPoint = worldPosition + toLight * exitDistance;

		#ifdef LOCAL_CUBEMAP_SHADOW_UNCORRECTED

			// Test-only negative control: the plain light direction, as if the fragment were at C.
			vec3 lookup = toLight;

		#else

			vec3 lookup = exitPoint - localCubemap.position;

		#endif

		lookup.x *= localCubemapShadowFlipX;

		float level = clamp( softness * distance( exitPoint, worldPosition ), 0.0, localCubemapShadowMaxLevel );

		return 1.0 - textureLod( localCubemapShadowMap, lookup, level ).a;

	}

	bool localCubemapShadowSamePosition( const in vec3 world, const in vec3 view ) {

		vec3 expected = ( viewMatrix * vec4( world, 1.0 ) ).xyz;
		return distance( expected, view ) <= LOCAL_CUBEMAP_SHADOW_MATCH * ( 1.0 + length( expected ) );

	}

	bool localCubemapShadowSameDirection( const in vec3 world, const in vec3 view ) {

		return dot( normalize( mat3( viewMatrix ) * world ), view ) >= 1.0 - LOCAL_CUBEMAP_SHADOW_MATCH * 0.01;

	}

	// Called inside three's light loops with the loop light's view-space uniforms.

	float localCubemapPointLightVisibility( const in vec3 viewPosition ) {

		for ( int i = 0; i < LOCAL_CUBEMAP_SHADOWS; i ++ ) {

			LocalCubemapShadowLight light = localCubemapShadowLights[ i ];
			if ( light.type == 0 && localCubemapShadowSamePosition( light.position, viewPosition ) ) {

				return localCubemapShadowVisibility( vLocalCubemapWorldPosition, light.position - vLocalCubemapWorldPosition, true, light.softness );

			}

		}

		return 1.0;

	}

	float localCubemapSpotLightVisibility( const in vec3 viewPosition, const in vec3 viewDirection ) {

		for ( int i = 0; i < LOCAL_CUBEMAP_SHADOWS; i ++ ) {

			LocalCubemapShadowLight light = localCubemapShadowLights[ i ];
			if ( light.type == 1 && localCubemapShadowSamePosition( light.position, viewPosition ) && localCubemapShadowSameDirection( light.direction, viewDirection ) ) {

				return localCubemapShadowVisibility( vLocalCubemapWorldPosition, light.position - vLocalCubemapWorldPosition, true, light.softness );

			}

		}

		return 1.0;

	}

	float localCubemapDirectionalLightVisibility( const in vec3 viewDirection ) {

		for ( int i = 0; i < LOCAL_CUBEMAP_SHADOWS; i ++ ) {

			LocalCubemapShadowLight light = localCubemapShadowLights[ i ];
			if ( light.type == 2 && localCubemapShadowSameDirection( light.direction, viewDirection ) ) {

				return localCubemapShadowVisibility( vLocalCubemapWorldPosition, light.direction, false, light.softness );

			}

		}

		return 1.0;

	}

#endif
