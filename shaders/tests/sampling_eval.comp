#version 460
// Evaluates the tracer's warps (lib/sampling.glsl) and random numbers (lib/rng.glsl) for
// arrays of inputs, so host tests check the shipped GLSL rather than a C++ copy of it.
#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"
#include "tests/test_types.h"

layout(local_size_x = kTestWorkgroupSize) in;
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };
layout(push_constant) uniform Push { GpuTestPush pc; };

#include "lib/rng.glsl"
#include "lib/sampling.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.info.x) return;
    // Seeded as the megakernel seeds a path: (pixel, sample index, seed, dimension).
    uvec4 rng = uvec4(i, pc.info.z, floatBitsToUint(pc.params[2].w), 0u);
    vec4 u = NextRand4(rng);
    uint mode = pc.info.y;
    if (mode == kModeConcentricDisk) {
        outputs[i] = vec4(SampleConcentricDisk(u.xy), 0.0, 0.0);
    } else if (mode == kModeCosineHemisphere) {
        outputs[i] = vec4(SampleCosineHemisphere(u.xy), 0.0);
    } else if (mode == kModeUniformSphere) {
        outputs[i] = vec4(SampleUniformSphere(u.xy), 0.0);
    } else if (mode == kModePhongLobe) {
        outputs[i] = vec4(SamplePhongLobe(u.xy, pc.params[0].x), 0.0);
    } else if (mode == kModeFrame) {
        mat3 f = FrameFromNormal(inputs[i].xyz);
        outputs[3u * i] = vec4(f[0], 0.0);
        outputs[3u * i + 1u] = vec4(f[1], 0.0);
        outputs[3u * i + 2u] = vec4(f[2], 0.0);
    } else if (mode == kModeRandom) {
        outputs[2u * i] = u;
        outputs[2u * i + 1u] = NextRand4(rng);
    } else if (mode == kModePowerHeuristic) {
        outputs[i] = vec4(PowerHeuristic(inputs[i].x, inputs[i].y), 0.0, 0.0, 0.0);
    }
}
