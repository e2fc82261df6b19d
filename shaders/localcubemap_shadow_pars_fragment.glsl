#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_SHADOWS )

	// LocalCubemapShadowLight.type, named as in TypeScript (LOCAL_CUBEMAP_POINT_LIGHT, … in shadowLights.ts).
	#define LOCAL_CUBEMAP_POINT_LIGHT 0
	#define LOCAL_CUBEMAP_SPOT_LIGHT 1
	#define LOCAL_CUBEMAP_DIRECTIONAL_LIGHT 2

	// A light the cubemap shadows, in world space. three's own light uniforms are in view space and
	// sorted by three (shadow casters first), so a light is recognised by where it is, not by index.
	struct LocalCubemapShadowLight {
		vec3 position; // point, spot: the light's world position
		vec3 direction; // spot, directional: unit vector from the target towards the light
		float softness; // mip levels per world unit between the fragment and the opening
		int type; // LOCAL_CUBEMAP_POINT_LIGHT, LOCAL_CUBEMAP_SPOT_LIGHT or LOCAL_CUBEMAP_DIRECTIONAL_LIGHT
	};

	uniform LocalCubemapShadowLight localCubemapShadowLights[ LOCAL_CUBEMAP_SHADOWS ];

	// Coverage seen from C in alpha, mipmapped: probe.shadowTexture, the capture's 8-bit copy of its
	// alpha, or the probe's own cubemap when it was not captured here.
	uniform samplerCube localCubemapShadowMap;
	uniform float localCubemapShadowMaxLevel;
	// -1 for a CubeTexture loaded from images (three mirrors those in x), 1 for a render target.
	uniform float localCubemapShadowFlipX;

	// How close (relative) three's view-space light must be to ours to be the same light.
	#define LOCAL_CUBEMAP_SHADOW_MATCH 1e-3

	// 1 - alpha where the ray from the fragment towards the light leaves the box at P, looked up
	// along C→P at a mip level that grows with |P - fragment|: sharp near the opening, soft far away.
	// toLight need not be unit length; for a positional light it ends at the light.
	// Straight-line code: the lookup is always made and the cases without a wall in between select
	// 1 afterwards (a branch around a texture lookup is slow on software rasterizers).
	float localCubemapShadowVisibility( const in vec3 worldPosition, const in vec3 toLight, const in bool positional, const in float softness ) {

		float exitDistance = localCubemapExitDistance( worldPosition, toLight );
		vec3 exitPoint = worldPosition + toLight * exitDistance;

		vec3 lookup = exitPoint - localCubemap.position;
		lookup.x *= localCubemapShadowFlipX;

		float level = clamp( softness * distance( exitPoint, worldPosition ), 0.0, localCubemapShadowMaxLevel );
		float visibility = 1.0 - textureLod( localCubemapShadowMap, lookup, level ).a;

		// Outside the box the cubemap says nothing about what lies between fragment and light; for a
		// light inside the box there is no wall between them (the alpha would be the wall behind it).
		bool throughWall = all( bvec2( localCubemapContains( worldPosition ), ! all( bvec2( positional, exitDistance >= 1.0 ) ) ) );
		return mix( 1.0, visibility, float( throughWall ) );

	}

	// Runs LOCAL_CUBEMAP_SHADOW_STEP( i ) for every shadowed light, the last one first, unrolled by
	// the preprocessor: a loop, even of one iteration, costs software rasterizers (SwiftShader) more
	// than the whole lookup. Beyond four lights, a loop.
	#if LOCAL_CUBEMAP_SHADOWS == 1
		#define LOCAL_CUBEMAP_SHADOW_EACH LOCAL_CUBEMAP_SHADOW_STEP( 0 )
	#elif LOCAL_CUBEMAP_SHADOWS == 2
		#define LOCAL_CUBEMAP_SHADOW_EACH LOCAL_CUBEMAP_SHADOW_STEP( 1 ) LOCAL_CUBEMAP_SHADOW_STEP( 0 )
	#elif LOCAL_CUBEMAP_SHADOWS == 3
		#define LOCAL_CUBEMAP_SHADOW_EACH LOCAL_CUBEMAP_SHADOW_STEP( 2 ) LOCAL_CUBEMAP_SHADOW_STEP( 1 ) LOCAL_CUBEMAP_SHADOW_STEP( 0 )
	#elif LOCAL_CUBEMAP_SHADOWS == 4
		#define LOCAL_CUBEMAP_SHADOW_EACH LOCAL_CUBEMAP_SHADOW_STEP( 3 ) LOCAL_CUBEMAP_SHADOW_STEP( 2 ) LOCAL_CUBEMAP_SHADOW_STEP( 1 ) LOCAL_CUBEMAP_SHADOW_STEP( 0 )
	#else
		#define LOCAL_CUBEMAP_SHADOW_EACH for ( int i = LOCAL_CUBEMAP_SHADOWS - 1; i >= 0; i -- ) { LOCAL_CUBEMAP_SHADOW_STEP( i ) }
	#endif

	// Each shadowed light's visibility at this fragment, computed once before three's light loops
	// (localCubemapShadowsBegin(), from the patched lights_fragment_begin): one lookup per shadowed
	// light, none per loop light.
	float localCubemapShadowLightVisibility[ LOCAL_CUBEMAP_SHADOWS ];

	float localCubemapShadowLightVisibilityAt( const in LocalCubemapShadowLight light ) {

		bool positional = light.type != LOCAL_CUBEMAP_DIRECTIONAL_LIGHT;
		vec3 toLight = mix( light.direction, light.position - vLocalCubemapWorldPosition, float( positional ) );
		return localCubemapShadowVisibility( vLocalCubemapWorldPosition, toLight, positional, light.softness );

	}

	void localCubemapShadowsBegin() {

		#define LOCAL_CUBEMAP_SHADOW_STEP( i ) localCubemapShadowLightVisibility[ i ] = localCubemapShadowLightVisibilityAt( localCubemapShadowLights[ i ] );
		LOCAL_CUBEMAP_SHADOW_EACH
		#undef LOCAL_CUBEMAP_SHADOW_STEP

	}

	bool localCubemapShadowSamePosition( const in vec3 world, const in vec3 view ) {

		vec3 expected = ( viewMatrix * vec4( world, 1.0 ) ).xyz;
		return distance( expected, view ) <= LOCAL_CUBEMAP_SHADOW_MATCH * ( 1.0 + length( expected ) );

	}

	bool localCubemapShadowSameDirection( const in vec3 world, const in vec3 view ) {

		return dot( normalize( mat3( viewMatrix ) * world ), view ) >= 1.0 - LOCAL_CUBEMAP_SHADOW_MATCH * 0.01;

	}

	// Called inside three's light loops with the loop light's view-space uniforms: the precomputed
	// visibility of the shadowed light that matches, by selects, no branches. The last one listed
	// is looked at first, so of two lights at the same place the first one listed wins.

	float localCubemapPointLightVisibility( const in vec3 viewPosition ) {

		float visibility = 1.0;
		#define LOCAL_CUBEMAP_SHADOW_STEP( i ) visibility = mix( visibility, localCubemapShadowLightVisibility[ i ], float( all( bvec2( \
			localCubemapShadowLights[ i ].type == LOCAL_CUBEMAP_POINT_LIGHT, \
			localCubemapShadowSamePosition( localCubemapShadowLights[ i ].position, viewPosition ) ) ) ) );
		LOCAL_CUBEMAP_SHADOW_EACH
		#undef LOCAL_CUBEMAP_SHADOW_STEP
		return visibility;

	}

	float localCubemapSpotLightVisibility( const in vec3 viewPosition, const in vec3 viewDirection ) {

		float visibility = 1.0;
		#define LOCAL_CUBEMAP_SHADOW_STEP( i ) visibility = mix( visibility, localCubemapShadowLightVisibility[ i ], float( all( bvec3( \
			localCubemapShadowLights[ i ].type == LOCAL_CUBEMAP_SPOT_LIGHT, \
			localCubemapShadowSamePosition( localCubemapShadowLights[ i ].position, viewPosition ), \
			localCubemapShadowSameDirection( localCubemapShadowLights[ i ].direction, viewDirection ) ) ) ) );
		LOCAL_CUBEMAP_SHADOW_EACH
		#undef LOCAL_CUBEMAP_SHADOW_STEP
		return visibility;

	}

	float localCubemapDirectionalLightVisibility( const in vec3 viewDirection ) {

		float visibility = 1.0;
		#define LOCAL_CUBEMAP_SHADOW_STEP( i ) visibility = mix( visibility, localCubemapShadowLightVisibility[ i ], float( all( bvec2( \
			localCubemapShadowLights[ i ].type == LOCAL_CUBEMAP_DIRECTIONAL_LIGHT, \
			localCubemapShadowSameDirection( localCubemapShadowLights[ i ].direction, viewDirection ) ) ) ) );
		LOCAL_CUBEMAP_SHADOW_EACH
		#undef LOCAL_CUBEMAP_SHADOW_STEP
		return visibility;

	}

#endif
