// Checks of a parsed scene that are about what it shows rather than how it is written; the
// caller decides whether to print them (the parser has no notion of "frame being rendered").
#pragma once

#include <string>
#include <vector>

#include "tracer/scene/scene.h"

namespace aperture {

/// One "FILE:LINE:COL: warning: ..." (at the OBJECT header) for each cube or sphere that
/// contains the camera eye of camera frame `frame`: every primary ray then starts inside it,
/// which is usually a mistake (pr15's light box around the eye is the intended exception).
/// Meshes are skipped. `frame` must be a valid camera frame (std::out_of_range otherwise).
std::vector<std::string> EyeInsideObjectWarnings(const Scene& scene, int frame);

}  // namespace aperture
