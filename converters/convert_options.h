// Options shared by the scene converters (POV-Ray 3.7, Mitsuba 3) and `aperture convert`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace aperture {

/// What the POV-Ray file computes (validation/povray/README.md describes the two references).
enum class PovMode {
    Direct,  // no radiosity; emitters become light_source equivalents: direct light + specular
             // chains
    Gi,      // the same light equivalents for direct light, plus radiosity for the indirect part
};

/// How hard the POV-Ray file works (converters/README.md, "Quality presets", has the measured
/// bias and render times of both).
enum class PovQuality {
    Preview,    // seconds: each emitter face one adaptive area light, modest radiosity
    Reference,  // minutes: cos-weighted spotlight grids, the validation notes' radiosity
};

struct ConvertOptions {
    int frame = 0;                     // camera frame (objects hold their last keyframe)
    std::optional<int> width, height;  // default: the scene's RES
    std::optional<int64_t> spp;        // default: the scene's ITERATIONS
    uint32_t maxDepth = 8;             // Aperture's --max-depth: scattering events per path
    PovMode povMode = PovMode::Gi;
    // The library's default is the reference; `aperture convert` defaults to the preview
    // (ApplyPovQualityPreset). The numbers below are the reference preset's.
    PovQuality povQuality = PovQuality::Reference;
    int lightSamples =
        12;  // light_source grid along an emitter's longest edge (direct-light quadrature)
    // POV-Ray radiosity quality: the validation notes' reference values by default (4.5);
    // the CI runs lower them to fit 2 cores, and say so.
    int radiosityCount = 1600;
    double radiosityErrorBound = 0.15;
    double radiosityPretraceEnd = 0.005;
};

/// Sets povQuality and the preset's light-sample and radiosity values (explicit flags set
/// afterwards override them).
inline void ApplyPovQualityPreset(ConvertOptions& o, PovQuality quality) {
    o.povQuality = quality;
    if (quality == PovQuality::Reference) {
        o.lightSamples = 12;
        o.radiosityCount = 1600;
        o.radiosityErrorBound = 0.15;
        o.radiosityPretraceEnd = 0.005;
    } else {
        o.lightSamples = 3;  // sub-lights along an emitter's longest edge (adaptive)
        o.radiosityCount = 60;
        o.radiosityErrorBound = 0.5;
        o.radiosityPretraceEnd = 0.04;
    }
}

}  // namespace aperture
