// A camera path in flight, as both integrators keep it: the megakernel in registers, the
// wavefront in structure-of-arrays buffers between its kernels
// (tracer/renderers/wavefront/wf_path_state.glsl).
// PathVertex (lib/path_vertex.glsl) advances it by one vertex.
#ifndef APERTURE_PATH_STATE_GLSL
#define APERTURE_PATH_STATE_GLSL

#include "lib/scene.glsl"  // the buffers, push constants and SceneShape it reads

#include "lib/camera.glsl"
#include "lib/features.glsl"
#include "lib/light_face_density.glsl"  // [light-sampling] what MIS may reuse
#include "lib/medium.glsl"
#include "lib/rng.glsl"
#include "lib/sampler.glsl"  // [sampler] every random decision goes through it

struct PathState {
    vec3 origin;
    vec3 dir;
    vec3 radiance;
    vec3 throughput;
    float prevPdf;      // solid-angle density of the last BSDF sample
    vec3 prevPoint;     // where that sample was drawn: light pdfs depend on it
    bool prevSpecular;  // camera rays and delta lobes: no MIS on the next emitter hit
    // [light-sampling] what NEE at prevPoint leaves MIS at the next emitter hit
    // (lib/light_face_density.glsl): kept by the megakernel on GPUs only.
    LightFaceDensity prevLight;
    uint medium;        // material whose interior the path is in (entered by refraction)
    uint bounce;
    uint surfacesHit;   // vertices reached: surface hits and medium scattering events
    Sampler rng;        // [sampler] the sample's random numbers (lib/sampler.glsl)
};

// [sampler] [light-sampling] The estimator's choices are specialization constants
// (shared/spec_constants.h), so the driver removes the samplers a render does not use.
layout(constant_id = kSpecSampler) const uint kSamplerKind = kSamplerIndependent;
layout(constant_id = kSpecLightSampling) const uint kLightSamplingKind = kLightSamplingArea;

// [sampler] The sampler --sampler chose (kSamplerKind; its strata in pc.samplerMode and w,
// shared/gpu_types.h) for the sample whose stream is `stream` (pixel index, sample index, seed,
// next block of the independent sampler): both integrators build it from the same four
// numbers, so they draw the same.
Sampler PathSampler(uvec4 stream) {
    Sampler s = StartSampler(kSamplerKind, pc.strataSamples, pc.samplerMode >> 16u, stream.x, stream.y, stream.z);
    s.rng.w = stream.w;
    return s;
}

// [light-sampling] --light-sampling's kLightSampling*.
uint LightSamplingMode() { return kLightSamplingKind; }

// The camera path of one sample: rng is the sample's sampler at its start. Sets the shutter
// time (gShutterTime) of the sample first, with motion blur.
PathState StartPath(Sampler rng, uvec2 pixel) {
    PathState st;
    if (kMotionBlur) gShutterTime = SampleShutterTime(rng);  // [sampler]
    st.dir = CameraRay(SampleCamera(rng), pixel, st.origin);   // [sampler]
    st.radiance = vec3(0.0);
    st.throughput = vec3(1.0);
    st.prevPdf = 0.0;
    st.prevPoint = vec3(0.0);
    st.prevSpecular = true;
    st.prevLight = NoLightFaceDensity();
    st.medium = kNoMedium;
    st.bounce = 0u;
    st.surfacesHit = 0u;
    st.rng = rng;
    return st;
}

#endif
