// Two-level BVH traversal: the frame's top-level BVH over every shape's world bounds, and for
// mesh instances their object-space triangle BVH, entered with the ray mapped by the
// instance's inverse transform (not renormalised, so t stays a world distance). Nearer child
// first, with a short fixed stack: the host builder caps the depth at kBvhStackSize.
// Requires the including shader's buffers shapes, topNodes and topShapes, and with
// APERTURE_MESHES defined meshNodes, triangles and triangleNormals (shared/gpu_types.h names
// their bindings); without it, mesh code is compiled out.
#ifndef APERTURE_BVH_GLSL
#define APERTURE_BVH_GLSL

#include "lib/intersect.glsl"
#include "lib/triangle.glsl"

// Slab test for t in [0, tMax), widened by 1 + 2 gamma(3) (Ize 2013) so rounding never loses
// a triangle that lies on a box face. invDir has no infinities (SafeInverse).
bool IntersectBox(vec4 lo, vec4 hi, vec3 o, vec3 invDir, float tMax, out float tEnter) {
    vec3 t0 = (lo.xyz - o) * invDir;
    vec3 t1 = (hi.xyz - o) * invDir;
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    tEnter = max(max(tNear.x, tNear.y), max(tNear.z, 0.0));
    float tExit = min(min(tFar.x, tFar.y), tFar.z) * 1.0000004;
    return tEnter <= tExit && tEnter < tMax;
}

// 1 / d with zero components replaced by a tiny value of the same sign: no 0 * inf = NaN.
vec3 SafeInverse(vec3 d) {
    vec3 tiny = mix(vec3(-1e-30), vec3(1e-30), greaterThanEqual(d, vec3(0.0)));
    return 1.0 / mix(d, tiny, lessThanEqual(abs(d), vec3(1e-30)));
}

// The children of an interior node (at offset and offset + 1) that the ray meets before tMax:
// returns how many; `next` is the nearer one met, `far` the index of the other when both are.
// One step of both traversals below (top level and meshes).
uint VisitChildren(GpuBvhNode left, GpuBvhNode right, uint offset, vec3 o, vec3 invDir, float tMax,
                   out GpuBvhNode next, out uint far) {
    float tLeft, tRight;
    bool hitLeft = IntersectBox(left.lo, left.hi, o, invDir, tMax, tLeft);
    bool hitRight = IntersectBox(right.lo, right.hi, o, invDir, tMax, tRight);
    bool leftFirst = hitLeft && (!hitRight || tLeft <= tRight);
    next = leftFirst ? left : right;
    far = leftFirst ? offset + 1u : offset;
    return uint(hitLeft) + uint(hitRight);
}

#ifdef APERTURE_MESHES
// Nearest (or, with anyHit, any) triangle hit in (0, tMax) of the mesh BVH rooted at `root`.
// Returns true and shrinks tMax when one is found.
bool TraceMesh(uint root, vec3 o, vec3 d, bool anyHit, inout float tMax, inout uint hitTriangle,
               inout vec2 hitBary) {
    vec3 invDir = SafeInverse(d);
    TriangleRay ray = MakeTriangleRay(o, d);
    float tEnter;
    GpuBvhNode node = meshNodes[root];
    if (!IntersectBox(node.lo, node.hi, o, invDir, tMax, tEnter)) return false;
    uint stack[kBvhStackSize];
    uint top = 0u;
    bool found = false;
    for (;;) {
        uint offset = floatBitsToUint(node.lo.w);
        uint count = floatBitsToUint(node.hi.w);
        if (count > 0u) {
            for (uint i = offset; i < offset + count; ++i) {
                GpuTriangle tri = triangles[i];
                float t;
                vec2 bary;
                if (IntersectTriangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, tMax, t, bary)) {
                    tMax = t;
                    hitTriangle = i;
                    hitBary = bary;
                    found = true;
                    if (anyHit) return true;
                }
            }
        } else {
            GpuBvhNode next;
            uint far;
            uint hits = VisitChildren(meshNodes[offset], meshNodes[offset + 1u], offset, o, invDir, tMax, next, far);
            if (hits == 2u) stack[top++] = far;
            if (hits > 0u) {
                node = next;
                continue;
            }
        }
        if (top == 0u) break;
        node = meshNodes[stack[--top]];
    }
    return found;
}
#endif

// Nearest (or any) hit in (0, tMax) among all shapes; returns its distance (with anyHit, for a
// cube or sphere that blocks, 0: ShapeBlocks finds no distance), tMax when none.
// hitTriangle and hitBary are set for mesh hits.
float TraceScene(vec3 origin, vec3 dir, float tMax, bool anyHit, out uint hitShape,
                 out uint hitTriangle, out vec2 hitBary) {
    hitShape = 0u;
    hitTriangle = 0u;
    hitBary = vec2(0.0);
    vec3 invDir = SafeInverse(dir);
    float tEnter;
    GpuBvhNode node = topNodes[0];
    if (!IntersectBox(node.lo, node.hi, origin, invDir, tMax, tEnter)) return tMax;
    uint stack[kBvhStackSize];
    uint top = 0u;
    for (;;) {
        uint offset = floatBitsToUint(node.lo.w);
        uint count = floatBitsToUint(node.hi.w);
        if (count > 0u) {
            for (uint i = offset; i < offset + count; ++i) {
                uint shapeIndex = topShapes[i];
                GpuShape s = SceneShape(shapeIndex);
                bool hit;
#ifdef APERTURE_MESHES
                if (s.info.x == kShapeMesh) {
                    hit = TraceMesh(s.info.w, ToObjectPoint(s, origin), ToObjectVector(s, dir), anyHit,
                                    tMax, hitTriangle, hitBary);
                } else
#endif
                if (anyHit) {  // a shadow ray: the distance is not needed (ShapeBlocks)
                    hit = ShapeBlocks(s, origin, dir, tMax);
                    if (hit) tMax = 0.0;
                } else {
                    float t = IntersectShape(s, origin, dir, 0.0, tMax);
                    hit = t < tMax;
                    if (hit) tMax = t;
                }
                if (hit) {
                    hitShape = shapeIndex;
                    if (anyHit) return tMax;
                }
            }
        } else {
            GpuBvhNode next;
            uint far;
            uint hits = VisitChildren(topNodes[offset], topNodes[offset + 1u], offset, origin, invDir, tMax, next, far);
            if (hits == 2u) stack[top++] = far;
            if (hits > 0u) {
                node = next;
                continue;
            }
        }
        if (top == 0u) break;
        node = topNodes[stack[--top]];
    }
    return tMax;
}

// Geometric normal (unit, world) at a hit, and the shading normal ns on its side: the OBJ
// file's normals interpolated where it has them, else the geometric one. A mesh's geometric
// normal follows its winding, or the file's normals where present (they say which side is out).
vec3 HitNormals(GpuShape s, vec3 pObj, uint triangle, vec2 bary, out vec3 ns) {
#ifdef APERTURE_MESHES
    if (s.info.x != kShapeMesh)
#endif
    {
        ns = normalize(ToWorldNormal(s, ObjectNormal(s.info.x, pObj)));
        return ns;
    }
#ifdef APERTURE_MESHES
    GpuTriangle tri = triangles[triangle];
    vec3 ng = normalize(ToWorldNormal(s, cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz)));
    ns = ng;
    uint normals = floatBitsToUint(tri.v0.w);
    if (normals != 0u) {
        GpuTriangleNormals n = triangleNormals[normals - 1u];
        vec3 interpolated = ToWorldNormal(
            s, (1.0 - bary.x - bary.y) * n.n0.xyz + bary.x * n.n1.xyz + bary.y * n.n2.xyz);
        float len2 = dot(interpolated, interpolated);
        if (len2 > 0.0) {
            ns = interpolated * inversesqrt(len2);
            if (dot(ns, ng) < 0.0) ng = -ng;
        }
    }
    return ng;
#endif
}

#endif
