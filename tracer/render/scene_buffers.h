// The scene on the device, as both integrators bind it: the buffers of bindings 0..15 of
// shaders/shared/gpu_types.h but the film sums and counters, which each render makes.
#pragma once

#include <array>

#include "shaders/shared/gpu_types.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/context.h"

namespace aperture {

struct SceneBuffers {
    explicit SceneBuffers(vk::Context& ctx, const GpuSceneData& scene);

    /// Handles of bindings 0 .. kBindingCount + kUniformBindingCount - 1, with the render's
    /// film sums and counters at theirs.
    std::array<VkBuffer, gpu::kBindingCount + gpu::kUniformBindingCount> Bindings(
        VkBuffer filmSum, VkBuffer filmSumSq, VkBuffer counters) const;

    vk::Buffer shapes;
    vk::Buffer materials;
    vk::Buffer emitters;
    vk::Buffer topNodes;
    vk::Buffer topShapes;
    vk::Buffer meshNodes;
    vk::Buffer triangles;
    vk::Buffer triangleNormals;
    vk::Buffer emitterCdf;
    vk::Buffer shapeMotion;   // GpuShapeMotion per shape; a dummy without motion blur
    vk::Buffer cameraMotion;  // GpuCameraMotion; a dummy without motion blur
    // --geometry uniform: always bound (the kernels declare them); filled when the scene fits.
    vk::Buffer uniformShapes;
    vk::Buffer uniformMaterials;
};

}  // namespace aperture
