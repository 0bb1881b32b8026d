// Which Mitsuba 3 integrator renders a converted scene as the tracer does, from the media that
// its objects wear (converters/README.md, "Integrator").
#pragma once

#include <string>
#include <vector>

#include "converters/scene_mapping.h"

namespace aperture {

struct MitsubaIntegrator {
    std::string type;  // "path", "volpath" or "volpathmis"
    std::string why;   // for the file's header comment
};

/// `path` without media; `volpath` where every medium is grey (the same sigma_t and albedo in
/// each channel); `volpathmis` where some medium's coefficients differ between channels.
/// volpath samples a path's distances in one channel and weighs the others by the ratio of
/// their transmittances, whose tail is too heavy to converge where a channel is nearly opaque:
/// scenes/validation/absorbing_slab.txt's 2-unit slab (green and blue transmit 3e-5 and 8e-6)
/// came out 1.42 +- 0.12 x the closed form in 16 x 1024 spp; volpathmis (spectral MIS over the
/// channels) 1.003, Aperture 1.0000 (docs/validation.md).
MitsubaIntegrator ChooseMitsubaIntegrator(const std::vector<MappedMaterial>& wornMedia);

/// Whether a medium's extinction or albedo differs between the RGB channels.
bool IsChromaticMedium(const MappedMaterial& medium);

}  // namespace aperture
