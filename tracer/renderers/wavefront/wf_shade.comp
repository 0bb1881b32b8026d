#version 460
// One vertex of every path in the queue: the megakernel's PathVertex (lib/path_vertex.glsl)
// on the hit extend stored, with the path state loaded from and stored back to its slot
// (wf_path_state.glsl). The random stream is the megakernel's (pixel, sample, seed), resumed
// at the path's block, so both integrators draw the same numbers for the same sample; the
// shadow ray of next-event estimation is traced inline, as the megakernel traces it.
// Radiance goes to the sample's entry of the batch. Whether the path goes on: appended to the
// next queue or the free list here (atomic and subgroup compaction, wf_append.glsl), else
// flags[slot] for the kernel after shade (none: the count; scan: the prefix sum over slots).
// Built twice, like the megakernel: with APERTURE_MESHES and without; compiled again at run
// time with APERTURE_BAKED for the baked kernel (tracer/kernels/baked_kernel.h).
#extension GL_GOOGLE_include_directive : require
// [[branch]] in the baked scene's shadow test (tracer/kernels/baked_kernel.cpp)
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require

#include "wf_common.glsl"

// Before the libraries: they read gl_WorkGroupSize.
layout(local_size_x = kWfGroupSize) in;

#include "lib/scene.glsl"
#include "lib/path_vertex.glsl"
#include "wf_path_state.glsl"
#include "wf_append.glsl"

// Advances the path in `slot` by one vertex; false when it ends. shadowRays: rays traced.
bool ShadePath(uint slot, inout uint shadowRays) {
    uint k;
    PathState st = LoadPath(slot, k);
    bool goesOn = PathVertex(st, LoadHit(slot), shadowRays);
    if (goesOn) StorePath(slot, st);
    StoreRadiance(k, st);
    return goesOn;
}

void main() {
    StageGeometryAndWait(gl_LocalInvocationIndex);  // --geometry shared
    uint i = gl_GlobalInvocationID.x;
    uint slot;
    bool inFlight = SlotInFlight(i, kMaterialSort != kMaterialSortOff, slot);
    uint shadowRays = 0u;
    bool goesOn = inFlight && ShadePath(slot, shadowRays);
    if (kCompaction == kCompactionAtomic || kCompaction == kCompactionSubgroup) {
        AppendToQueues(inFlight, goesOn, slot);
    } else if (inFlight) {
        flags[slot] = goesOn ? 1u : 0u;  // by slot: none's slot is i; scan scans the slots
    }
    uint n = subgroupAdd(shadowRays);
    if (subgroupElect()) CountRays(n);
}
