#version 460
// Evaluates the path samplers (lib/sampler.glsl) as the megakernel seeds them, so host tests
// check the stratification, nets and independence of the shipped GLSL. Item i is sample
// i % spp of pixel info.z + i / spp; it writes (SampleDim1(dim), SampleDim2(dim),
// SampleDim1(dim2)) with dim = info.w, dim2 = params[0].z (mode = kSampler*,
// params[0].x = spp, params[0].y = strata along x).
#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"
#include "tests/test_types.h"

layout(local_size_x = kTestWorkgroupSize) in;
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };
layout(push_constant) uniform Push { GpuTestPush pc; };

#include "lib/sampler.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.info.x) return;
    uint spp = uint(pc.params[0].x);
    Sampler s = StartSampler(pc.info.y, spp, uint(pc.params[0].y), pc.info.z + i / spp, i % spp,
                             floatBitsToUint(pc.params[2].w));
    float a = SampleDim1(s, pc.info.w);
    vec2 b = SampleDim2(s, pc.info.w);
    float c = SampleDim1(s, uint(pc.params[0].z));
    outputs[i] = vec4(a, b, c);
}
