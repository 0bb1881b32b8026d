#version 460
// Extension rays: the nearest hit of every path in the queue (or, without compaction, of
// every live slot), stored in the path state for shade. Counts the rays and the paths in
// flight of this iteration (one atomic each per subgroup).
// With the material sort, also each entry's bin and the bins' counts (wf_sort.glsl).
// Built twice, like the megakernel: with APERTURE_MESHES and without.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "wavefront/wf_common.glsl"
#include "wavefront/wf_trace.glsl"
#include "wavefront/wf_sort.glsl"

layout(local_size_x = kWfGroupSize) in;

// Constant 0 is kTopIsLeaf (wf_trace.glsl); 1: no compaction.
layout(constant_id = 1) const uint kNoCompaction = 0u;
// 2: kMaterialSort* (wf_types.h).
layout(constant_id = 2) const uint kMaterialSort = 0u;

void main() {
    uint i = gl_GlobalInvocationID.x;
    bool inFlight;
    uint slot = i;
    if (kNoCompaction != 0u) {
        inFlight = i < PoolSize() && flags[i] != 0u;
    } else {
        inFlight = i < control.queue[CurrentQueue()];
        if (inFlight) slot = queues[CurrentQueue() * PoolSize() + i];
    }
    uint bin = 0u;
    if (inFlight) {
        vec4 o = pathOrigin[slot];
        vec4 d = pathDirection[slot];
        uint shape, triangle;
        vec2 bary;
        float t = TraceNearest(o.xyz, d.xyz, shape, triangle, bary);
        pathDirection[slot].w = t;
        pathInfo[slot].zw = uvec2(shape, triangle);
#ifdef APERTURE_MESHES
        pathBary[slot] = bary;
#endif
        if (kMaterialSort != kMaterialSortOff) {
            bin = MaterialBin(t, shape, pathInfo[slot].y);
            sortKeys[i] = bin;
        }
    }
    if (kMaterialSort != kMaterialSortOff) AddToBins(inFlight, bin, false);
    uint n = subgroupAdd(inFlight ? 1u : 0u);
    if (n > 0u && subgroupElect()) {
        atomicAdd(counters.rays, n);
        uint iter = control.iteration.x - 1u;
        if (iter < kWfTrackedIterations) atomicAdd(control.alive[iter], n);
    }
}
