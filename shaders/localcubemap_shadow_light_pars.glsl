// The lights the cubemap shadows, declared once for both stages (a uniform's struct must match
// across them): the vertex stage finds where three's view-space light uniforms put each one, the
// fragment stage looks up its visibility.

// LocalCubemapShadowLight.type, named as in TypeScript (LOCAL_CUBEMAP_POINT_LIGHT, … in shadowLights.ts).
#define LOCAL_CUBEMAP_POINT_LIGHT 0
#define LOCAL_CUBEMAP_SPOT_LIGHT 1
#define LOCAL_CUBEMAP_DIRECTIONAL_LIGHT 2

// How close (relative) three's view-space light must be to ours to be the same light.
#define LOCAL_CUBEMAP_SHADOW_MATCH 1e-3

// In world space. three's own light uniforms are in view space and sorted by three (shadow
// casters first), so a light is recognised by where it is, not by index.
struct LocalCubemapShadowLight {
	vec3 position; // point, spot: the light's world position
	vec3 direction; // spot, directional: unit vector from the target towards the light
	float softness; // mip levels per world unit between the fragment and the opening
	int type; // LOCAL_CUBEMAP_POINT_LIGHT, LOCAL_CUBEMAP_SPOT_LIGHT or LOCAL_CUBEMAP_DIRECTIONAL_LIGHT
	vec3 origin; // position (point, spot) or direction (directional): toLight = origin - fragment * positional
	float positional; // 1 point, spot; 0 directional
};

uniform LocalCubemapShadowLight localCubemapShadowLights[ LOCAL_CUBEMAP_SHADOWS ];
