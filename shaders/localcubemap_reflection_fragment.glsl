#if defined( USE_LOCAL_CUBEMAP ) && defined( LOCAL_CUBEMAP_REFLECTION )

	#ifdef LOCAL_CUBEMAP_WORLD_NORMAL

		{

			// Per-fragment reflection in place of MeshBasicMaterial's per-vertex vReflect.
			vec3 localCubemapView = isOrthographic
				? normalize( vec3( - viewMatrix[ 0 ][ 2 ], - viewMatrix[ 1 ][ 2 ], - viewMatrix[ 2 ][ 2 ] ) )
				: normalize( vLocalCubemapWorldPosition - cameraPosition );

			vec3 localCubemapNormal = normalize( vLocalCubemapWorldNormal );

			#ifdef DOUBLE_SIDED

				localCubemapNormal *= gl_FrontFacing ? 1.0 : - 1.0;

			#endif

			#ifdef ENVMAP_MODE_REFRACTION

				reflectVec = refract( localCubemapView, localCubemapNormal, refractionRatio );

			#else

				reflectVec = reflect( localCubemapView, localCubemapNormal );

			#endif

		}

	#endif

	#ifndef LOCAL_CUBEMAP_GROUP

		// A group corrects per probe, in its blend.
		reflectVec = localCubemapCorrectDirection( vLocalCubemapWorldPosition, reflectVec );

	#endif

#endif
