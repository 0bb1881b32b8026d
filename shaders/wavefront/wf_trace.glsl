// Nearest-hit and shadow queries for the wavefront kernels, over lib/bvh.glsl and
// lib/intersect.glsl, with the megakernel's specialization: constant 0 says the top-level
// BVH is one leaf, so scenes of a few cubes and spheres loop over their shapes directly.
#ifndef APERTURE_WF_TRACE_GLSL
#define APERTURE_WF_TRACE_GLSL

#include "lib/bvh.glsl"
#include "lib/intersect.glsl"

layout(constant_id = 0) const bool kTopIsLeaf = false;

float TraceNearest(vec3 origin, vec3 dir, out uint hitShape, out uint hitTriangle, out vec2 hitBary) {
#ifndef APERTURE_MESHES
    if (kTopIsLeaf) {
        hitTriangle = 0u;
        hitBary = vec2(0.0);
        float tBest = kNoHit;
        hitShape = 0u;
        for (uint i = 0u; i < pc.params.z; ++i) {
            float t = IntersectShape(shapes[i], origin, dir, 0.0, tBest);
            if (t < tBest) {
                tBest = t;
                hitShape = i;
            }
        }
        return tBest;
    }
#endif
    return TraceScene(origin, dir, kNoHit, false, hitShape, hitTriangle, hitBary);
}

bool TraceOccluded(vec3 origin, vec3 dir, float tMax) {
#ifndef APERTURE_MESHES
    if (kTopIsLeaf) {
        for (uint i = 0u; i < pc.params.z; ++i) {
            if (IntersectShape(shapes[i], origin, dir, 0.0, tMax) < tMax) return true;
        }
        return false;
    }
#endif
    uint shape, triangle;
    vec2 bary;
    return TraceScene(origin, dir, tMax, true, shape, triangle, bary) < tMax;
}

#endif
