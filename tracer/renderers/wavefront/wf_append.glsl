// Compaction by appending (kCompactionAtomic, kCompactionSubgroup), run at the end of shade:
// the surviving path's slot goes to the next queue, a finished one's to the free list that
// generate refills. Order is not kept: a sample's result does not depend on where its path
// sits in a queue.
//   atomic:   one atomicAdd per path on the queue or free-list counter;
//   subgroup: subgroupBallot, one atomicAdd per subgroup for each list and the lane's place
//             from subgroupBallotExclusiveBitCount; any subgroup size (8 on lavapipe, 32 on
//             NVIDIA), full or not.
#ifndef APERTURE_WF_APPEND_GLSL
#define APERTURE_WF_APPEND_GLSL

#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require

// Call from every invocation of the subgroup (uniform control flow): `valid` lanes had a path
// this iteration, in `slot`; `alive` ones go on.
void AppendToQueues(bool valid, bool alive, uint slot) {
    uint next = NextQueue();
    uint pool = PoolSize();
    bool dead = valid && !alive;
    alive = valid && alive;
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

#endif
