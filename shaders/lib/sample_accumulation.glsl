// Adding finished samples to the film sums (lib/film_bindings.glsl), for the megakernel and
// the wavefront's accumulate kernel: the NaN test hook, the non-finite guard and the
// workgroup's path-length histogram and non-finite count, added to the counters once per
// workgroup. Samples of a pixel are added in sample-index order by both, so the sums do not
// depend on batch sizes, regeneration or the order paths finish in. Declare the kernel's
// local size before including this file (gl_WorkGroupSize is (1, 1, 1) until then).
#ifndef APERTURE_SAMPLE_ACCUMULATION_GLSL
#define APERTURE_SAMPLE_ACCUMULATION_GLSL

shared uint sNonFinite;
shared uint sPathLength[kPathLengthBins];

bool IsFinite(vec3 v) {
    // Bit tests: the compiler may assume arithmetic never yields NaN and drop isnan().
    uvec3 bits = floatBitsToUint(v) & 0x7f800000u;
    return all(notEqual(bits, uvec3(0x7f800000u)));
}

// Every invocation of the workgroup, before a barrier.
void ClearWorkgroupCounters(uint local) {
    if (local == 0u) sNonFinite = 0u;
    for (uint i = local; i < kPathLengthBins; i += gl_WorkGroupSize.x * gl_WorkGroupSize.y) {
        sPathLength[i] = 0u;
    }
}

// Radiance l of sample `sampleIndex`, whose path reached `surfacesHit` vertices.
void AddSample(vec3 l, uint surfacesHit, uint sampleIndex, inout vec4 sum, inout vec4 sumSq,
               inout uint nonFinite) {
    if (pc.mode.y != 0u && sampleIndex % pc.mode.y == 0u) {
        l.y = uintBitsToFloat(0x7fc00000u);  // tests prove the NaN guard below counts
    }
    atomicAdd(sPathLength[surfacesHit], 1u);
    if (IsFinite(l)) {
        sum += vec4(l, 1.0);
        sumSq += vec4(l * l, 0.0);
    } else {
        nonFinite += 1u;
    }
}

// Every invocation of the workgroup, after a barrier that follows the last AddSample.
void FlushWorkgroupCounters(uint local) {
    if (local == 0u && sNonFinite > 0u) atomicAdd(counters.nonFiniteSamples, sNonFinite);
    for (uint i = local; i < kPathLengthBins; i += gl_WorkGroupSize.x * gl_WorkGroupSize.y) {
        if (sPathLength[i] > 0u) atomicAdd(counters.pathLength[i], sPathLength[i]);
    }
}

#endif
