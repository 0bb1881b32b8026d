// Geometry placement (`aperture render --geometry storage|uniform|shared`): where the
// kernels read shape records and materials from. Specialization constant kSpecGeometry picks one, so
// the driver compiles the other two out; MegakernelRenderer falls back to storage when the scene does
// not fit (tracer/kernels/geometry_placement.h). Triangles, BVH nodes and emitters always stay
// in storage buffers: only the small per-shape and per-material records move.
//
// Why: llvmpipe loads a storage (or shared) value lane by lane, a uniform one with one vector
// gather: uniform halves the kernel's instructions there (docs/notes/kernel-builds.md). On a GPU, uniform
// and shared memory take other paths (constant cache, on-chip memory) than storage loads.
//
// lib/scene.glsl includes it after declaring the `shapes` and `materials` storage buffers it
// reads.
#ifndef APERTURE_PLACEMENT_GLSL
#define APERTURE_PLACEMENT_GLSL

#include "shared/spec_constants.h"

layout(constant_id = kSpecGeometry) const uint kGeometryPlacement = kPlacementStorage;
// The shared arrays' lengths: the scene's counts, so a small scene takes little shared memory
// (on a GPU, less shared memory per workgroup leaves room for more workgroups per SM).
layout(constant_id = kSpecSharedShapes) const uint kSharedShapes = 1u;
layout(constant_id = kSpecSharedMaterials) const uint kSharedMaterials = 1u;

// std140, whose layout equals std430's here: every member is a vec4 or an array of vec4.
layout(std140, binding = kBindingShapesUniform) uniform ShapesUniform {
    GpuShape uniformShapes[kMaxUniformShapes];
};
layout(std140, binding = kBindingMaterialsUniform) uniform MaterialsUniform {
    GpuMaterial uniformMaterials[kMaxUniformMaterials];
};
shared GpuShape sharedShapes[kSharedShapes];
shared GpuMaterial sharedMaterials[kSharedMaterials];

GpuShape PlacedShape(uint i) {
    if (kGeometryPlacement == kPlacementUniform) return uniformShapes[i];
    if (kGeometryPlacement == kPlacementShared) return sharedShapes[i];
    return shapes[i];
}

GpuMaterial PlacedMaterial(uint i) {
    if (kGeometryPlacement == kPlacementUniform) return uniformMaterials[i];
    if (kGeometryPlacement == kPlacementShared) return sharedMaterials[i];
    return materials[i];
}

// Shared placement: the workgroup's invocations copy the records between them. The caller's
// barrier() must follow before any read, and its local size be declared before this file
// (gl_WorkGroupSize is (1, 1, 1) until then).
void StageGeometry(uint local) {
    if (kGeometryPlacement != kPlacementShared) return;
    const uint threads = gl_WorkGroupSize.x * gl_WorkGroupSize.y;
    for (uint i = local; i < kSharedShapes; i += threads) sharedShapes[i] = shapes[i];
    for (uint i = local; i < kSharedMaterials; i += threads) sharedMaterials[i] = materials[i];
}

// The same with its barrier, for kernels that have none of their own (the wavefront's): the
// barrier only with the shared placement (a constant condition, so the flow stays uniform),
// since elsewhere it would cost every workgroup a synchronisation for nothing.
void StageGeometryAndWait(uint local) {
    if (kGeometryPlacement != kPlacementShared) return;
    StageGeometry(local);
    barrier();
}

#endif
