// Scene -> POV-Ray 3.7 scene description. The mapping table and every approximation are in
// converters/README.md; the file itself repeats the approximations it needed as comments.
#pragma once

#include <string>

#include "converters/convert_options.h"
#include "tracer/scene/scene.h"

namespace aperture {

/// POV-Ray text for camera frame options.frame. Throws std::runtime_error (with the
/// scene's FILE:LINE where one applies) for what cannot be converted.
std::string ToPovray(const Scene& scene, const ConvertOptions& options);

}  // namespace aperture
