#include "tracer/kernels/sampler_choice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shaders/shared/gpu_types.h"

namespace aperture {

uint32_t StrataAlongX(uint64_t n) {
    if (n <= 1)
        return 1;
    uint64_t x = uint64_t(std::sqrt(double(n)));
    while (x * x > n)
        --x;
    while (n % x != 0)
        --x;
    return uint32_t(x);
}

uint32_t PackSamplerMode(uint32_t sampler, uint32_t lightSampling, uint32_t strataX) {
    if (strataX > 0xffffu)
        throw std::invalid_argument("stratified sampler: too many strata");
    return (sampler & 0xfu) | ((lightSampling & 0xfu) << 4) | (strataX << 16);
}

glm::uvec2 SamplerModeFor(const RenderSettings& s) {
    const int64_t strata = std::clamp<int64_t>(
        s.samplerSamples > 0 ? s.samplerSamples : s.firstSample + s.spp, 1, int64_t(1) << 31);
    return {PackSamplerMode(s.sampler, s.lightSampling, StrataAlongX(uint64_t(strata))),
            uint32_t(strata)};
}

}  // namespace aperture
