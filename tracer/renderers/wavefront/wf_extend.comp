#version 460
// Extension rays: the nearest hit of every path in the queue (or, without compaction, of
// every live slot), traced by lib/trace.glsl as the megakernel traces (the one-leaf loop,
// the BVH, or the baked scene's loop) at the sample's shutter time, and stored in the path
// state for shade. Without compaction it counts the rays and the paths in flight of this
// iteration (one atomic each per subgroup); with a queue, setup knows both from its length.
// With the material sort, also each entry's bin and the bins' counts (wf_sort.glsl).
// Built twice, like the megakernel: with APERTURE_MESHES and without; compiled again at run
// time with APERTURE_BAKED for the baked kernel (tracer/kernels/baked_kernel.h).
#extension GL_GOOGLE_include_directive : require
// [[branch]] in the baked scene's shadow test (tracer/kernels/baked_kernel.cpp)
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "wf_common.glsl"

// Before the libraries: they read gl_WorkGroupSize.
layout(local_size_x = kWfGroupSize) in;

#include "lib/scene.glsl"
#include "lib/trace.glsl"
#include "lib/path_state.glsl"
#include "wf_material_bin.glsl"
#include "wf_path_state.glsl"
#include "wf_sort.glsl"

void main() {
    StageGeometryAndWait(gl_LocalInvocationIndex);  // --geometry shared
    uint i = gl_GlobalInvocationID.x;
    uint slot;
    bool inFlight = SlotInFlight(i, false, slot);
    uint bin = 0u;
    if (inFlight) {
        ResumeShutterTime(slot);
        SceneHit hit = TraceNearest(pathOrigin[slot].xyz, pathDirection[slot].xyz);
        pathDirection[slot].w = hit.t;
        pathInfo[slot].zw = uvec2(hit.shape, hit.triangle);
#ifdef APERTURE_MESHES
        pathBary[slot] = hit.bary;
#endif
        if (kMaterialSort != kMaterialSortOff) {
            bin = MaterialBin(hit.t, hit.shape, pathInfo[slot].y);
            sortKeys[i] = bin;
        }
    }
    if (kMaterialSort != kMaterialSortOff) AddToBins(inFlight, bin, false);
    // With a queue, setup counted this iteration's rays and paths from the queue's length.
    if (!kNoCompaction) return;
    uint n = subgroupAdd(inFlight ? 1u : 0u);
    if (n > 0u && subgroupElect()) {
        CountRays(n);
        uint iter = control.iteration.x - 1u;
        if (iter < kWfTrackedIterations) atomicAdd(control.alive[iter], n);
    }
}
