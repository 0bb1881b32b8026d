#version 460
// Camera paths into free slots: the megakernel's camera ray and random stream for sample id
// k (pixel k mod pixels, sample k / pixels of the batch), so a finished path's slot is
// refilled with the next sample of the batch until every pixel has its samples.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require

#include "wavefront/wf_common.glsl"
#include "lib/medium.glsl"
#include "lib/rng.glsl"
#include "lib/sampling.glsl"

layout(local_size_x = kWfGroupSize) in;

// 0: thread j fills free slot j of the list compaction made (dispatched indirectly over
// the slots setup chose); 1 (no compaction): thread = slot, over all slots; dead slots
// claim sample ids with one atomic per subgroup.
layout(constant_id = 0) const uint kNoCompaction = 0u;

vec3 CameraRay(vec4 u, uvec2 pixel, out vec3 origin) {
    vec2 film = vec2(pixel) + u.xy;
    float sx = 2.0 * film.x / float(pc.image.x) - 1.0;
    float sy = 1.0 - 2.0 * film.y / float(pc.image.y);
    vec3 onPlane = pc.eye.xyz + pc.eye.w * (pc.forward.xyz + pc.right.xyz * (pc.forward.w * sx) +
                                            pc.up.xyz * (pc.right.w * sy));
    float lensRadius = pc.up.w;
    if (lensRadius > 0.0) {
        vec3 focus = pc.eye.xyz + normalize(onPlane - pc.eye.xyz) * pc.lens.x;
        vec2 d = SampleConcentricDisk(u.zw);
        origin = onPlane + lensRadius * (pc.right.xyz * d.x + pc.up.xyz * d.y);
        return normalize(focus - origin);
    }
    origin = pc.eye.xyz;
    return normalize(onPlane - pc.eye.xyz);
}

void StartPath(uint slot, uint k) {
    uvec4 rng = PathRng(k, 0u);
    uint pixel = PixelOfSample(k);
    vec3 origin;
    vec3 dir = CameraRay(NextRand4(rng), uvec2(pixel % pc.image.x, pixel / pc.image.x), origin);
    pathOrigin[slot] = vec4(origin, 0.0);
    pathDirection[slot] = vec4(dir, kNoHit);
    pathThroughput[slot] = vec4(vec3(1.0), uintBitsToFloat(PackPathBits(rng.w, 0u, true)));
    pathInfo[slot] = uvec4(k, kNoMedium, 0u, 0u);
    sampleRadiance[k] = vec4(0.0);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (kNoCompaction == 0u) {
        if (i >= control.iteration.y) return;
        uint slot = freeSlots[i];
        StartPath(slot, control.samples.z + i);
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
        StartPath(i, k);
        flags[i] = 1u;
    }
}
