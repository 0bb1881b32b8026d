#include "tracer/render/integrator.h"

#include <stdexcept>

#include "tracer/render/sampler_choice.h"

namespace aperture {

const char* IntegratorKindName(IntegratorKind kind) {
    switch (kind) {
        case IntegratorKind::Megakernel:
            return "megakernel";
        case IntegratorKind::Wavefront:
            return "wavefront";
        case IntegratorKind::MultiDevice:
            return "multi-device";
    }
    return "?";
}

IntegratorSupport SupportOf(IntegratorKind kind) {
    switch (kind) {
        case IntegratorKind::Megakernel:
            return MegakernelSupport();
        case IntegratorKind::Wavefront:
            return WavefrontSupport();
        case IntegratorKind::MultiDevice:
            return MultiDeviceSupport();
    }
    throw std::invalid_argument("unknown integrator kind");
}

std::string UnsupportedSetting(IntegratorKind kind, const RenderSettings& settings, bool sceneMoves,
                               uint32_t materialSort) {
    const IntegratorSupport s = SupportOf(kind);
    const std::string by =
        std::string(" is not supported by the ") + IntegratorKindName(kind) + " integrator";
    if (!s.kernelChoice && settings.kernel != KernelChoice::Auto) {
        return std::string("kernel ") + KernelChoiceName(settings.kernel) + by;
    }
    if (!s.geometryPlacement && settings.geometry != GeometryPlacement::Storage) {
        return std::string("geometry placement ") + GeometryPlacementName(settings.geometry) + by;
    }
    if (!s.regenerate && settings.regenerate != RegenerateChoice::Auto) {
        return std::string("path regeneration ") + RegenerateChoiceName(settings.regenerate) + by;
    }
    if (!s.sampler && settings.sampler != gpu::kSamplerIndependent) {
        return std::string("the ") + SamplerName(settings.sampler) + " sampler" + by;
    }
    if (!s.lightSampling && settings.lightSampling != gpu::kLightSamplingArea) {
        return std::string("light sampling ") + LightSamplingName(settings.lightSampling) + by;
    }
    if (!s.materialSort && materialSort != 0)
        return "the material sort" + by;
    if (!s.motionBlur && sceneMoves)
        return "motion blur" + by;
    return "";
}

std::unique_ptr<Integrator> MakeIntegrator(const IntegratorConfig& config,
                                           const std::vector<vk::Context*>& contexts,
                                           const GpuSceneData& scene) {
    if (contexts.empty())
        throw std::invalid_argument("MakeIntegrator: no device");
    if (config.kind != IntegratorKind::MultiDevice && contexts.size() != 1) {
        throw std::invalid_argument(std::string("the ") + IntegratorKindName(config.kind) +
                                    " integrator renders on one device");
    }
    const std::string unsupported =
        UnsupportedSetting(config.kind, RenderSettings{}, scene.HasMotion(), config.materialSort);
    if (!unsupported.empty())
        throw std::invalid_argument(unsupported);
    switch (config.kind) {
        case IntegratorKind::Megakernel:
            return MakeMegakernelIntegrator(*contexts[0], scene);
        case IntegratorKind::Wavefront:
            return MakeWavefrontIntegrator(*contexts[0], scene, config.materialSort);
        case IntegratorKind::MultiDevice:
            return MakeMultiDeviceIntegrator(contexts, scene, config.multi);
    }
    throw std::invalid_argument("unknown integrator kind");
}

}  // namespace aperture
