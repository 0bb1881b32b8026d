#version 460
// Re-intersection fuzzing (validation-methods.md T7, a port of pbrt-v4's Reintersect tests):
// each item traces one ray at one shape with the tracer's own intersection and spawning code
// (lib/intersect.glsl, lib/triangle.glsl), spawns three rays from the hit the way the
// megakernel does (the mirror reflection, a random direction on the same side, a random
// direction through the surface) and traces them against the same shape again. The host
// (validation/stress/reintersect_fuzz_test.cpp) judges the results in double precision:
// a convex shape left outwards, or a triangle left to either side, must never be hit again.
#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"
#include "tests/test_types.h"

layout(local_size_x = kTestWorkgroupSize) in;
// Per item: (origin, shape or triangle index as uint bits), (direction, 0), (random unit vector, 0).
// Triangle i is in the object space of shapes[i], its instance.
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
// Per item kReintersectOutputs vec4s, see main().
layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };
layout(std430, binding = 2) readonly buffer Shapes { GpuShape shapes[]; };
layout(std430, binding = 3) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(push_constant) uniform Push { GpuTestPush pc; };

#include "lib/intersect.glsl"
#include "lib/triangle.glsl"

const float kFar = 3.0e38;  // "no hit" (the megakernel's kNoHit is the same order)

// Object-space ray; t stays a world distance (the direction is not renormalised).
float TraceTriangle(GpuTriangle tri, vec3 o, vec3 d) {
    float t;
    vec2 bary;
    return IntersectTriangle(MakeTriangleRay(o, d), tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, kFar, t, bary)
               ? t : kFar;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.info.x) return;
    vec3 o = inputs[3u * i].xyz;
    uint index = floatBitsToUint(inputs[3u * i].w);
    vec3 d = inputs[3u * i + 1u].xyz;
    vec3 w = inputs[3u * i + 2u].xyz;
    bool triangle = pc.info.y == kModeReintersectTriangle;

    vec3 p, pError, ng;
    float t;
    GpuShape s = shapes[index];  // triangles: the instance, as the megakernel maps meshes
    if (triangle) {
        GpuTriangle tri = triangles[index];
        float tObj;
        vec2 bary;
        bool hit = IntersectTriangle(MakeTriangleRay(ToObjectPoint(s, o), ToObjectVector(s, d)),
                                     tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, kFar, tObj, bary);
        t = hit ? tObj : kFar;
        vec3 pObj;
        if (pc.info.z == kHitPointRay) {
            // The ray-parametric point, bounded from t: path_trace.comp's mesh hits up to
            // 2026-12-14, kept as the negative control that slivers break.
            p = o + t * d;
            pError = Gamma(16.0) * (abs(o) + t * abs(d));
        } else {
            p = TriangleHitPoint(s, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, bary, pObj, pError);
        }
        ng = normalize(ToWorldNormal(s, cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz)));
    } else {
        t = IntersectShape(s, o, d, 0.0, kFar);
        vec3 pObj;
        p = AnalyticHitPoint(s, o, d, t, pObj, pError);
        ng = normalize(ToWorldNormal(s, ObjectNormal(s.info.x, pObj)));
    }
    // Negative control (info.w = 1): spawn from the hit point itself, which must self-hit.
    if (pc.info.w != 0u) pError = vec3(0.0);
    uint base = kReintersectOutputs * i;
    if (t >= kFar) {
        for (uint k = 0u; k < kReintersectOutputs; ++k) outputs[base + k] = vec4(-1.0);
        return;
    }
    // The side the ray came from ("out") and the other side ("in": into a cube or sphere).
    vec3 nOut = dot(d, ng) < 0.0 ? ng : -ng;
    vec3 wOut = dot(w, nOut) >= 0.0 ? w : -w;
    vec3 wIn = -wOut;
    vec3 wMirror = reflect(d, nOut);
    vec3 oOut = OffsetOrigin(p, pError, ng, wMirror);
    vec3 oIn = OffsetOrigin(p, pError, ng, wIn);
    // The megakernel spawns from one offset origin per side, whatever the direction.
    float tMirror, tOut, tIn;
    vec3 oOut2 = OffsetOrigin(p, pError, ng, wOut);
    if (triangle) {
        GpuTriangle tri = triangles[index];
        tMirror = TraceTriangle(tri, ToObjectPoint(s, oOut), ToObjectVector(s, wMirror));
        tOut = TraceTriangle(tri, ToObjectPoint(s, oOut2), ToObjectVector(s, wOut));
        tIn = TraceTriangle(tri, ToObjectPoint(s, oIn), ToObjectVector(s, wIn));
    } else {
        tMirror = IntersectShape(s, oOut, wMirror, 0.0, kFar);
        tOut = IntersectShape(s, oOut2, wOut, 0.0, kFar);
        tIn = IntersectShape(s, oIn, wIn, 0.0, kFar);
    }
    outputs[base + 0u] = vec4(p, t);
    outputs[base + 1u] = vec4(oOut, tMirror);
    outputs[base + 2u] = vec4(oIn, tIn);
    outputs[base + 3u] = vec4(wIn, tOut);
    outputs[base + 4u] = vec4(wMirror, dot(abs(ng), pError));
}
