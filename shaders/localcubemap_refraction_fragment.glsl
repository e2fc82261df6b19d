#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFRACTION )

	// Basic, Lambert, Phong: in place of three's envmap blend. The refraction replaces the diffuse
	// term (tinted by the material colour); highlights and emission stay; with reflections the two
	// are mixed by Schlick's Fresnel.
	{

		vec3 localCubemapView = localCubemapViewDirection();

		#ifdef LOCAL_CUBEMAP_WORLD_NORMAL

			vec3 localCubemapNormal = normalize( vLocalCubemapWorldNormal );

			#ifdef DOUBLE_SIDED

				localCubemapNormal *= gl_FrontFacing ? 1.0 : - 1.0;

			#endif

		#else

			vec3 localCubemapNormal = normalize( ( vec4( normal, 0.0 ) * viewMatrix ).xyz );

		#endif

		vec3 localCubemapTransmitted = diffuseColor.rgb * localCubemapRefractedRadiance( vLocalCubemapWorldPosition, localCubemapView, localCubemapNormal, 0.0 );
		vec3 localCubemapLit = outgoingLight - reflectedLight.directDiffuse - reflectedLight.indirectDiffuse;

		#ifdef LOCAL_CUBEMAP_REFLECTION

			float localCubemapFresnel = localCubemapSchlickFresnel( dot( - localCubemapView, localCubemapNormal ), localCubemapRefraction.ior );
			outgoingLight = localCubemapLit + mix( localCubemapTransmitted, envColor.rgb, localCubemapFresnel );

		#else

			outgoingLight = localCubemapLit + localCubemapTransmitted;

		#endif

	}

#endif
