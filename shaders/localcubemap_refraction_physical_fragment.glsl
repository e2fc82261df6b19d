#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFRACTION )

	// Standard, Physical: after three's transmission (which the refraction replaces; see
	// src/refraction/physicalTransmission.ts). The refraction takes the diffuse term's place by its
	// weight; roughness blurs it through the PMREM like the reflection; three's own specular IBL is
	// the reflection, and the transmitted share is what Schlick's Fresnel leaves.
	{

		vec3 localCubemapView = localCubemapViewDirection();
		vec3 localCubemapNormal = normalize( ( vec4( normal, 0.0 ) * viewMatrix ).xyz );
		vec3 localCubemapTransmitted = diffuseColor.rgb * envMapIntensity *
			localCubemapRefractedRadiance( vLocalCubemapWorldPosition, localCubemapView, localCubemapNormal, material.roughness );

		#ifdef LOCAL_CUBEMAP_REFLECTION

			localCubemapTransmitted *= 1.0 - localCubemapSchlickFresnel( dot( - localCubemapView, localCubemapNormal ), localCubemapRefraction.ior );

		#else

			// The cubemap shows through only: no reflection of it.
			totalSpecular -= reflectedLight.indirectSpecular;

		#endif

		totalDiffuse = mix( totalDiffuse, localCubemapTransmitted, localCubemapRefraction.weight );

	}

#endif
