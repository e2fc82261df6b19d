#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_SHADOWS )

	#include <localcubemap_shadow_light_pars>

	// Coverage seen from C in alpha, mipmapped: probe.shadowTexture, the capture's 8-bit copy of its
	// alpha, or the probe's own cubemap when it was not captured here.
	uniform samplerCube localCubemapShadowMap;
	uniform float localCubemapShadowMaxLevel;
	// -1 for a CubeTexture loaded from images (three mirrors those in x), 1 for a render target.
	uniform float localCubemapShadowFlipX;

	// Where three's view-space uniforms put each shadowed light: per vertex for up to four lights
	// (flat varyings, uniform over the draw), per fragment beyond. Position: xyz in view space, w the
	// squared distance within which a point loop light is this one (-1 unless a point light).
	// Direction: xyz in view space, w the same for a spot loop light's position (-1 unless a spot).
	#if LOCAL_CUBEMAP_SHADOWS <= 4

		flat varying vec4 vLocalCubemapShadowViewPosition[ LOCAL_CUBEMAP_SHADOWS ];
		flat varying vec4 vLocalCubemapShadowViewDirection[ LOCAL_CUBEMAP_SHADOWS ];
		#define LOCAL_CUBEMAP_SHADOW_VIEW_POSITION( i ) vLocalCubemapShadowViewPosition[ i ]
		#define LOCAL_CUBEMAP_SHADOW_VIEW_DIRECTION( i ) vLocalCubemapShadowViewDirection[ i ]

	#else

		vec4 localCubemapShadowViewPosition( const in LocalCubemapShadowLight light ) {

			vec3 expected = ( viewMatrix * vec4( light.position, 1.0 ) ).xyz;
			float tolerance = LOCAL_CUBEMAP_SHADOW_MATCH * ( 1.0 + length( expected ) );
			return vec4( expected, light.type == LOCAL_CUBEMAP_POINT_LIGHT ? tolerance * tolerance : - 1.0 );

		}

		vec4 localCubemapShadowViewDirection( const in LocalCubemapShadowLight light ) {

			vec3 expected = ( viewMatrix * vec4( light.position, 1.0 ) ).xyz;
			float tolerance = LOCAL_CUBEMAP_SHADOW_MATCH * ( 1.0 + length( expected ) );
			return vec4( normalize( mat3( viewMatrix ) * light.direction ), light.type == LOCAL_CUBEMAP_SPOT_LIGHT ? tolerance * tolerance : - 1.0 );

		}

		#define LOCAL_CUBEMAP_SHADOW_VIEW_POSITION( i ) localCubemapShadowViewPosition( localCubemapShadowLights[ i ] )
		#define LOCAL_CUBEMAP_SHADOW_VIEW_DIRECTION( i ) localCubemapShadowViewDirection( localCubemapShadowLights[ i ] )

	#endif

	// 1 - alpha where the ray from the fragment towards the light leaves the probe's box at P,
	// looked up in the probe's coverage cube `shadowMap` (x sign `flipX`) along C→P at a mip level
	// that grows with |P - fragment|: sharp near the opening, soft far away. `maxLevel`: the cube's
	// last mip level. toLight need not be unit length; for a positional light it ends at the light.
	// Straight-line code: the lookup is always made and the cases without a wall in between select
	// 1 afterwards (a branch around a texture lookup is slow on software rasterizers).
	float localCubemapShadowVisibility( const in LocalCubemap probe, const in samplerCube shadowMap, const in float maxLevel, const in float flipX,
		const in vec3 worldPosition, const in vec3 toLight, const in bool positional, const in float softness ) {

		vec3 origin = localCubemapPointToBox( probe, worldPosition );
		float exitDistance = localCubemapBoxExitDistance( probe, origin, localCubemapDirectionToBox( probe, toLight ) );
		vec3 exitPoint = worldPosition + toLight * exitDistance;

		vec3 lookup = exitPoint - probe.position;
		lookup.x *= flipX;

		// |P - fragment| = t |toLight|; the level is never negative (softness >= 0).
		float level = min( softness * exitDistance * length( toLight ), maxLevel );
		float visibility = 1.0 - textureLod( shadowMap, lookup, level ).a;

		// Outside the box the cubemap says nothing about what lies between fragment and light; for a
		// light inside the box there is no wall between them (the alpha would be the wall behind it).
		bool throughWall = all( bvec2( localCubemapContainsBoxPoint( probe, origin ), ! all( bvec2( positional, exitDistance >= 1.0 ) ) ) );
		return throughWall ? visibility : 1.0;

	}

	// The same for the material's one probe and its coverage cube.
	float localCubemapShadowVisibility( const in vec3 worldPosition, const in vec3 toLight, const in bool positional, const in float softness ) {

		return localCubemapShadowVisibility( localCubemap, localCubemapShadowMap, localCubemapShadowMaxLevel, localCubemapShadowFlipX, worldPosition, toLight, positional, softness );

	}

	#ifdef LOCAL_CUBEMAP_GROUP

		// A group's shadows (the twin of groupShadowWeights in src/probe/probeWeights.ts): a fragment
		// is shadowed by the probes whose projection box contains it (the openings of its own room),
		// each by its share of the blend, renormalized over those probes; where none contains it, as
		// with one probe outside its box, nothing shadows it. Slot i: localCubemaps[ i ] and its
		// coverage cube.
		uniform samplerCube localCubemapGroupShadowMaps[ LOCAL_CUBEMAP_GROUP ];
		uniform float localCubemapGroupShadowMaxLevel[ LOCAL_CUBEMAP_GROUP ];
		uniform float localCubemapGroupShadowFlipX[ LOCAL_CUBEMAP_GROUP ];

		// Each slot's share where its box contains the point, else 0; returns their sum.
		float localCubemapGroupShadowWeights( const in vec3 worldPoint, out float weights[ LOCAL_CUBEMAP_GROUP ] ) {

			localCubemapGroupShares( worldPoint, weights );
			float total = 0.0;

			for ( int i = 0; i < LOCAL_CUBEMAP_GROUP; i ++ ) {

				weights[ i ] = localCubemapContains( localCubemaps[ i ], worldPoint ) ? weights[ i ] : 0.0;
				total += weights[ i ];

			}

			return total;

		}

		// The weighted single-probe visibilities (a probe without weight costs no lookup).
		#define LOCAL_CUBEMAP_GROUP_SHADOW_STEP( i ) \
			if ( weights[ i ] > 0.0 ) sum += weights[ i ] * localCubemapShadowVisibility( localCubemaps[ i ], localCubemapGroupShadowMaps[ i ], \
				localCubemapGroupShadowMaxLevel[ i ], localCubemapGroupShadowFlipX[ i ], worldPosition, toLight, positional, softness );

		float localCubemapGroupShadowVisibility( const in float weights[ LOCAL_CUBEMAP_GROUP ], const in float total,
			const in vec3 worldPosition, const in vec3 toLight, const in bool positional, const in float softness ) {

			float sum = 0.0;
			LOCAL_CUBEMAP_GROUP_SHADOW_STEP( 0 )
			#if LOCAL_CUBEMAP_GROUP > 1
			LOCAL_CUBEMAP_GROUP_SHADOW_STEP( 1 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 2
			LOCAL_CUBEMAP_GROUP_SHADOW_STEP( 2 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 3
			LOCAL_CUBEMAP_GROUP_SHADOW_STEP( 3 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 4
			LOCAL_CUBEMAP_GROUP_SHADOW_STEP( 4 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 5
			LOCAL_CUBEMAP_GROUP_SHADOW_STEP( 5 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 6
			LOCAL_CUBEMAP_GROUP_SHADOW_STEP( 6 )
			#endif
			#if LOCAL_CUBEMAP_GROUP > 7
			LOCAL_CUBEMAP_GROUP_SHADOW_STEP( 7 )
			#endif

			return total > 0.0 ? sum / total : 1.0;

		}

		#undef LOCAL_CUBEMAP_GROUP_SHADOW_STEP

	#endif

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
	// Up to four lights, the components of one global vec4 (indexed by the step's literal): a global
	// array may live in memory on software rasterizers. Beyond four, the array the loop indexes.
	#if LOCAL_CUBEMAP_SHADOWS <= 4

		vec4 localCubemapShadowLightVisibilities;
		#define LOCAL_CUBEMAP_SHADOW_VISIBILITY( i ) localCubemapShadowLightVisibilities[ i ]

	#else

		float localCubemapShadowLightVisibility[ LOCAL_CUBEMAP_SHADOWS ];
		#define LOCAL_CUBEMAP_SHADOW_VISIBILITY( i ) localCubemapShadowLightVisibility[ i ]

	#endif

	#ifdef LOCAL_CUBEMAP_GROUP

		float localCubemapShadowLightVisibilityAt( const in LocalCubemapShadowLight light, const in float weights[ LOCAL_CUBEMAP_GROUP ], const in float total ) {

			vec3 toLight = light.origin - vLocalCubemapWorldPosition * light.positional;
			return localCubemapGroupShadowVisibility( weights, total, vLocalCubemapWorldPosition, toLight, light.positional > 0.5, light.softness );

		}

		void localCubemapShadowsBegin() {

			// The probes' weights once per fragment, for every light.
			float weights[ LOCAL_CUBEMAP_GROUP ];
			float total = localCubemapGroupShadowWeights( vLocalCubemapWorldPosition, weights );
			#define LOCAL_CUBEMAP_SHADOW_STEP( i ) LOCAL_CUBEMAP_SHADOW_VISIBILITY( i ) = localCubemapShadowLightVisibilityAt( localCubemapShadowLights[ i ], weights, total );
			LOCAL_CUBEMAP_SHADOW_EACH
			#undef LOCAL_CUBEMAP_SHADOW_STEP

		}

	#else

		float localCubemapShadowLightVisibilityAt( const in LocalCubemapShadowLight light ) {

			vec3 toLight = light.origin - vLocalCubemapWorldPosition * light.positional;
			return localCubemapShadowVisibility( vLocalCubemapWorldPosition, toLight, light.positional > 0.5, light.softness );

		}

		void localCubemapShadowsBegin() {

			#define LOCAL_CUBEMAP_SHADOW_STEP( i ) LOCAL_CUBEMAP_SHADOW_VISIBILITY( i ) = localCubemapShadowLightVisibilityAt( localCubemapShadowLights[ i ] );
			LOCAL_CUBEMAP_SHADOW_EACH
			#undef LOCAL_CUBEMAP_SHADOW_STEP

		}

	#endif

	bool localCubemapShadowSamePosition( const in vec3 expected, const in float squaredTolerance, const in vec3 view ) {

		vec3 d = expected - view;
		return dot( d, d ) <= squaredTolerance;

	}

	bool localCubemapShadowSameDirection( const in vec3 expected, const in vec3 view ) {

		return dot( expected, view ) >= 1.0 - LOCAL_CUBEMAP_SHADOW_MATCH * 0.01;

	}

	// Called inside three's light loops with the loop light's view-space uniforms: the precomputed
	// visibility of the shadowed light that matches, by selects, no branches. The last one listed
	// is looked at first, so of two lights at the same place the first one listed wins.

	float localCubemapPointLightVisibility( const in vec3 viewPosition ) {

		float visibility = 1.0;
		#define LOCAL_CUBEMAP_SHADOW_STEP( i ) visibility = localCubemapShadowSamePosition( LOCAL_CUBEMAP_SHADOW_VIEW_POSITION( i ).xyz, LOCAL_CUBEMAP_SHADOW_VIEW_POSITION( i ).w, viewPosition ) \
			? LOCAL_CUBEMAP_SHADOW_VISIBILITY( i ) : visibility;
		LOCAL_CUBEMAP_SHADOW_EACH
		#undef LOCAL_CUBEMAP_SHADOW_STEP
		return visibility;

	}

	float localCubemapSpotLightVisibility( const in vec3 viewPosition, const in vec3 viewDirection ) {

		float visibility = 1.0;
		#define LOCAL_CUBEMAP_SHADOW_STEP( i ) visibility = all( bvec2( \
			localCubemapShadowSamePosition( LOCAL_CUBEMAP_SHADOW_VIEW_POSITION( i ).xyz, LOCAL_CUBEMAP_SHADOW_VIEW_DIRECTION( i ).w, viewPosition ), \
			localCubemapShadowSameDirection( LOCAL_CUBEMAP_SHADOW_VIEW_DIRECTION( i ).xyz, viewDirection ) ) ) ? LOCAL_CUBEMAP_SHADOW_VISIBILITY( i ) : visibility;
		LOCAL_CUBEMAP_SHADOW_EACH
		#undef LOCAL_CUBEMAP_SHADOW_STEP
		return visibility;

	}

	float localCubemapDirectionalLightVisibility( const in vec3 viewDirection ) {

		float visibility = 1.0;
		#define LOCAL_CUBEMAP_SHADOW_STEP( i ) visibility = all( bvec2( \
			localCubemapShadowLights[ i ].type == LOCAL_CUBEMAP_DIRECTIONAL_LIGHT, \
			localCubemapShadowSameDirection( LOCAL_CUBEMAP_SHADOW_VIEW_DIRECTION( i ).xyz, viewDirection ) ) ) ? LOCAL_CUBEMAP_SHADOW_VISIBILITY( i ) : visibility;
		LOCAL_CUBEMAP_SHADOW_EACH
		#undef LOCAL_CUBEMAP_SHADOW_STEP
		return visibility;

	}

#endif
