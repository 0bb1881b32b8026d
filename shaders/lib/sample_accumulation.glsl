// Adding finished samples to the film sums (lib/film_bindings.glsl), for the megakernel and
// the wavefront's accumulate kernel: the non-finite guard and the run's counters (rays,
// non-finite samples, the path-length histogram). Samples of a pixel are added in
// sample-index order by both, so the sums do not depend on batch sizes, regeneration or the
// order paths finish in. Declare the kernel's local size before including this file
// (gl_WorkGroupSize is (1, 1, 1) until then).
//
// kWorkgroupCounters (GPUs): the counters gather in shared memory and reach the buffer once
// per workgroup, after a barrier, since a global atomic per sample would contend. Otherwise
// (CPU devices) each invocation adds to the buffer itself, with no barrier: lavapipe runs a
// kernel that has one as coroutines, which cost the megakernel 10-15% there, while its
// atomics per sample cost little (docs/notes/ceiling.md; per-invocation arrays and
// subgroup sums, tried instead, cost as much as the barrier).
#ifndef APERTURE_SAMPLE_ACCUMULATION_GLSL
#define APERTURE_SAMPLE_ACCUMULATION_GLSL

layout(constant_id = kSpecWorkgroupCounters) const bool kWorkgroupCounters = true;

shared uint sRays;
shared uint sNonFinite;
shared uint sPathLength[kPathLengthBins];

bool IsFinite(vec3 v) {
    // Bit tests: the compiler may assume arithmetic never yields NaN and drop isnan().
    uvec3 bits = floatBitsToUint(v) & 0x7f800000u;
    return all(notEqual(bits, uvec3(0x7f800000u)));
}

// Every invocation of the workgroup, first; then WaitForWorkgroup.
void ClearWorkgroupCounters(uint local) {
    if (!kWorkgroupCounters) return;
    if (local == 0u) {
        sRays = 0u;
        sNonFinite = 0u;
    }
    for (uint i = local; i < kPathLengthBins; i += gl_WorkGroupSize.x * gl_WorkGroupSize.y) {
        sPathLength[i] = 0u;
    }
}

// The workgroup's barrier where the counters (or `staged`, lib/placement.glsl's shared
// geometry) need one; none otherwise (a constant condition, so the flow stays uniform).
void WaitForWorkgroup(bool staged) {
    if (kWorkgroupCounters || staged) barrier();
}

// An invocation's rays and non-finite samples, once, after its last AddSample.
void CountInvocation(uint rays, uint nonFinite) {
    if (kWorkgroupCounters) {
        if (rays > 0u) atomicAdd(sRays, rays);
        if (nonFinite > 0u) atomicAdd(sNonFinite, nonFinite);
    } else {
        if (rays > 0u) atomicAdd(counters.rays, rays);
        if (nonFinite > 0u) atomicAdd(counters.nonFiniteSamples, nonFinite);
    }
}

// Radiance l of a sample whose path reached `surfacesHit` vertices.
void AddSample(vec3 l, uint surfacesHit, inout vec4 sum, inout vec4 sumSq, inout uint nonFinite) {
    if (kWorkgroupCounters) {
        atomicAdd(sPathLength[surfacesHit], 1u);
    } else {
        atomicAdd(counters.pathLength[surfacesHit], 1u);
    }
    if (IsFinite(l)) {
        sum += vec4(l, 1.0);
        sumSq += vec4(l * l, 0.0);
    } else {
        nonFinite += 1u;
    }
}

// Every invocation of the workgroup, last (after WaitForWorkgroup).
void FlushWorkgroupCounters(uint local) {
    if (!kWorkgroupCounters) return;
    if (local == 0u && sRays > 0u) atomicAdd(counters.rays, sRays);
    if (local == 0u && sNonFinite > 0u) atomicAdd(counters.nonFiniteSamples, sNonFinite);
    for (uint i = local; i < kPathLengthBins; i += gl_WorkGroupSize.x * gl_WorkGroupSize.y) {
        if (sPathLength[i] > 0u) atomicAdd(counters.pathLength[i], sPathLength[i]);
    }
}

#endif
