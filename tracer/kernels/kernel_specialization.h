// What the pipelines of both integrators take from the scene: which build of the kernels a
// render runs (generic, specialized or baked, the geometry placement after its fallback) and
// the values of the specialization constants (shaders/shared/spec_constants.h). Built here
// once for the megakernel and the wavefront's kernels alike, so that both run the same build
// of the path code they share (shaders/lib/path_vertex.glsl).
#pragma once

#include <volk.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tracer/kernels/geometry_placement.h"
#include "tracer/kernels/kernel_features.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/scene/camera.h"
#include "tracer/util/embedded_file.h"

namespace aperture {

class KernelSpecialization {
public:
    explicit KernelSpecialization(const GpuSceneData& scene);

    bool HasMeshes() const { return meshes_; }
    bool HasMotionBlur() const { return motionBlur_ != 0u; }

    /// Why this scene cannot use `placement` on a device with these limits (empty: it can).
    std::string GeometryMisfit(GeometryPlacement placement,
                               const VkPhysicalDeviceLimits& limits) const;

    /// The variant for these choices and this camera: `geometry` falls back to storage when
    /// the scene does not fit it; Auto becomes Baked where the scene allows it, else
    /// Specialized. Throws std::runtime_error for Baked when the scene cannot be baked.
    /// `sampler` and `lightSampling` (gpu::kSampler*, kLightSampling*) are constants too.
    KernelVariant VariantFor(KernelChoice kernel, GeometryPlacement geometry, bool regeneratePaths,
                             const CameraBasis& camera, const VkPhysicalDeviceLimits& limits,
                             uint32_t sampler = gpu::kSamplerIndependent,
                             uint32_t lightSampling = gpu::kLightSamplingArea) const;

    /// Every specialization constant of the variant; the wavefront-only ones (compaction,
    /// material sort, scan phase) are 0, for its host to set.
    SpecializationValues Values(const KernelVariant& variant) const;

    /// SPIR-V of the embedded kernel `source` of the integrator's `sources` ("path_trace.comp"
    /// of the megakernel's, ...) with the scene baked in (baked_kernel.h). Only for a variant of
    /// kind Baked; `choices` as BakedSceneGlsl's (BakeChoicesFor the device).
    std::vector<uint32_t> BakedSpirv(std::span<const EmbeddedFile> sources,
                                     const std::string& source, const BakeChoices& choices) const;

private:
    bool meshes_;
    uint32_t topIsLeaf_;   // the top level is one leaf, so the kernels loop over the shapes
    uint32_t motionBlur_;  // something moves during the shutter
    uint32_t shapeCount_;
    uint32_t materialCount_;
    KernelFeatures features_;
    std::string cannotBake_;  // empty: the scene can be baked (baked_kernel.h)
    std::shared_ptr<const GpuSceneData> bakeScene_;  // kept for the baked kernels
};

}  // namespace aperture
