// Scene -> Mitsuba 3 XML (scene version 3.0.0). Mapping and approximations: converters/README.md.
#pragma once

#include <string>

#include "converters/convert_options.h"
#include "tracer/scene/scene.h"

namespace aperture {

/// Mitsuba 3 XML for camera frame options.frame (options.povMode is not used). Throws
/// std::runtime_error for a frame out of range.
std::string ToMitsuba(const Scene& scene, const ConvertOptions& options);

}  // namespace aperture
