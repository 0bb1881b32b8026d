#version 460
// After shade without compaction (kCompactionNone): counts the surviving paths (subgroupAdd,
// one atomic per subgroup) into the next queue's length, so the host can tell when the batch
// is done. The appending variants compact inside shade (wf_append.glsl), scan in
// wf_compact_scan.comp.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "wf_common.glsl"

layout(local_size_x = kWfGroupSize) in;

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint alive = subgroupAdd(i < PoolSize() && flags[i] != 0u ? 1u : 0u);
    if (alive > 0u && subgroupElect()) atomicAdd(control.queue[NextQueue()], alive);
}
