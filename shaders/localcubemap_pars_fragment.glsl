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

	// Every function takes the probe as its first argument (a group passes each of its probes); the
	// overload without it is the same function on the material's one probe, `localCubemap`.
	// LOCAL_CUBEMAP_AXIS_ALIGNED (applyLocalCubemap sets it while the probe's boxMatrix, or every
	// box of the group, is the identity): box space is world space, and the transforms cost nothing.
	vec3 localCubemapPointToBox( const in LocalCubemap probe, const in vec3 worldPoint ) {

		#ifdef LOCAL_CUBEMAP_AXIS_ALIGNED

			return worldPoint;

		#else

			return ( probe.worldToBox * vec4( worldPoint, 1.0 ) ).xyz;

		#endif

	}

	vec3 localCubemapDirectionToBox( const in LocalCubemap probe, const in vec3 worldDir ) {

		#ifdef LOCAL_CUBEMAP_AXIS_ALIGNED

			return worldDir;

		#else

			return mat3( probe.worldToBox ) * worldDir;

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

	bool localCubemapContainsBoxPoint( const in LocalCubemap probe, const in vec3 p ) {

		return all( greaterThanEqual( p, probe.insideMin ) ) && all( lessThanEqual( p, probe.insideMax ) );

	}

	bool localCubemapContains( const in LocalCubemap probe, const in vec3 worldPoint ) {

		return localCubemapContainsBoxPoint( probe, localCubemapPointToBox( probe, worldPoint ) );

	}

	// Ray parameter t at which origin + t * dir leaves the box, from the box-space origin and
	// direction. The box transform is affine, so t is the same in box space and in world space.
	float localCubemapBoxExitDistance( const in LocalCubemap probe, const in vec3 origin, const in vec3 boxDir ) {

		vec3 dir = localCubemapSafeDirection( boxDir );
		vec3 toMax = ( probe.boxMax - origin ) / dir;
		vec3 toMin = ( probe.boxMin - origin ) / dir;
		vec3 furthest = max( toMax, toMin );

		return max( min( min( furthest.x, furthest.y ), furthest.z ), 0.0 );

	}

	float localCubemapExitDistance( const in LocalCubemap probe, const in vec3 worldOrigin, const in vec3 worldDir ) {

		return localCubemapBoxExitDistance( probe, localCubemapPointToBox( probe, worldOrigin ), localCubemapDirectionToBox( probe, worldDir ) );

	}

	// The point where the ray from worldOrigin along worldDir leaves the box.
	vec3 localCubemapExitPoint( const in LocalCubemap probe, const in vec3 worldOrigin, const in vec3 worldDir ) {

		return worldOrigin + worldDir * localCubemapExitDistance( probe, worldOrigin, worldDir );

	}

	// The direction to sample the cubemap with: from C to where the ray leaves the box. No
	// containment test (as Unity's BoxProjectedCubemapDirection): the exit distance is continuous
	// in the origin, and outside the box it gives the far side the ray crosses (or the origin
	// itself, t = 0), so a probe used in a fade beyond its box shows no jump at the box face. The
	// one fallback: C on the box wall itself can coincide with the exit point.
	vec3 localCubemapCorrectDirection( const in LocalCubemap probe, const in vec3 worldOrigin, const in vec3 worldDir ) {

		vec3 corrected = localCubemapExitPoint( probe, worldOrigin, worldDir ) - probe.position;

		return dot( corrected, corrected ) > 1e-12 ? corrected : worldDir;

	}

	// The same on the material's one probe.
	vec3 localCubemapPointToBox( const in vec3 worldPoint ) { return localCubemapPointToBox( localCubemap, worldPoint ); }
	vec3 localCubemapDirectionToBox( const in vec3 worldDir ) { return localCubemapDirectionToBox( localCubemap, worldDir ); }
	bool localCubemapContainsBoxPoint( const in vec3 p ) { return localCubemapContainsBoxPoint( localCubemap, p ); }
	bool localCubemapContains( const in vec3 worldPoint ) { return localCubemapContains( localCubemap, worldPoint ); }
	float localCubemapBoxExitDistance( const in vec3 origin, const in vec3 boxDir ) { return localCubemapBoxExitDistance( localCubemap, origin, boxDir ); }
	float localCubemapExitDistance( const in vec3 worldOrigin, const in vec3 worldDir ) { return localCubemapExitDistance( localCubemap, worldOrigin, worldDir ); }
	vec3 localCubemapExitPoint( const in vec3 worldOrigin, const in vec3 worldDir ) { return localCubemapExitPoint( localCubemap, worldOrigin, worldDir ); }
	vec3 localCubemapCorrectDirection( const in vec3 worldOrigin, const in vec3 worldDir ) { return localCubemapCorrectDirection( localCubemap, worldOrigin, worldDir ); }

#endif
