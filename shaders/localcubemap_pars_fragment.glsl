#ifdef USE_LOCAL_CUBEMAP

	// The probe: C (where the cubemap was baked) and the proxy box, an AABB in box space.
	struct LocalCubemap {
		vec3 position;
		vec3 boxMin;
		vec3 boxMax;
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

	// A zero component would make the slab distances 0/0 = NaN; a tiny positive value
	// instead puts that pair of planes at a huge distance, so it is never the exit.
	vec3 localCubemapSafeDirection( const in vec3 dir ) {

		return vec3(
			abs( dir.x ) < 1e-8 ? 1e-8 : dir.x,
			abs( dir.y ) < 1e-8 ? 1e-8 : dir.y,
			abs( dir.z ) < 1e-8 ? 1e-8 : dir.z
		);

	}

	// Each function takes the probe (a group blends several); the overloads without one read
	// the material's own probe, `localCubemap`.
	bool localCubemapContains( const in LocalCubemap probe, const in vec3 worldPoint ) {

		vec3 p = ( probe.worldToBox * vec4( worldPoint, 1.0 ) ).xyz;
		vec3 tolerance = vec3( probe.insideTolerance );

		return all( greaterThanEqual( p, probe.boxMin - tolerance ) ) && all( lessThanEqual( p, probe.boxMax + tolerance ) );

	}

	// Ray parameter t at which origin + t * dir leaves the box. The box transform is affine,
	// so t is the same in box space and in world space.
	float localCubemapExitDistance( const in LocalCubemap probe, const in vec3 worldOrigin, const in vec3 worldDir ) {

		vec3 origin = ( probe.worldToBox * vec4( worldOrigin, 1.0 ) ).xyz;
		vec3 dir = localCubemapSafeDirection( mat3( probe.worldToBox ) * worldDir );

		vec3 toMax = ( probe.boxMax - origin ) / dir;
		vec3 toMin = ( probe.boxMin - origin ) / dir;
		vec3 furthest = max( toMax, toMin );

		return max( min( min( furthest.x, furthest.y ), furthest.z ), 0.0 );

	}

	// The point where the ray from worldOrigin along worldDir leaves the box.
	vec3 localCubemapExitPoint( const in LocalCubemap probe, const in vec3 worldOrigin, const in vec3 worldDir ) {

		return worldOrigin + worldDir * localCubemapExitDistance( probe, worldOrigin, worldDir );

	}

	// The direction to sample the cubemap with: from C to where the ray leaves the box.
	// Outside the box there is no exit to find; the uncorrected direction is the fallback.
	vec3 localCubemapCorrectDirection( const in LocalCubemap probe, const in vec3 worldOrigin, const in vec3 worldDir ) {

		if ( ! localCubemapContains( probe, worldOrigin ) ) return worldDir;

		vec3 corrected = localCubemapExitPoint( probe, worldOrigin, worldDir ) - probe.position;

		// C on the box wall itself can coincide with the exit point.
		return dot( corrected, corrected ) > 1e-12 ? corrected : worldDir;

	}

	bool localCubemapContains( const in vec3 worldPoint ) {

		return localCubemapContains( localCubemap, worldPoint );

	}

	float localCubemapExitDistance( const in vec3 worldOrigin, const in vec3 worldDir ) {

		return localCubemapExitDistance( localCubemap, worldOrigin, worldDir );

	}

	vec3 localCubemapExitPoint( const in vec3 worldOrigin, const in vec3 worldDir ) {

		return localCubemapExitPoint( localCubemap, worldOrigin, worldDir );

	}

	vec3 localCubemapCorrectDirection( const in vec3 worldOrigin, const in vec3 worldDir ) {

		return localCubemapCorrectDirection( localCubemap, worldOrigin, worldDir );

	}

#endif
