#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFRACTION )

	// The GLSL twin of src/refraction/refractionModels.ts, function for function.
	struct LocalCubemapRefraction {
		float ior;
		float thickness;
		float dispersion;
		vec3 absorption;
		float weight;
	};

	uniform LocalCubemapRefraction localCubemapRefraction;

	struct LocalCubemapRefractedRay {
		vec3 origin;
		vec3 direction;
		float inside;
	};

	float localCubemapSchlickFresnel( const in float cosTheta, const in float ior ) {

		float f0 = pow2( ( ior - 1.0 ) / ( ior + 1.0 ) );
		float m = 1.0 - clamp( cosTheta, 0.0, 1.0 );
		return f0 + ( 1.0 - f0 ) * ( m * m ) * ( m * m ) * m;

	}

	// Thickness 0: one interface, the medium fills the probe's box. Thickness > 0: a sphere of that
	// diameter touching the surface at the point: refract in, travel the chord, refract out.
	LocalCubemapRefractedRay localCubemapRefractRay( const in LocalCubemap probe, const in vec3 position, const in vec3 view, const in vec3 normal, const in float ior, const in float thickness ) {

		LocalCubemapRefractedRay ray;
		vec3 inward = refract( view, normal, 1.0 / ior );

		if ( thickness <= 0.0 ) {

			ray.origin = position;
			ray.direction = inward;
			ray.inside = localCubemapExitDistance( probe, position, inward );
			return ray;

		}

		float radius = 0.5 * thickness;
		float chord = thickness * max( - dot( normal, inward ), 0.0 );
		vec3 exitPoint = position + inward * chord;
		vec3 inwardNormal = - ( exitPoint - position + normal * radius ) / radius;
		vec3 outward = refract( inward, inwardNormal, ior );

		// A sphere never reflects totally inside; rounding at grazing entry might: reflect then.
		ray.origin = exitPoint;
		ray.direction = dot( outward, outward ) > 0.0 ? outward : reflect( inward, inwardNormal );
		ray.inside = chord;
		return ray;

	}

	LocalCubemapRefractedRay localCubemapRefractRay( const in vec3 position, const in vec3 view, const in vec3 normal, const in float ior, const in float thickness ) {

		return localCubemapRefractRay( localCubemap, position, view, normal, ior, thickness );

	}

	vec3 localCubemapTransmittance( const in vec3 absorption, const in float distance ) {

		return exp( log( max( absorption, vec3( 1e-4 ) ) ) * distance );

	}

	#ifdef LOCAL_CUBEMAP_GROUP

		// A group: each slot's sample exactly what that probe alone gives (its ray, box, C, cubemap),
		// blended by the shares at the fragment. Every slot's direction (and mirror level) in uniform
		// control flow (derivatives); the fetch only with a share.
		#if defined( ENVMAP_TYPE_PMREM )

			#define LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( i ) { \
				LocalCubemapRefractedRay ray = localCubemapRefractRay( localCubemaps[ i ], position, view, normal, ior, localCubemapRefraction.thickness ); \
				vec3 direction = localCubemapGroupDirection( localCubemaps[ i ], localCubemapGroupFlipX[ i ], ray.origin, ray.direction ); \
				if ( shares[ i ] > 0.0 ) radiance += shares[ i ] * textureLod( localCubemapGroupMaps[ i ], direction, roughnessToMip( roughness ) ).rgb * localCubemapTransmittance( localCubemapRefraction.absorption, ray.inside ); \
			}

		#else

			#define LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( i ) { \
				LocalCubemapRefractedRay ray = localCubemapRefractRay( localCubemaps[ i ], position, view, normal, ior, localCubemapRefraction.thickness ); \
				vec3 direction = normalize( localCubemapGroupDirection( localCubemaps[ i ], localCubemapGroupFlipX[ i ], ray.origin, ray.direction ) ); \
				float level = localCubemapMirrorLevel( localCubemapGroupMaps[ i ], direction ); \
				if ( shares[ i ] > 0.0 ) radiance += shares[ i ] * textureLod( localCubemapGroupMaps[ i ], direction, level ).rgb * localCubemapTransmittance( localCubemapRefraction.absorption, ray.inside ); \
			}

		#endif

		vec3 localCubemapRefractedSample( const in vec3 position, const in vec3 view, const in vec3 normal, const in float ior, const in float roughness ) {

			float shares[ LOCAL_CUBEMAP_GROUP ];
			localCubemapGroupShares( position, shares );
			vec3 radiance = vec3( 0.0 );

			LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( 0 )
			#if LOCAL_CUBEMAP_GROUP > 1
			LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( 1 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 2
			LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( 2 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 3
			LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( 3 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 4
			LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( 4 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 5
			LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( 5 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 6
			LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( 6 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 7
			LOCAL_CUBEMAP_GROUP_REFRACTION_STEP( 7 )
			#endif

			return radiance;

		}

		#undef LOCAL_CUBEMAP_GROUP_REFRACTION_STEP

	#else

	// The refracted radiance of one ior, already through the absorption.
	vec3 localCubemapRefractedSample( const in vec3 position, const in vec3 view, const in vec3 normal, const in float ior, const in float roughness ) {

		LocalCubemapRefractedRay ray = localCubemapRefractRay( position, view, normal, ior, localCubemapRefraction.thickness );
		vec3 direction = localCubemapCorrectDirection( ray.origin, ray.direction );

		#if defined( ENVMAP_TYPE_PMREM )

			vec3 radiance = textureLod( envMap, envMapRotation * direction, roughnessToMip( roughness ) ).rgb;

		#elif defined( ENVMAP_TYPE_CUBE_UV ) // three 0.170's PMREM

			vec3 radiance = textureCubeUV( envMap, envMapRotation * direction, roughness ).rgb;

		#else

			vec3 radiance = localCubemapSampleMirror( LOCAL_CUBEMAP_ENVMAP_DIRECTION( direction ) ).rgb;

		#endif

		return radiance * localCubemapTransmittance( localCubemapRefraction.absorption, ray.inside );

	}

	#endif

	// Three lookups with the dispersion (one without): red, green and blue each refract by their own ior.
	vec3 localCubemapRefractedRadiance( const in vec3 position, const in vec3 view, const in vec3 normal, const in float roughness ) {

		float ior = localCubemapRefraction.ior;
		if ( localCubemapRefraction.dispersion <= 0.0 ) return localCubemapRefractedSample( position, view, normal, ior, roughness );

		float halfSpread = ( ior - 1.0 ) * 0.025 * localCubemapRefraction.dispersion;
		return vec3(
			localCubemapRefractedSample( position, view, normal, ior - halfSpread, roughness ).r,
			localCubemapRefractedSample( position, view, normal, ior, roughness ).g,
			localCubemapRefractedSample( position, view, normal, ior + halfSpread, roughness ).b
		);

	}

	vec3 localCubemapViewDirection() {

		return isOrthographic
			? normalize( vec3( - viewMatrix[ 0 ][ 2 ], - viewMatrix[ 1 ][ 2 ], - viewMatrix[ 2 ][ 2 ] ) )
			: normalize( vLocalCubemapWorldPosition - cameraPosition );

	}

#endif
