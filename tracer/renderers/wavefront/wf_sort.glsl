// Material sort of the wavefront queue (kMaterialSortBin), a counting sort in two places:
// extend computes each queue entry's bin (MaterialBin, wf_material_bin.glsl) and counts the
// bins; the sort kernel (wf_sort.comp) turns the counts into bin offsets and scatters the
// slots into sortedQueue.
// Both add to the per-bin counters with one atomic per bin present in a subgroup
// (AddToBins): a loop over the kWfSortBins bins in subgroup-uniform control flow, a ballot
// each, so it is correct for any subgroup size (8 on lavapipe, 32 on NVIDIA) and for
// partial subgroups, and relies on no reconvergence inside divergent code.
#ifndef APERTURE_WF_SORT_GLSL
#define APERTURE_WF_SORT_GLSL

#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require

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
