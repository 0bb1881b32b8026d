#include "tracer/kernels/kernel_specialization.h"

#include <algorithm>
#include <stdexcept>

#include "tracer/kernels/baked_kernel.h"

namespace aperture {

KernelSpecialization::KernelSpecialization(const GpuSceneData& scene)
    : meshes_(!scene.meshes->triangles.empty()),
      topIsLeaf_(scene.topNodes.size() == 1 ? 1u : 0u),
      motionBlur_(scene.HasMotion() ? 1u : 0u),
      shapeCount_(uint32_t(scene.shapes.size())),
      materialCount_(uint32_t(scene.materials.size())),
      features_(FeaturesOf(scene)) {
    if (scene.HasMotion()) {
        cannotBake_ = "objects or the camera move during the shutter";
    } else if (CanBake(scene, &cannotBake_)) {
        bakeScene_ = std::make_shared<GpuSceneData>(scene);
    }
}

std::string KernelSpecialization::GeometryMisfit(GeometryPlacement placement,
                                                 const VkPhysicalDeviceLimits& limits) const {
    return PlacementMisfit(placement, shapeCount_, materialCount_, limits);
}

KernelVariant KernelSpecialization::VariantFor(KernelChoice kernel, GeometryPlacement geometry,
                                               bool regeneratePaths, const CameraBasis& camera,
                                               const VkPhysicalDeviceLimits& limits,
                                               uint32_t sampler, uint32_t lightSampling) const {
    if (!GeometryMisfit(geometry, limits).empty())
        geometry = GeometryPlacement::Storage;
    if (kernel == KernelChoice::Generic) {
        return {.kind = KernelChoice::Generic,
                .geometry = geometry,
                .regeneratePaths = regeneratePaths,
                .sampler = sampler,
                .lightSampling = lightSampling};
    }
    if (kernel == KernelChoice::Baked && !bakeScene_) {
        throw std::runtime_error("--kernel baked: cannot bake this scene: " + cannotBake_);
    }
    KernelVariant v{.kind = kernel,
                    .features = features_,
                    .geometry = geometry,
                    .regeneratePaths = regeneratePaths,
                    .sampler = sampler,
                    .lightSampling = lightSampling};
    if (kernel == KernelChoice::Auto)
        v.kind = bakeScene_ ? KernelChoice::Baked : KernelChoice::Specialized;
    v.features.thinLens = camera.lensRadius > 0.0f;
    return v;
}

SpecializationValues KernelSpecialization::Values(const KernelVariant& variant) const {
    SpecializationValues values{};
    values[gpu::kSpecTopIsLeaf] = topIsLeaf_;
    values[gpu::kSpecMotionBlur] = motionBlur_;
    values[gpu::kSpecRegeneratePaths] = variant.regeneratePaths ? 1u : 0u;
    values[gpu::kSpecSampler] = variant.sampler;
    values[gpu::kSpecLightSampling] = variant.lightSampling;
    values[gpu::kSpecWorkgroupCounters] = variant.workgroupCounters ? 1u : 0u;
    values[gpu::kSpecReuseLightDensity] = variant.reuseLightDensity ? 1u : 0u;
    const bool shared = variant.geometry == GeometryPlacement::Shared;
    values[gpu::kSpecGeometry] = uint32_t(variant.geometry);
    values[gpu::kSpecSharedShapes] =
        shared ? std::max(shapeCount_, 1u) : 1u;  // arrays of length >= 1
    values[gpu::kSpecSharedMaterials] = shared ? std::max(materialCount_, 1u) : 1u;
    SetFeatureConstants(variant.features, values);
    return values;
}

std::vector<uint32_t> KernelSpecialization::BakedSpirv(std::span<const EmbeddedFile> sources,
                                                       const std::string& source,
                                                       const BakeChoices& choices) const {
    if (!bakeScene_)
        throw std::logic_error("BakedSpirv: cannot bake this scene: " + cannotBake_);
    return BakedKernel(*bakeScene_, sources, source, nullptr, choices);
}

}  // namespace aperture
