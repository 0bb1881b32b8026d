#version 460
// Megakernel path tracer: one thread per pixel runs `samples` complete paths and adds each
// to the film in sample order, so the sums are the same whatever the batch sizes. The
// estimator is lib/path_vertex.glsl's, shared with the wavefront integrator; this kernel is
// only its scheduling: trace, vertex, repeat.
#extension GL_GOOGLE_include_directive : require
// [[branch]] in the baked scene's shadow test (tracer/kernels/baked_kernel.cpp)
#extension GL_EXT_control_flow_attributes : require

#include "shared/gpu_types.h"

layout(local_size_x = kWorkgroupSize, local_size_y = kWorkgroupSize) in;

// Built twice: with APERTURE_MESHES (scenes with meshes) and without, so that scenes of cubes
// and spheres carry no triangle code (on lavapipe its mere presence costs about 40%).
#include "lib/scene.glsl"
#include "lib/features.glsl"
#include "lib/film_bindings.glsl"
#include "lib/camera.glsl"
#include "lib/path_state.glsl"
#include "lib/path_vertex.glsl"
#include "lib/sample_accumulation.glsl"
#include "lib/trace.glsl"

// Path regeneration: on where idle SIMD lanes cost time (GPUs); off on lavapipe, which runs
// every branch under a mask and so would pay the restart code in every iteration
// (docs/notes/kernel-builds.md). With it, main() starts a lane's next sample as soon as its path ends, so
// that a subgroup runs for about the mean of its lanes' path lengths instead of the longest
// one's (Russian roulette makes these far apart); without, each sample's path runs to its
// end before the next.
layout(constant_id = kSpecRegeneratePaths) const bool kRegeneratePaths = false;

// --adaptive: a pixel's samples end at sampleEnd[pixel] (the pilot's counts, fixed before any
// of them is drawn), so a dispatch of pc.sampleCount samples from pc.firstSample renders only
// those below it. Off, every pixel takes the dispatch's samples.
layout(constant_id = kSpecAdaptive) const bool kAdaptive = false;
layout(std430, binding = kBindingSampleEnd) readonly buffer SampleEnd { uint sampleEnd[]; };

uint PixelSampleCount(uint pixelIndex) {
    if (!kAdaptive) return pc.sampleCount;
    uint end = sampleEnd[pixelIndex];
    return end > pc.firstSample ? min(pc.sampleCount, end - pc.firstSample) : 0u;
}

// One vertex of the path; false when the path has ended (its estimate is then st.radiance).
bool Bounce(inout PathState st, inout uint rays) {
    SceneHit hit = TraceNearest(st.origin, st.dir);
    rays += 1u;
    return PathVertex(st, hit, rays);
}

void main() {
    uint local = gl_LocalInvocationIndex;
    ClearWorkgroupCounters(local);
    StageGeometry(local);  // --geometry shared; the wait below covers it
    WaitForWorkgroup(kGeometryPlacement == kPlacementShared);

    uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x < pc.width && pixel.y < pc.height) {
        uint pixelIndex = pixel.y * pc.width + pixel.x;
        vec4 sum = filmSum[pixelIndex];
        vec4 sumSq = filmSumSq[pixelIndex];
        uint rays = 0u;
        uint nonFinite = 0u;
        // [sampler] Sample s of this dispatch is the pixel's sample pc.firstSample + s.
        uvec4 first = uvec4(pixelIndex, pc.firstSample, pc.seed, 0u);  // sample s: + (0, s, 0, 0)
        uint samples = PixelSampleCount(pixelIndex);
        if (kRegeneratePaths) {
            uint s = 0u;
            PathState st;
            if (samples > 0u) st = StartPath(PathSampler(first), pixel);
            while (s < samples) {
                if (Bounce(st, rays)) continue;
                AddSample(st.radiance, st.surfacesHit, sum, sumSq, nonFinite);
                if (++s < samples) st = StartPath(PathSampler(first + uvec4(0u, s, 0u, 0u)), pixel);
            }
        } else {
            for (uint s = 0u; s < samples; ++s) {
                PathState st = StartPath(PathSampler(first + uvec4(0u, s, 0u, 0u)), pixel);
                while (Bounce(st, rays)) {
                }
                AddSample(st.radiance, st.surfacesHit, sum, sumSq, nonFinite);
            }
        }
        filmSum[pixelIndex] = sum;
        filmSumSq[pixelIndex] = sumSq;
        CountInvocation(rays, nonFinite);
    }
    WaitForWorkgroup(false);
    FlushWorkgroupCounters(local);
}
