#ifdef USE_LOCAL_CUBEMAP

	// The probe: C (where the cubemap was baked) and the proxy box, an AABB in box space.
	// insideMin/insideMax: the box grown by insideTolerance, so the containment test is two compares.
	struct LocalCubemap {
		vec3 position;
		vec3 boxMin;
		vec3 boxMax;
		vec3 insideMin;
		vec3 insideMax;
		mat4 worldToBox;
		float insideTolerance;
	};

	uniform LocalCubemap localCubemap;

	varying vec3 vLocalCubemapWorldPosition;

	#ifdef LOCAL_CUBEMAP_WORLD_NORMAL

		varying vec3 vLocalCubemapWorldNormal;

		#ifdef ENVMAP_MODE_REFRACTION

			// three declares it only for materials with ENV_WORLDPOS, which MeshBasicMaterial lacks.
			uniform float refractionRatio;

		#endif

	#endif

	// LOCAL_CUBEMAP_AXIS_ALIGNED (applyLocalCubemap sets it while the probe's boxMatrix is the
	// identity): box space is world space, and the transforms below cost nothing.
	vec3 localCubemapPointToBox( const in vec3 worldPoint ) {

		#ifdef LOCAL_CUBEMAP_AXIS_ALIGNED

			return worldPoint;

		#else

			return ( localCubemap.worldToBox * vec4( worldPoint, 1.0 ) ).xyz;

		#endif

	}

	vec3 localCubemapDirectionToBox( const in vec3 worldDir ) {

		#ifdef LOCAL_CUBEMAP_AXIS_ALIGNED

			return worldDir;

		#else

			return mat3( localCubemap.worldToBox ) * worldDir;

		#endif

	}

	// A zero component would make the slab distances 0/0 = NaN; a tiny positive value
	// instead puts that pair of planes at a huge distance, so it is never the exit.
	vec3 localCubemapSafeDirection( const in vec3 dir ) {

		return vec3(
			abs( dir.x ) < 1e-8 ? 1e-8 : dir.x,
			abs( dir.y ) < 1e-8 ? 1e-8 : dir.y,
			abs( dir.z ) < 1e-8 ? 1e-8 : dir.z
		);

	}

	bool localCubemapContainsBoxPoint( const in vec3 p ) {

		return all( greaterThanEqual( p, localCubemap.insideMin ) ) && all( lessThanEqual( p, localCubemap.insideMax ) );

	}

	bool localCubemapContains( const in vec3 worldPoint ) {

		return localCubemapContainsBoxPoint( localCubemapPointToBox( worldPoint ) );

	}

	// Ray parameter t at which origin + t * dir leaves the box, from the box-space origin and
	// direction. The box transform is affine, so t is the same in box space and in world space.
	float localCubemapBoxExitDistance( const in vec3 origin, const in vec3 boxDir ) {

		vec3 dir = localCubemapSafeDirection( boxDir );
		vec3 toMax = ( localCubemap.boxMax - origin ) / dir;
		vec3 toMin = ( localCubemap.boxMin - origin ) / dir;
		vec3 furthest = max( toMax, toMin );

		return max( min( min( furthest.x, furthest.y ), furthest.z ), 0.0 );

	}

	float localCubemapExitDistance( const in vec3 worldOrigin, const in vec3 worldDir ) {

		return localCubemapBoxExitDistance( localCubemapPointToBox( worldOrigin ), localCubemapDirectionToBox( worldDir ) );

	}

	// The point where the ray from worldOrigin along worldDir leaves the box.
	vec3 localCubemapExitPoint( const in vec3 worldOrigin, const in vec3 worldDir ) {

		return worldOrigin + worldDir * localCubemapExitDistance( worldOrigin, worldDir );

	}

	// The direction to sample the cubemap with: from C to where the ray leaves the box.
	// Outside the box there is no exit to find, and C on the box wall itself can coincide with
	// the exit point: the uncorrected direction is the fallback of both, chosen by one select.
	vec3 localCubemapCorrectDirection( const in vec3 worldOrigin, const in vec3 worldDir ) {

		vec3 origin = localCubemapPointToBox( worldOrigin );
		vec3 corrected = worldOrigin + worldDir * localCubemapBoxExitDistance( origin, localCubemapDirectionToBox( worldDir ) ) - localCubemap.position;

		return all( bvec2( localCubemapContainsBoxPoint( origin ), dot( corrected, corrected ) > 1e-12 ) ) ? corrected : worldDir;

	}

#endif
