// Turns the host scene into the flat arrays the shaders read (shaders/shared/gpu_types.h):
// per-frame shape transforms and top-level BVH, materials with the format's probabilities
// resolved, and the table of emitters for next-event estimation; the meshes' triangles and
// BVHs are shared by all frames (mesh_upload.h). Pure host code, tested without a GPU.
#pragma once

#include <memory>
#include <vector>

#include "shaders/shared/gpu_types.h"
#include "tracer/model/material.h"
#include "tracer/model/mesh_upload.h"
#include "tracer/scene/camera.h"
#include "tracer/scene/scene.h"

namespace aperture {

/// Motion blur for BuildGpuScene: the shutter opens at frame F and closes at frame F + 1.
enum class MotionBlur {
    Off,
    On,      // when something moves between F and F + 1 (a last frame has no F + 1: static)
    Always,  // tests only: the motion kernel even when nothing moves, every shape interpolated
};

struct GpuSceneData {
    // World space on the GPU is shifted so that this point, the camera eye of the frame the
    // scene was built for, is its origin: float coordinates stay precise near the camera
    // however far the scene sits from (0, 0, 0). MegakernelRenderer shifts cameras to match.
    glm::dvec3 origin{0.0};
    std::vector<gpu::GpuShape> shapes;
    std::vector<gpu::GpuMaterial> materials;
    std::vector<gpu::GpuEmitter> emitters;
    std::vector<gpu::GpuBvhNode> topNodes;  // BVH over the shapes' world bounds
    std::vector<uint32_t> topShapes;        // shape index of each top-level leaf slot
    std::vector<float> emitterCdf;  // per emissive mesh, CDF over its triangles' world areas
    std::shared_ptr<const MeshGeometry> meshes;  // never null
    // Motion blur: empty unless it is on and something moves, else one record per shape (its
    // TRS at both frames; topNodes then bound the shapes' swept volumes) and the camera.
    std::vector<gpu::GpuShapeMotion> shapeMotion;
    gpu::GpuCameraMotion cameraMotion{};

    bool HasMotion() const { return !shapeMotion.empty(); }

    /// Bytes of every array the GPU holds for this scene (the film not included).
    size_t Bytes() const;
};

/// Shapes and emitters at camera frame `frame`, with `meshes` from LoadSceneMeshes(scene).
/// With motion blur, lights keep frame F's choice probabilities (the densities follow the shapes).
GpuSceneData BuildGpuScene(const Scene& scene, int frame,
                           std::shared_ptr<const MeshGeometry> meshes,
                           MotionBlur motion = MotionBlur::Off);
/// The same, loading the scene's OBJ files first (throws SceneError for a bad one).
GpuSceneData BuildGpuScene(const Scene& scene, int frame, MotionBlur motion = MotionBlur::Off);

/// Camera part of the push constants.
void FillCamera(const CameraBasis& basis, int width, int height, gpu::GpuPushConstants& pc);

}  // namespace aperture
