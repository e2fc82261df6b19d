#ifdef LOCAL_CUBEMAP_GROUP

	// A probe group's blend rule, the twin of src/probe/probeWeights.ts. LOCAL_CUBEMAP_GROUP is the
	// compiled maximum of probes per material; the CPU fills the first localCubemapGroupCount
	// entries in blend order (priority, then smaller volume, then group order), so that moving,
	// adding or resizing probes changes uniforms only.
	struct LocalCubemapInfluence {
		mat4 worldToInfluence;
		vec3 influenceMin;
		vec3 influenceMax;
		float blendDistance;
		float insideTolerance;
	};

	uniform LocalCubemapInfluence localCubemapInfluences[ LOCAL_CUBEMAP_GROUP ];
	uniform int localCubemapGroupCount;

	#ifdef USE_LOCAL_CUBEMAP

		// The probes a material blends, in blend order (slot i of every array is one probe): its box
		// and C, for the reflections, the refraction and the shadows alike.
		uniform LocalCubemap localCubemaps[ LOCAL_CUBEMAP_GROUP ];

	#endif

	// Distance to the nearest face of the influence box, in its own units: -1 outside (beyond the
	// tolerance), at least 0 inside and on the faces (the bounds are inclusive).
	float localCubemapInfluenceDistance( const in LocalCubemapInfluence influence, const in vec3 worldPoint ) {

		#ifdef LOCAL_CUBEMAP_AXIS_ALIGNED

			// Every box of the group world-aligned: the influence (in its box's space) is too, worldToInfluence the identity.
			vec3 p = worldPoint;

		#else

			vec3 p = ( influence.worldToInfluence * vec4( worldPoint, 1.0 ) ).xyz;

		#endif

		vec3 toMin = p - influence.influenceMin;
		vec3 toMax = influence.influenceMax - p;
		float d = min( min( min( toMin.x, toMin.y ), toMin.z ), min( min( toMax.x, toMax.y ), toMax.z ) );

		return d < - influence.insideTolerance ? - 1.0 : max( d, 0.0 );

	}

	// 0 outside, a linear fade over blendDistance inside the faces, 1 deeper in (everywhere inside for 0).
	float localCubemapInfluenceWeight( const in LocalCubemapInfluence influence, const in vec3 worldPoint ) {

		float d = localCubemapInfluenceDistance( influence, worldPoint );
		if ( d < 0.0 ) return 0.0;
		if ( influence.blendDistance <= 0.0 ) return 1.0;

		return clamp( d / influence.blendDistance, 0.0, 1.0 );

	}

	// Front to back: share_i = min( weight_i, 1 - the earlier shares ). Returns the fallback's rest.
	float localCubemapGroupShares( const in vec3 worldPoint, out float shares[ LOCAL_CUBEMAP_GROUP ] ) {

		float taken = 0.0;

		for ( int i = 0; i < LOCAL_CUBEMAP_GROUP; i ++ ) {

			float share = 0.0;
			if ( i < localCubemapGroupCount ) share = min( localCubemapInfluenceWeight( localCubemapInfluences[ i ], worldPoint ), 1.0 - taken );
			shares[ i ] = share;
			taken += share;

		}

		return 1.0 - taken;

	}

#endif
