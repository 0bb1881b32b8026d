#include "tracer/render/scene_buffers.h"

#include <algorithm>
#include <vector>

namespace aperture {

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

template <typename T>
vk::Buffer Upload(vk::Context& ctx, const std::vector<T>& v) {
    return vk::CreateDeviceBuffer(ctx, v.data(), v.size() * sizeof(T), kStorage);
}

// A uniform block's whole fixed-length array, the scene's records first and zeros after (the
// device may check that a bound range covers the block the shader declares).
template <typename T>
vk::Buffer UploadUniform(vk::Context& ctx, const std::vector<T>& v, size_t length) {
    std::vector<T> padded(length, T{});
    std::copy_n(v.begin(), std::min(v.size(), length), padded.begin());
    return vk::CreateDeviceBuffer(ctx, padded.data(), length * sizeof(T),
                                  VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
}

}  // namespace

SceneBuffers::SceneBuffers(vk::Context& ctx, const GpuSceneData& scene)
    : shapes(Upload(ctx, scene.shapes)),
      materials(Upload(ctx, scene.materials)),
      emitters(Upload(ctx, scene.emitters)),
      topNodes(Upload(ctx, scene.topNodes)),
      topShapes(Upload(ctx, scene.topShapes)),
      meshNodes(Upload(ctx, scene.meshes->nodes)),
      triangles(Upload(ctx, scene.meshes->triangles)),
      triangleNormals(Upload(ctx, scene.meshes->normals)),
      emitterCdf(Upload(ctx, scene.emitterCdf)),
      shapeMotion(Upload(ctx, scene.shapeMotion)),
      cameraMotion(vk::CreateDeviceBuffer(
          ctx, &scene.cameraMotion, scene.HasMotion() ? sizeof(scene.cameraMotion) : 0, kStorage)),
      uniformShapes(UploadUniform(ctx, scene.shapes, gpu::kMaxUniformShapes)),
      uniformMaterials(UploadUniform(ctx, scene.materials, gpu::kMaxUniformMaterials)) {}

std::array<VkBuffer, gpu::kBindingCount + gpu::kUniformBindingCount> SceneBuffers::Bindings(
    VkBuffer filmSum, VkBuffer filmSumSq, VkBuffer counters) const {
    std::array<VkBuffer, gpu::kBindingCount + gpu::kUniformBindingCount> b{};
    b[gpu::kBindingShapes] = shapes.Handle();
    b[gpu::kBindingMaterials] = materials.Handle();
    b[gpu::kBindingEmitters] = emitters.Handle();
    b[gpu::kBindingFilmSum] = filmSum;
    b[gpu::kBindingFilmSumSq] = filmSumSq;
    b[gpu::kBindingCounters] = counters;
    b[gpu::kBindingTopNodes] = topNodes.Handle();
    b[gpu::kBindingTopShapes] = topShapes.Handle();
    b[gpu::kBindingMeshNodes] = meshNodes.Handle();
    b[gpu::kBindingTriangles] = triangles.Handle();
    b[gpu::kBindingTriangleNormals] = triangleNormals.Handle();
    b[gpu::kBindingEmitterCdf] = emitterCdf.Handle();
    b[gpu::kBindingShapeMotion] = shapeMotion.Handle();
    b[gpu::kBindingCameraMotion] = cameraMotion.Handle();
    b[gpu::kBindingShapesUniform] = uniformShapes.Handle();
    b[gpu::kBindingMaterialsUniform] = uniformMaterials.Handle();
    return b;
}

}  // namespace aperture
