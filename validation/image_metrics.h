// Error metrics between a test image and a reference, per pixel-channel in linear radiance
// (validation-methods.md section 3.1; every epsilon is stated because the published
// variants differ).
#pragma once

#include <cstddef>

#include "tracer/io/image.h"

namespace aperture::validation {

struct ImageMetrics {
    double mse = 0.0;      // mean (x - r)^2
    double rmse = 0.0;     // sqrt(mse)
    double relMse = 0.0;   // mean (x - r)^2 / (r^2 + eps), eps = kRelMseEpsilon
    double smape = 0.0;    // mean |x - r| / (|x| + |r| + eps), in [0, 1]
    double mape = 0.0;     // mean |x - r| / (|r| + eps)
    size_t values = 0;     // finite pixel-channels the means are over
    size_t nonFinite = 0;  // pixel-channels where either image is NaN or infinite (excluded)
};

constexpr double kRelMseEpsilon = 0.01;
constexpr double kPercentageEpsilon = 0.01;  // SMAPE and MAPE

/// Metrics of `test` against `reference`; throws std::invalid_argument when sizes differ.
ImageMetrics ComputeMetrics(const ImageRGB& test, const ImageRGB& reference);

}  // namespace aperture::validation
