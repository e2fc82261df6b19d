#ifdef USE_LOCAL_CUBEMAP

	varying vec3 vLocalCubemapWorldPosition;

	#ifdef LOCAL_CUBEMAP_WORLD_NORMAL

		varying vec3 vLocalCubemapWorldNormal;

	#endif

	#if defined( LOCAL_CUBEMAP_SHADOWS ) && LOCAL_CUBEMAP_SHADOWS <= 4

		// As in localcubemap_shadow_pars_fragment: the shadowed lights, and where three's view-space
		// light uniforms put them, once per vertex instead of once per fragment and loop light.
		struct LocalCubemapShadowLight {
			vec3 position;
			vec3 direction;
			float softness;
			int type;
			vec3 origin;
			float positional;
		};

		uniform LocalCubemapShadowLight localCubemapShadowLights[ LOCAL_CUBEMAP_SHADOWS ];

		flat varying vec4 vLocalCubemapShadowViewPosition[ LOCAL_CUBEMAP_SHADOWS ];
		flat varying vec4 vLocalCubemapShadowViewDirection[ LOCAL_CUBEMAP_SHADOWS ];

	#endif

#endif
