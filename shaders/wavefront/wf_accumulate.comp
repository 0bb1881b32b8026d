#version 460
// After a batch: one thread per pixel adds its samples' radiance to the film sums in sample
// order, exactly as the megakernel does (sum.rgb, sum.a = finite samples, sumSq.rgb), with
// its NaN test hook, non-finite count and path-length histogram, so the sums and stats come
// out in the same shape and do not depend on the order the paths finished in.
#extension GL_GOOGLE_include_directive : require

#include "wavefront/wf_common.glsl"

layout(local_size_x = kWorkgroupSize, local_size_y = kWorkgroupSize) in;

shared uint sNonFinite;
shared uint sPathLength[kPathLengthBins];

bool IsFinite(vec3 v) {
    // Bit tests: the compiler may assume arithmetic never yields NaN and drop isnan().
    uvec3 bits = floatBitsToUint(v) & 0x7f800000u;
    return all(notEqual(bits, uvec3(0x7f800000u)));
}

void main() {
    uint local = gl_LocalInvocationIndex;
    if (local == 0u) sNonFinite = 0u;
    for (uint i = local; i < kPathLengthBins; i += kWorkgroupSize * kWorkgroupSize) sPathLength[i] = 0u;
    barrier();
    uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x < pc.image.x && pixel.y < pc.image.y) {
        uint pixels = pc.image.x * pc.image.y;
        uint pixelIndex = pixel.y * pc.image.x + pixel.x;
        vec4 sum = filmSum[pixelIndex];
        vec4 sumSq = filmSumSq[pixelIndex];
        uint nonFinite = 0u;
        for (uint s = 0u; s < pc.image.w; ++s) {
            vec4 r = sampleRadiance[s * pixels + pixelIndex];
            vec3 l = r.rgb;
            if (pc.mode.y != 0u && (pc.image.z + s) % pc.mode.y == 0u) {
                l.y = uintBitsToFloat(0x7fc00000u);  // tests prove the NaN guard below counts
            }
            atomicAdd(sPathLength[min(floatBitsToUint(r.a), kPathLengthBins - 1u)], 1u);
            if (IsFinite(l)) {
                sum += vec4(l, 1.0);
                sumSq += vec4(l * l, 0.0);
            } else {
                nonFinite += 1u;
            }
        }
        filmSum[pixelIndex] = sum;
        filmSumSq[pixelIndex] = sumSq;
        if (nonFinite > 0u) atomicAdd(sNonFinite, nonFinite);
    }
    barrier();
    if (local == 0u && sNonFinite > 0u) atomicAdd(counters.nonFiniteSamples, sNonFinite);
    for (uint i = local; i < kPathLengthBins; i += kWorkgroupSize * kWorkgroupSize) {
        if (sPathLength[i] > 0u) atomicAdd(counters.pathLength[i], sPathLength[i]);
    }
}
