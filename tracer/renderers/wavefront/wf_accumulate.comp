#version 460
// After a batch: one thread per pixel adds its samples' radiance to the film sums in sample
// order with the megakernel's AddSample (lib/sample_accumulation.glsl), so the sums and stats
// come out in the same shape and do not depend on the order the paths finished in.
#extension GL_GOOGLE_include_directive : require

#include "wf_common.glsl"

// Before the libraries: they read gl_WorkGroupSize.
layout(local_size_x = kWorkgroupSize, local_size_y = kWorkgroupSize) in;

#include "lib/sample_accumulation.glsl"

void main() {
    uint local = gl_LocalInvocationIndex;
    ClearWorkgroupCounters(local);
    WaitForWorkgroup(false);
    uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x < pc.width && pixel.y < pc.height) {
        uint pixels = pc.width * pc.height;
        uint pixelIndex = pixel.y * pc.width + pixel.x;
        vec4 sum = filmSum[pixelIndex];
        vec4 sumSq = filmSumSq[pixelIndex];
        uint nonFinite = 0u;
        for (uint s = 0u; s < pc.sampleCount; ++s) {
            vec4 r = sampleRadiance[s * pixels + pixelIndex];
            uint surfacesHit = min(floatBitsToUint(r.a), kPathLengthBins - 1u);
            AddSample(r.rgb, surfacesHit, sum, sumSq, nonFinite);
        }
        filmSum[pixelIndex] = sum;
        filmSumSq[pixelIndex] = sumSq;
        CountInvocation(0u, nonFinite);
    }
    WaitForWorkgroup(false);
    FlushWorkgroupCounters(local);
}
