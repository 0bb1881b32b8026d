#version 460
// Stream compaction after shade: the surviving paths' slots go to the next queue, the dead
// ones to the free list that generate refills. Order is not kept (neither variant needs
// it: a sample's result does not depend on where its path sits in a queue).
// By kCompaction (wf_common.glsl):
//   kCompactionNone: only counts the survivors (subgroupAdd, one atomic per
//          subgroup), so the host can tell when the batch is done;
//   kCompactionAtomic: one atomicAdd per path on the queue or free-list counter;
//   kCompactionSubgroup: subgroupBallot, one atomicAdd per subgroup for each list and the lane's slot
//          from subgroupBallotExclusiveBitCount; any subgroup size (8 on lavapipe, 32 on
//          NVIDIA), full or not.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "wf_common.glsl"

layout(local_size_x = kWfGroupSize) in;

// With the material sort, shade ran over sortedQueue, so its entries are the ones the flags
// describe.
void main() {
    uint i = gl_GlobalInvocationID.x;
    uint cur = CurrentQueue();
    uint next = NextQueue();
    uint pool = PoolSize();
    if (kNoCompaction) {
        uint alive = subgroupAdd(i < pool && flags[i] != 0u ? 1u : 0u);
        if (alive > 0u && subgroupElect()) atomicAdd(control.queue[next], alive);
        return;
    }
    bool valid = i < control.queue[cur];
    bool alive = valid && flags[i] != 0u;
    bool dead = valid && !alive;
    uint slot = 0u;
    if (valid) slot = kMaterialSort != kMaterialSortOff ? sortedQueue[i] : queues[cur * pool + i];
    if (kCompaction == kCompactionAtomic) {
        if (alive) queues[next * pool + atomicAdd(control.queue[next], 1u)] = slot;
        if (dead) freeSlots[atomicAdd(control.queue.z, 1u)] = slot;
        return;
    }
    uvec4 aliveBallot = subgroupBallot(alive);
    uvec4 deadBallot = subgroupBallot(dead);
    uint aliveCount = subgroupBallotBitCount(aliveBallot);
    uint deadCount = subgroupBallotBitCount(deadBallot);
    uint aliveBase = 0u, deadBase = 0u;
    if (subgroupElect()) {
        if (aliveCount > 0u) aliveBase = atomicAdd(control.queue[next], aliveCount);
        if (deadCount > 0u) deadBase = atomicAdd(control.queue.z, deadCount);
    }
    aliveBase = subgroupBroadcastFirst(aliveBase);
    deadBase = subgroupBroadcastFirst(deadBase);
    if (alive) queues[next * pool + aliveBase + subgroupBallotExclusiveBitCount(aliveBallot)] = slot;
    if (dead) freeSlots[deadBase + subgroupBallotExclusiveBitCount(deadBallot)] = slot;
}
