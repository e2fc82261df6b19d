#include <common>
#include <localcubemap_pars_fragment>
#include <localcubemap_group_pars_fragment>
#include <localcubemap_group_reflection_pars_fragment>
#include <stereoreflector_pars_fragment>
#include <logdepthbuf_pars_fragment>

void main() {

	#include <logdepthbuf_fragment>
	#include <stereoreflector_fragment>
	gl_FragColor = vec4( reflectorColor, 1.0 );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>

}
