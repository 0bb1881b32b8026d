#version 460
// Camera paths into free slots: the megakernel's StartPath (lib/path_state.glsl: camera ray,
// shutter time, random stream) for sample id k (pixel k mod pixels, sample k / pixels of the
// batch), so a finished path's slot is refilled with the next sample of the batch until every
// pixel has its samples.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require

#include "wf_common.glsl"

// Before the libraries: they read gl_WorkGroupSize.
layout(local_size_x = kWfGroupSize) in;

#include "lib/scene.glsl"
#include "lib/features.glsl"
#include "lib/camera.glsl"
#include "lib/path_state.glsl"
#include "wf_path_state.glsl"

// With a queue, thread j fills free slot j of the list compaction made (dispatched
// indirectly over the slots setup chose); without compaction, thread = slot, over all
// slots, and dead slots claim sample ids with one atomic per subgroup.
void GeneratePath(uint slot, uint k) {
    uint pixel = PixelOfSample(k);
    PathState st = StartPath(PathSampler(PathRng(k, 0u)), uvec2(pixel % pc.width, pixel / pc.width));
    StorePath(slot, st);
    pathInfo[slot] = uvec4(k, st.medium, 0u, 0u);
    sampleRadiance[k] = vec4(0.0);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (!kNoCompaction) {
        if (i >= control.iteration.y) return;
        uint slot = freeSlots[i];
        GeneratePath(slot, control.samples.z + i);
        queues[CurrentQueue() * PoolSize() + control.samples.w + i] = slot;
        return;
    }
    // No compaction: every dead slot asks for a sample id.
    bool want = i < PoolSize() && flags[i] == 0u && control.samples.x < control.samples.y;
    uvec4 ballot = subgroupBallot(want);
    uint n = subgroupBallotBitCount(ballot);
    if (n == 0u) return;
    uint base = 0u;
    if (subgroupElect()) base = atomicAdd(control.samples.x, n);
    base = subgroupBroadcastFirst(base);
    uint k = base + subgroupBallotExclusiveBitCount(ballot);
    if (want && k < control.samples.y) {
        GeneratePath(i, k);
        flags[i] = 1u;
    }
}
