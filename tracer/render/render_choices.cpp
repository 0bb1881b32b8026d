#include "tracer/render/render_choices.h"

#include <optional>
#include <stdexcept>

namespace aperture {

const char* GeometryPlacementName(GeometryPlacement placement) {
    return ChoiceName(kGeometryPlacementChoices, placement);
}

GeometryPlacement ParseGeometryPlacement(const std::string& text) {
    if (const auto p = FindChoice(kGeometryPlacementChoices, text))
        return *p;
    throw std::invalid_argument("expected " + JoinChoiceNames(kGeometryPlacementChoices) +
                                ", got '" + text + "'");
}

const char* KernelChoiceName(KernelChoice choice) {
    return ChoiceName(kKernelChoices, choice);
}

KernelChoice ParseKernelChoice(const std::string& text) {
    if (const auto c = FindChoice(kKernelChoices, text))
        return *c;
    throw std::invalid_argument("expected " + JoinChoiceNames(kKernelChoices) + ", got '" + text +
                                "'");
}

const char* RegenerateChoiceName(RegenerateChoice choice) {
    return ChoiceName(kRegenerateChoices, choice);
}

RegenerateChoice ParseRegenerateChoice(const std::string& text) {
    if (const auto c = FindChoice(kRegenerateChoices, text))
        return *c;
    throw std::invalid_argument("expected " + JoinChoiceNames(kRegenerateChoices) + ", got '" +
                                text + "'");
}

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

}  // namespace aperture
