#version 460
// One thread, once per iteration, before generate: decides how many finished paths are
// regenerated (the free slots, as far as the batch has samples left), appends them to the
// current queue and writes the indirect dispatch sizes of the iteration's kernels. Queue
// lengths never leave the GPU.
#extension GL_GOOGLE_include_directive : require

#include "wf_common.glsl"

layout(local_size_x = 1) in;

uint Groups(uint n, uint size) { return (n + size - 1u) / size; }

void main() {
    uint cur = CurrentQueue();
    uint pool = PoolSize();
    uint iter = control.iteration.x;
    if (kMaterialSort != kMaterialSortOff) {
        // This iteration's bin counts start from zero; last iteration's go to the totals.
        for (uint b = 0u; b < kWfSortBins; ++b) {
            control.sortTotal[b] += control.sortCount[b];
            control.sortCount[b] = 0u;
            control.sortCursor[b] = 0u;
        }
    }
    if (kNoCompaction) {
        // Generate and count over every slot; the count kernel left the survivors in
        // queue[cur]. Samples are claimed by atomics in generate.
        control.queue[1u - cur] = 0u;
        control.iteration.x = iter + 1u;
        return;
    }
    uint next = control.samples.x;
    uint total = control.samples.y;
    uint generated = min(control.queue.z, total - next);
    uint alive = control.queue[cur];
    control.samples.z = next;
    control.samples.w = alive;
    control.samples.x = next + generated;
    control.iteration.y = generated;
    control.generateArgs = uvec4(Groups(generated, kWfGroupSize), 1u, 1u, 0u);
    alive += generated;
    control.queue[cur] = alive;
    // Extend traces one ray per queue entry: counted here, not by atomics in extend.
    control.rays[0] += alive;
    if (iter < kWfTrackedIterations) control.alive[iter] = alive;
    control.queue[1u - cur] = 0u;
    // The free list is rebuilt by this iteration's compaction. Slots left unused here stay
    // free for good: generated < free only once the batch has no samples left.
    control.queue.z = 0u;
    control.pathArgs = uvec4(Groups(alive, kWfGroupSize), 1u, 1u, 0u);
    control.scanArgs = uvec4(Groups(pool, kWfScanGroupSize), 1u, 1u, 0u);  // over every slot
    control.iteration.x = iter + 1u;
}
