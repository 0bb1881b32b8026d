// Nearest-hit and shadow queries against the scene, for the megakernel and the wavefront's
// extend and shade kernels. When the top-level BVH is a single leaf (small scenes, see
// BuildGpuScene; specialization constant kSpecTopIsLeaf), a plain loop over the shapes: it
// skips the node and the shape-index indirection, which cost the sample scene 13% of its
// instructions on lavapipe (docs/notes/kernel-builds.md).
//
// With APERTURE_BAKED, a small scene compiled in (tracer/kernels/baked_kernel.cpp):
// BakedNearest and BakedOccluded test each shape in turn, written out with the shape as a
// constant, so each transform folds into the code. Lookups by a computed index (the hit
// shape, its material) are selects of the constants on CPU devices and buffer reads on GPUs
// (RecordSelectsPay), never a constant array: indexed at run time, one would be copied into
// every invocation's private memory.
#ifndef APERTURE_TRACE_GLSL
#define APERTURE_TRACE_GLSL

#include "lib/scene.glsl"  // the buffers, push constants and SceneShape it reads

#include "lib/bvh.glsl"
#include "lib/intersect.glsl"

layout(constant_id = kSpecTopIsLeaf) const bool kTopIsLeaf = false;

#ifdef APERTURE_BAKED
#include "baked_scene.glsl"
#define APERTURE_EMITTER_COUNT kBakedEmitterCount
#else
#define APERTURE_EMITTER_COUNT pc.emitterCount
#endif

const float kNoHit = 3.0e38;

// The nearest hit of a ray: its distance (kNoHit when none), shape and, for meshes, the
// triangle and its barycentrics.
struct SceneHit {
    float t;
    uint shape;
    uint triangle;
    vec2 bary;
};

float Trace(vec3 origin, vec3 dir, out uint hitShape, out uint hitTriangle, out vec2 hitBary) {
#ifndef APERTURE_MESHES
    if (kTopIsLeaf) {
        hitTriangle = 0u;
        hitBary = vec2(0.0);
        float tBest = kNoHit;
        hitShape = 0u;
#ifdef APERTURE_BAKED
        BakedNearest(origin, dir, tBest, hitShape);
#else
        for (uint i = 0u; i < pc.shapeCount; ++i) {
            float t = IntersectShape(SceneShape(i), origin, dir, 0.0, tBest);
            if (t < tBest) {
                tBest = t;
                hitShape = i;
            }
        }
#endif
        return tBest;
    }
#endif
    return TraceScene(origin, dir, kNoHit, false, hitShape, hitTriangle, hitBary);
}

SceneHit TraceNearest(vec3 origin, vec3 dir) {
    SceneHit hit;
    hit.t = Trace(origin, dir, hit.shape, hit.triangle, hit.bary);
    return hit;
}

// Whether anything blocks a shadow ray. Its rays end (tMax, shortened by 1e-4 of it) at the
// point next-event estimation sampled on an emitter, which the baked kernel uses: a single
// cube emitter is left out of BakedOccluded, since it cannot block its own sample.
bool Occluded(vec3 origin, vec3 dir, float tMax) {
#ifndef APERTURE_MESHES
    if (kTopIsLeaf) {
#ifdef APERTURE_BAKED
        return BakedOccluded(origin, dir, tMax);
#else
        for (uint i = 0u; i < pc.shapeCount; ++i) {
            if (ShapeBlocks(SceneShape(i), origin, dir, tMax)) return true;
        }
        return false;
#endif
    }
#endif
    uint shape, triangle;
    vec2 bary;
    return TraceScene(origin, dir, tMax, true, shape, triangle, bary) < tMax;
}

#endif
