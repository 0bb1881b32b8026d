#include "tracer/render/sampler_choice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shaders/shared/gpu_types.h"

namespace aperture {

namespace {

template <size_t N>
uint32_t ParseNamed(const std::array<NamedChoice<uint32_t>, N>& choices, const std::string& name) {
    if (const std::optional<uint32_t> v = FindChoice(choices, name))
        return *v;
    throw std::invalid_argument("expected " + JoinChoiceNames(choices) + ", got '" + name + "'");
}

}  // namespace

uint32_t ParseSampler(const std::string& name) {
    return ParseNamed(kSamplerChoices, name);
}

const char* SamplerName(uint32_t sampler) {
    return ChoiceName(kSamplerChoices, sampler);
}

uint32_t ParseLightSampling(const std::string& name) {
    return ParseNamed(kLightSamplingChoices, name);
}

const char* LightSamplingName(uint32_t lightSampling) {
    return ChoiceName(kLightSamplingChoices, lightSampling);
}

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
