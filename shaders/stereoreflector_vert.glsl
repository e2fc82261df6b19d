#include <common>
#include <localcubemap_pars_vertex>
#include <stereoreflector_pars_vertex>
#include <logdepthbuf_pars_vertex>

void main() {

	vec3 transformed = vec3( position );
	#include <localcubemap_vertex>
	#include <stereoreflector_vertex>
	gl_Position = projectionMatrix * modelViewMatrix * vec4( transformed, 1.0 );
	#include <logdepthbuf_vertex>

}
