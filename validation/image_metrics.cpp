#include "validation/image_metrics.h"

#include <cmath>
#include <stdexcept>

namespace aperture::validation {

ImageMetrics ComputeMetrics(const ImageRGB& test, const ImageRGB& reference) {
    if (test.width != reference.width || test.height != reference.height || !test.Consistent() ||
        !reference.Consistent()) {
        throw std::invalid_argument("ComputeMetrics: images differ in size or are malformed");
    }
    ImageMetrics m;
    // Sums in double: a 4K image has 25M values and float sums would lose the small ones.
    for (size_t i = 0; i < test.rgb.size(); ++i) {
        const double x = test.rgb[i], r = reference.rgb[i];
        if (!std::isfinite(x) || !std::isfinite(r)) {
            ++m.nonFinite;
            continue;
        }
        const double d = x - r;
        m.mse += d * d;
        m.relMse += d * d / (r * r + kRelMseEpsilon);
        m.smape += std::abs(d) / (std::abs(x) + std::abs(r) + kPercentageEpsilon);
        m.mape += std::abs(d) / (std::abs(r) + kPercentageEpsilon);
        ++m.values;
    }
    if (m.values > 0) {
        const double n = double(m.values);
        m.mse /= n;
        m.relMse /= n;
        m.smape /= n;
        m.mape /= n;
    }
    m.rmse = std::sqrt(m.mse);
    return m;
}

}  // namespace aperture::validation
