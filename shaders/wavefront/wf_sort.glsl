// Material sort of the wavefront queue (kMaterialSortBin), a counting sort in two places:
// extend computes each queue entry's bin (MaterialBin) and counts the bins; the sort kernel
// (wf_sort.comp) turns the counts into bin offsets and scatters the slots into sortedQueue.
// Both add to the per-bin counters with one atomic per bin present in a subgroup
// (AddToBins): a loop over the kWfSortBins bins in subgroup-uniform control flow, a ballot
// each, so it is correct for any subgroup size (8 on lavapipe, 32 on NVIDIA) and for
// partial subgroups, and relies on no reconvergence inside divergent code.
#ifndef APERTURE_WF_SORT_GLSL
#define APERTURE_WF_SORT_GLSL

#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require

#include "lib/medium.glsl"

// The branch shade takes for a path at distance t of `shape` (kNoHit: a miss) with the
// medium it travels in (kNoMedium: none). Mirrors the order of shade's tests: medium first,
// then miss, emitter, and the material's lobes (diffuse.a = P(mirror), specular.a =
// P(mirror) + P(dielectric), phong.a = exponent, lobe.x = P(Phong | remainder)).
uint MaterialBin(float t, uint shape, uint medium) {
    if (medium != kNoMedium) return kWfBinMedium;
    if (t == kNoHit) return kWfBinMiss;
    uvec4 info = shapes[shape].info;
    if (info.z != kNoEmitter) return kWfBinEmitter;
    GpuMaterial m = materials[info.y];
    if (m.specular.a <= 0.0) return m.phong.a > 0.0 && m.lobe.x > 0.0 ? kWfBinPhong : kWfBinDiffuse;
    if (m.diffuse.a >= 1.0) return kWfBinMirror;
    if (m.diffuse.a <= 0.0 && m.specular.a >= 1.0) return kWfBinGlass;
    return kWfBinMixed;
}

// Call from every invocation of the subgroup (uniform control flow). Lanes with `counted`
// add 1 to bin `bin` of control.sortCount (cursor false) or control.sortCursor (cursor true).
// Returns, for a counted lane, the exclusive start of its bin (the sum of sortCount over the
// bins before it: meaningful once extend's counts are complete) plus the value its +1 got
// (the lane's place within the bin, for cursor true).
uint AddToBins(bool counted, uint bin, bool cursor) {
    uint result = 0u;
    uint start = 0u;
    for (uint b = 0u; b < kWfSortBins; ++b) {
        bool mine = counted && bin == b;
        uvec4 ballot = subgroupBallot(mine);
        uint n = subgroupBallotBitCount(ballot);
        if (n > 0u) {  // subgroup-uniform
            uint base = 0u;
            if (subgroupElect()) {
                base = cursor ? atomicAdd(control.sortCursor[b], n) : atomicAdd(control.sortCount[b], n);
            }
            base = subgroupBroadcastFirst(base);
            if (mine) result = start + base + subgroupBallotExclusiveBitCount(ballot);
        }
        if (cursor) start += control.sortCount[b];
    }
    return result;
}

#endif
