#include "tracer/render/integrator.h"

#include <string>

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

std::string UnsupportedSetting(IntegratorKind kind, const IntegratorSupport& s,
                               const RenderSettings& settings, bool sceneMoves,
                               uint32_t materialSort) {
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

}  // namespace aperture
