#version 460
// Test kernel: runs the renderer's own scene traversal (lib/bvh.glsl, lib/triangle.glsl) for
// an array of rays, so the watertightness and brute-force tests exercise the shipped GLSL.
#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Shapes { GpuShape shapes[]; };
layout(std430, binding = 1) readonly buffer TopNodes { GpuBvhNode topNodes[]; };
layout(std430, binding = 2) readonly buffer TopShapes { uint topShapes[]; };
layout(std430, binding = 3) readonly buffer MeshNodes { GpuBvhNode meshNodes[]; };
layout(std430, binding = 4) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = 5) readonly buffer TriangleNormals { GpuTriangleNormals triangleNormals[]; };
layout(std430, binding = 6) readonly buffer Rays { vec4 rays[]; };  // origin, direction
layout(std430, binding = 7) writeonly buffer Hits { vec4 hits[]; };
layout(push_constant) uniform Push {
    uvec4 info;  // x: ray count, y: 1 = any-hit query
    vec4 limits; // x: tMax
} pc;

#define APERTURE_MESHES
#include "lib/bvh.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.info.x) return;
    vec3 o = rays[2u * i].xyz;
    vec3 d = rays[2u * i + 1u].xyz;
    uint shape, triangle;
    vec2 bary;
    float t = TraceScene(o, d, pc.limits.x, pc.info.y == 1u, shape, triangle, bary);
    vec3 ns = vec3(0.0), ng = vec3(0.0);
    if (t < pc.limits.x) {
        GpuShape s = shapes[shape];
        ng = HitNormals(s, ToObjectPoint(s, o + t * d), triangle, bary, ns);
    }
    // x: t (tMax = miss), y: shape, z: triangle, w: unused; then ng and ns.
    hits[3u * i] = vec4(t, float(shape), float(triangle), 0.0);
    hits[3u * i + 1u] = vec4(ng, 0.0);
    hits[3u * i + 2u] = vec4(ns, 0.0);
}
