#version 460
// Evaluates the tracer's remainder lobe (sample, eval, pdf) and Fresnel term from
// lib/bsdf.glsl for arrays of inputs, for the host's chi-square and consistency tests.
#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"
#include "tests/test_types.h"

layout(local_size_x = kTestWorkgroupSize) in;
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };
layout(std430, binding = 2) readonly buffer Materials { GpuMaterial materials[]; };
layout(push_constant) uniform Push { GpuTestPush pc; };

#include "lib/bsdf.glsl"
#include "lib/rng.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.info.x) return;
    GpuMaterial m = materials[pc.info.w];
    vec3 n = pc.params[1].xyz;
    uint mode = pc.info.y;
    if (mode == kModeSampleRemainder) {
        uvec4 rng = uvec4(i, pc.info.z, floatBitsToUint(pc.params[2].w), 0u);
        vec3 u = NextRand4(rng).xyz;
        vec3 wo = pc.params[0].xyz;
        vec3 wi;
        bool ok = SampleRemainder(m, n, wo, u, wi);
        outputs[2u * i] = vec4(wi, ok ? 1.0 : 0.0);
        outputs[2u * i + 1u] = vec4(EvalRemainder(m, n, wo, wi).r, PdfRemainder(m, n, wo, wi),
                                    EvalRemainder(m, n, wo, wi).b, 0.0);
    } else if (mode == kModeEvalRemainder) {
        vec3 wo = inputs[2u * i].xyz;
        vec3 wi = inputs[2u * i + 1u].xyz;
        outputs[2u * i] = vec4(EvalRemainder(m, n, wo, wi).r, PdfRemainder(m, n, wo, wi),
                               EvalRemainder(m, n, wo, wi).b, 0.0);
        outputs[2u * i + 1u] = vec4(EvalRemainder(m, n, wi, wo).r, PdfRemainder(m, n, wi, wo),
                                    EvalRemainder(m, n, wi, wo).b, 0.0);
    } else if (mode == kModeFresnel) {
        outputs[i] = vec4(FresnelDielectric(inputs[i].x, inputs[i].y), 0.0, 0.0, 0.0);
    }
}
