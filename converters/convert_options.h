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

struct ConvertOptions {
    int frame = 0;                     // camera frame (objects hold their last keyframe)
    std::optional<int> width, height;  // default: the scene's RES
    std::optional<int64_t> spp;        // default: the scene's ITERATIONS
    uint32_t maxDepth = 8;             // Aperture's --max-depth: scattering events per path
    PovMode povMode = PovMode::Gi;
    int lightSamples =
        12;  // light_source grid along an emitter's longest edge (direct-light quadrature)
    // POV-Ray radiosity quality: the validation notes' reference values by default (4.5);
    // the CI runs lower them to fit 2 cores, and say so.
    int radiosityCount = 1600;
    double radiosityErrorBound = 0.15;
    double radiosityPretraceEnd = 0.005;
};

}  // namespace aperture
