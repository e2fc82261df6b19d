#ifdef USE_LOCAL_CUBEMAP

	varying vec3 vLocalCubemapWorldPosition;

	#ifdef LOCAL_CUBEMAP_WORLD_NORMAL

		varying vec3 vLocalCubemapWorldNormal;

	#endif

	#if defined( LOCAL_CUBEMAP_SHADOWS ) && LOCAL_CUBEMAP_SHADOWS <= 4

		// The shadowed lights (localcubemap_shadow_light_pars, shared with the fragment stage), and where three's view-space
		// light uniforms put them, once per vertex instead of once per fragment and loop light.
		#include <localcubemap_shadow_light_pars>

		flat varying vec4 vLocalCubemapShadowViewPosition[ LOCAL_CUBEMAP_SHADOWS ];
		flat varying vec4 vLocalCubemapShadowViewDirection[ LOCAL_CUBEMAP_SHADOWS ];

	#endif

#endif
