#version 460
// Runs the tracer's emitter sampling (lib/emitters.glsl) for arrays of random numbers, and
// the densities the megakernel's MIS uses at BSDF-sampled emitter hits, so the host can
// check that what SampleEmitter draws is what EmitterAreaPdf reports.
#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"
#include "tests/test_types.h"

layout(local_size_x = kTestWorkgroupSize) in;
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };
layout(std430, binding = 2) readonly buffer Shapes { GpuShape shapes[]; };
layout(std430, binding = 3) readonly buffer Emitters { GpuEmitter emitters[]; };
layout(push_constant) uniform Push { GpuTestPush pc; };

#include "lib/emitters.glsl"
#include "lib/intersect.glsl"
#include "lib/light_sampling.glsl"
#include "lib/rng.glsl"

// The nearest of the `count` emitters along o + t d (t in (0, tBest)), or kNoEmitter; tBest
// becomes its distance.
uint NearestEmitter(vec3 o, vec3 d, uint count, out float tBest) {
    tBest = 3.0e38;
    uint hit = kNoEmitter;
    for (uint e = 0u; e < count; ++e) {
        float t = IntersectShape(shapes[emitters[e].info.x], o, d, 0.0, tBest);
        if (t < tBest) {
            tBest = t;
            hit = e;
        }
    }
    return hit;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.info.x) return;
    uint count = pc.info.w;
    uint mode = pc.info.y;
    uint lightSampling = uint(pc.params[0].w);
    if (mode == kModeContributionProbability) {
        outputs[i] = vec4(ContributionProbability(i, count, pc.params[0].xyz), 0.0, 0.0, 0.0);
    } else if (mode == kModeSampleEmitter) {
        uvec4 rng = uvec4(i, pc.info.z, floatBitsToUint(pc.params[2].w), 0u);
        // As the megakernel does: x selects the emitter, yzw pick the point, seen from
        // params[0].xyz.
        vec4 u = NextRand4(rng);
        uint e;
        LightFaceDensity reuse;
        EmitterSample s = SampleLightFrom(lightSampling, u, count, pc.params[0].xyz, e, reuse);
        outputs[2u * i] = vec4(s.position, s.pdfArea);
        outputs[2u * i + 1u] = vec4(s.normal, float(e));
    } else if (mode == kModeRectangleSolidAngle) {
        GpuShape s = shapes[emitters[0].info.x];
        outputs[i] = vec4(BoxFaceRectangle(s, uint(inputs[i].w), inputs[i].xyz).solidAngle, 0.0, 0.0, 0.0);
    } else if (mode == kModeReusedLightDensity) {
        // NEE's sample and what it leaves for MIS, then MIS at the ray's hit, with and without it.
        uvec4 rng = uvec4(i, pc.info.z, floatBitsToUint(pc.params[2].w), 0u);
        vec4 u = NextRand4(rng);
        vec3 o = pc.params[0].xyz;
        uint e;
        LightFaceDensity reuse;
        EmitterSample ls = SampleLightFrom(lightSampling, u, count, o, e, reuse);
        vec3 d = normalize(ls.position - o);
        float tBest;
        uint hit = NearestEmitter(o, d, count, tBest);
        outputs[i] = vec4(0.0, 0.0, reuse.face == kNoLightFace ? 0.0 : 1.0, -1.0);
        if (hit == kNoEmitter) return;
        GpuShape s = shapes[emitters[hit].info.x];
        vec3 p = o + tBest * d;
        vec3 pObj = ToObjectPoint(s, p);
        float cosLight = abs(dot(normalize(ToWorldNormal(s, ObjectNormal(s.info.x, pObj))), d));
        outputs[i].x = LightHitPdf(lightSampling, hit, s, p, pObj, 0u, o, tBest, cosLight, count, reuse);
        outputs[i].y = LightHitPdf(lightSampling, hit, s, p, pObj, 0u, o, tBest, cosLight, count, NoLightFaceDensity());
        outputs[i].w = float(hit);
    } else if (mode == kModeEmitterHit) {
        // The nearest emitter along the ray and the terms of the megakernel's light pdf there.
        vec3 o = pc.params[0].xyz;
        vec3 d = inputs[i].xyz;
        float tBest;
        uint hit = NearestEmitter(o, d, count, tBest);
        if (hit == kNoEmitter) {
            outputs[2u * i] = vec4(0.0, 0.0, 0.0, -1.0);
            outputs[2u * i + 1u] = vec4(0.0);
            return;
        }
        GpuEmitter em = emitters[hit];
        GpuShape s = shapes[em.info.x];
        vec3 p = o + tBest * d;
        vec3 pObj = ToObjectPoint(s, p);
        vec3 ng = normalize(ToWorldNormal(s, ObjectNormal(s.info.x, pObj)));
        float cosLight = abs(dot(ng, d));
        if (lightSampling == kLightSamplingMixed) {  // the whole MIS density, choice included
            float pdf = LightHitPdf(lightSampling, hit, s, p, pObj, 0u, o, tBest, cosLight, count, NoLightFaceDensity());
            outputs[2u * i] = vec4(pdf * cosLight / (tBest * tBest), tBest, cosLight, float(hit));
            outputs[2u * i + 1u] = vec4(1.0, 0.0, 0.0, 0.0);
            return;
        }
        if (lightSampling == kLightSamplingSolidAngle) {
            float pdf = EmitterSolidAnglePdf(hit, o, p, pObj, 0u, tBest, cosLight);
            outputs[2u * i] = vec4(pdf * cosLight / (tBest * tBest), tBest, cosLight, float(hit));
            outputs[2u * i + 1u] = vec4(ContributionProbability(hit, count, o), 0.0, 0.0, 0.0);
            return;
        }
        outputs[2u * i] = vec4(EmitterAreaPdf(em, s, pObj, o), tBest, abs(dot(ng, d)), float(hit));
        outputs[2u * i + 1u] = vec4(SelectionProbability(em), 0.0, 0.0, 0.0);
    }
}
