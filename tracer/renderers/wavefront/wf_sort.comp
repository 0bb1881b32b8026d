#version 460
// Material sort, the scatter of the counting sort (wf_sort.glsl): after extend has written
// every queue entry's bin and counted the bins, thread i puts the slot of entry i of the
// current queue at sortedQueue[start of its bin + its place in the bin]. Shade and
// compaction then read sortedQueue, so shade's subgroups see paths of one material class
// (only the subgroups that straddle a bin boundary mix, at most kWfSortBins - 1 of them).
// The order within a bin is whatever the atomics give: no result depends on it, since each
// path's computation reads only its own state and accumulate sums in sample order.
// Dispatched indirectly over the queue, like extend.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require

#include "wf_common.glsl"
#include "wf_sort.glsl"

layout(local_size_x = kWfGroupSize) in;

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint cur = CurrentQueue();
    bool valid = i < control.queue[cur];
    uint bin = valid ? sortKeys[i] : 0u;
    uint position = AddToBins(valid, bin, true);
    if (valid) sortedQueue[position] = queues[cur * PoolSize() + i];
}
