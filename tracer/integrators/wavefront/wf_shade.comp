#version 460
// One vertex of every path in the queue: the megakernel's PathVertex (lib/path_vertex.glsl)
// on the hit extend stored, with the path state loaded from and stored back to its slot
// (wf_path_state.glsl). The random stream is the megakernel's (pixel, sample, seed), resumed
// at the path's block, so both integrators draw the same numbers for the same sample; the
// shadow ray of next-event estimation is traced inline, as the megakernel traces it.
// Radiance goes to the sample's entry of the batch; flags[i] says whether the path goes on
// (compaction reads it).
// Built twice, like the megakernel: with APERTURE_MESHES and without; compiled again at run
// time with APERTURE_BAKED for the baked kernel (tracer/render/baked_kernel.h).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "wf_common.glsl"

// Before the libraries: they read gl_WorkGroupSize.
layout(local_size_x = kWfGroupSize) in;

#include "lib/scene.glsl"
#include "lib/path_vertex.glsl"
#include "wf_path_state.glsl"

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
    if (inFlight) flags[i] = ShadePath(slot, shadowRays) ? 1u : 0u;
    uint n = subgroupAdd(shadowRays);
    if (n > 0u && subgroupElect()) atomicAdd(counters.rays, n);
}
