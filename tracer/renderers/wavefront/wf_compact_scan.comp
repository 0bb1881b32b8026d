#version 460
// Scan-based compaction over the path slots, in three dispatches, no inter-workgroup waiting
// (Vulkan does not promise forward progress between workgroups, so no decoupled look-back):
//   phase 0: each block of kWfScanGroupSize slots counts its live paths (flags[slot], which
//            shade wrote);
//   phase 1: one workgroup turns the block counts into exclusive offsets (and writes the
//            new queue length and the number of free slots);
//   phase 2: each block rescans its flags and scatters: a live slot at exclusive rank r goes
//            to next queue[offset + r], a free one at slot s to free list [s - offset - r].
// Both lists come out in slot order, so the next iteration's kernels, which read the path
// state at queue[i], read it nearly in order: an append in arrival order scatters those reads
// over the whole pool once slots have been recycled a few times, and each vec4 of a path's
// state costs a memory transaction of its own.
// The block scan uses subgroupInclusiveAdd and one shared total per subgroup, so it works
// for any subgroup size (gl_NumSubgroups subgroups, the last possibly partial).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "wf_common.glsl"

layout(local_size_x = kWfScanGroupSize) in;

layout(constant_id = kSpecScanPhase) const uint kPhase = 0u;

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
    uint count = pool;  // every slot: live or free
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
    uint aliveBefore = blockSums[gl_WorkGroupID.x] + rank;
    if (alive != 0u) {
        queues[next * pool + aliveBefore] = i;
    } else {
        freeSlots[i - aliveBefore] = i;
    }
}
