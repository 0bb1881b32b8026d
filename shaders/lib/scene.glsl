// The scene as the path-tracing kernels (the megakernel and the wavefront's generate, extend
// and shade) read it: its storage buffers at the bindings of shared/gpu_types.h, the push
// constants, where shape and material records are read from (lib/placement.glsl, --geometry)
// and the shapes, emitters and camera at the sample's shutter time (lib/motion.glsl). The
// libraries that read shapes (trace, camera, path_state, path_vertex) include it first, so
// motion.glsl's SceneShape and SceneEmitter reach intersect, bvh and emitters; only the test
// kernels, which declare their own shape buffers, use those three without it.
#ifndef APERTURE_SCENE_GLSL
#define APERTURE_SCENE_GLSL

#include "shared/gpu_types.h"
#include "shared/spec_constants.h"
#include "lib/push_constants.glsl"

layout(std430, binding = kBindingShapes) readonly buffer Shapes { GpuShape shapes[]; };
layout(std430, binding = kBindingMaterials) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = kBindingEmitters) readonly buffer Emitters { GpuEmitter emitters[]; };
layout(std430, binding = kBindingTopNodes) readonly buffer TopNodes { GpuBvhNode topNodes[]; };
layout(std430, binding = kBindingTopShapes) readonly buffer TopShapes { uint topShapes[]; };
layout(std430, binding = kBindingMeshNodes) readonly buffer MeshNodes { GpuBvhNode meshNodes[]; };
layout(std430, binding = kBindingTriangles) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = kBindingTriangleNormals) readonly buffer TriangleNormals {
    GpuTriangleNormals triangleNormals[];
};
layout(std430, binding = kBindingEmitterCdf) readonly buffer EmitterCdf { float emitterCdf[]; };

#include "lib/placement.glsl"  // PlacedShape, PlacedMaterial: --geometry
#include "lib/motion.glsl"     // SceneShape, SceneEmitter, CameraAt at the shutter time

#endif
