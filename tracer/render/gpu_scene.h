// Turns the host scene into the flat arrays the shaders read (shaders/shared/gpu_types.h):
// per-frame shape transforms, materials with the format's probabilities resolved, and the
// table of emitters for next-event estimation. Pure host code, tested without a GPU.
#pragma once

#include <vector>

#include "shaders/shared/gpu_types.h"
#include "tracer/scene/camera.h"
#include "tracer/scene/scene.h"

namespace aperture {

struct GpuSceneData {
    std::vector<gpu::GpuShape> shapes;
    std::vector<gpu::GpuMaterial> materials;
    std::vector<gpu::GpuEmitter> emitters;
};

/// The format's material folded into the shader's mixture model (see README "Materials").
gpu::GpuMaterial ResolveMaterial(const Material& material);

/// Shapes and emitters at camera frame `frame`. Throws std::runtime_error naming the object
/// for what the tracer cannot draw yet (OBJ meshes).
GpuSceneData BuildGpuScene(const Scene& scene, int frame);

/// Camera part of the push constants.
void FillCamera(const CameraBasis& basis, int width, int height, gpu::GpuPushConstants& pc);

}  // namespace aperture
