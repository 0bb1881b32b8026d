// OpenEXR output of the renderer: float32 radiance, optionally the per-pixel variance of
// the mean (so validation can weigh differences by their noise), and string metadata.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tracer/io/image.h"

namespace aperture {

using ExrMetadata = std::vector<std::pair<std::string, std::string>>;

/// Writes channels R, G, B and, when `varianceOfMean` is given, variance.R, variance.G,
/// variance.B (layer "variance"), all float32 with ZIP compression, through
/// WriteFileAtomically. Each metadata pair becomes a string header attribute; a name that
/// is empty, repeated, or one of the attributes OpenEXR itself writes ("channels",
/// "compression", ...) throws rather than silently losing a value.
void WriteExr(const std::string& path, const ImageRGB& radiance, const ImageRGB* varianceOfMean,
              const ExrMetadata& metadata);

struct ExrImage {
    ImageRGB radiance;
    std::optional<ImageRGB> variance;  // present when all three variance.* channels are
    ExrMetadata metadata;              // every string attribute, sorted by name
};

/// Reads any scan-line or tiled EXR holding at least R, G, B (other pixel types are
/// converted to float by OpenEXR). Throws std::runtime_error naming the path when the file
/// cannot be read, lacks R/G/B, or holds only some of the variance channels.
ExrImage ReadExr(const std::string& path);

}  // namespace aperture
