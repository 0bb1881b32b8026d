#version 460
// Scan-based compaction in three dispatches, no inter-workgroup waiting (Vulkan does not
// promise forward progress between workgroups, so no decoupled look-back):
//   phase 0: each block of kWfScanGroupSize queue entries counts its survivors;
//   phase 1: one workgroup turns the block counts into exclusive offsets (and writes the
//            new queue length and the number of dead paths);
//   phase 2: each block rescans its flags and scatters: a survivor at exclusive rank r
//            goes to next queue[offset + r], a dead path at position i to free list
//            [i - offset - r]. Order is kept in both lists.
// The block scan uses subgroupInclusiveAdd and one shared total per subgroup, so it works
// for any subgroup size (gl_NumSubgroups subgroups, the last possibly partial).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "wf_common.glsl"

layout(local_size_x = kWfScanGroupSize) in;

layout(constant_id = kSpecScanPhase) const uint kPhase = 0u;
// With the material sort, the flags describe sortedQueue's entries (wf_shade.comp).

shared uint sSubgroupTotals[kWfScanGroupSize];
shared uint sBlockTotal;

// Exclusive prefix sum of v over the workgroup; the workgroup's total in sBlockTotal.
uint WorkgroupExclusiveAdd(uint v) {
    uint inclusive = subgroupInclusiveAdd(v);
    uint total = subgroupAdd(v);
    if (subgroupElect()) sSubgroupTotals[gl_SubgroupID] = total;
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        uint running = 0u;
        for (uint s = 0u; s < gl_NumSubgroups; ++s) {
            uint t = sSubgroupTotals[s];
            sSubgroupTotals[s] = running;
            running += t;
        }
        sBlockTotal = running;
    }
    barrier();
    return sSubgroupTotals[gl_SubgroupID] + inclusive - v;
}

void main() {
    uint cur = CurrentQueue();
    uint next = NextQueue();
    uint pool = PoolSize();
    uint count = control.queue[cur];
    if (kPhase == 1u) {
        // One workgroup: thread j scans blocks [j * per, (j + 1) * per) sequentially.
        uint blocks = (count + kWfScanGroupSize - 1u) / kWfScanGroupSize;
        uint per = (blocks + kWfScanGroupSize - 1u) / kWfScanGroupSize;
        uint first = gl_LocalInvocationIndex * per;
        uint sum = 0u;
        for (uint b = first; b < min(first + per, blocks); ++b) sum += blockSums[b];
        uint offset = WorkgroupExclusiveAdd(sum);
        for (uint b = first; b < min(first + per, blocks); ++b) {
            uint c = blockSums[b];
            blockSums[b] = offset;
            offset += c;
        }
        if (gl_LocalInvocationIndex == 0u) {
            control.queue[next] = sBlockTotal;
            control.queue.z = count - sBlockTotal;
        }
        return;
    }
    uint i = gl_GlobalInvocationID.x;
    bool valid = i < count;
    uint alive = valid && flags[i] != 0u ? 1u : 0u;
    uint rank = WorkgroupExclusiveAdd(alive);
    if (kPhase == 0u) {
        if (gl_LocalInvocationIndex == 0u) blockSums[gl_WorkGroupID.x] = sBlockTotal;
        return;
    }
    if (!valid) return;
    uint slot = kMaterialSort != kMaterialSortOff ? sortedQueue[i] : queues[cur * pool + i];
    uint aliveBefore = blockSums[gl_WorkGroupID.x] + rank;
    if (alive != 0u) {
        queues[next * pool + aliveBefore] = slot;
    } else {
        freeSlots[i - aliveBefore] = slot;
    }
}
