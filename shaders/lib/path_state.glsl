// A camera path in flight, as both integrators keep it: the megakernel in registers, the
// wavefront in structure-of-arrays buffers between its kernels (wavefront/wf_path_state.glsl).
// PathVertex (lib/path_vertex.glsl) advances it by one vertex.
// Include after lib/scene.glsl.
#ifndef APERTURE_PATH_STATE_GLSL
#define APERTURE_PATH_STATE_GLSL

#include "lib/camera.glsl"
#include "lib/features.glsl"
#include "lib/medium.glsl"
#include "lib/rng.glsl"

struct PathState {
    vec3 origin;
    vec3 dir;
    vec3 radiance;
    vec3 throughput;
    float prevPdf;      // solid-angle density of the last BSDF sample
    vec3 prevPoint;     // where that sample was drawn: light pdfs depend on it
    bool prevSpecular;  // camera rays and delta lobes: no MIS on the next emitter hit
    uint medium;        // material whose interior the path is in (entered by refraction)
    uint bounce;
    uint surfacesHit;   // vertices reached: surface hits and medium scattering events
    uvec4 rng;          // (pixel, sample index, seed, next dimension block)
};

// The camera path of one sample: rng is the sample's stream at block 0. Sets the shutter
// time (gShutterTime) of the sample first, with motion blur.
PathState StartPath(uvec4 rng, uvec2 pixel) {
    PathState st;
    if (kMotionBlur) gShutterTime = ShutterTime(rng);
    st.dir = CameraRay(NextRand4(rng), pixel, st.origin);
    st.radiance = vec3(0.0);
    st.throughput = vec3(1.0);
    st.prevPdf = 0.0;
    st.prevPoint = vec3(0.0);
    st.prevSpecular = true;
    st.medium = kNoMedium;
    st.bounce = 0u;
    st.surfacesHit = 0u;
    st.rng = rng;
    return st;
}

#endif
