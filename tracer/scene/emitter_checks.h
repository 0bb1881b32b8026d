// Checks of a parsed scene for why its image would be black: nothing emits, or every emitter
// is shut inside an opaque object the camera is outside of. (A camera inside an object is
// EyeInsideObjectWarnings' case, scene_checks.h.) The caller decides whether to print them.
#pragma once

#include <string>
#include <vector>

#include "tracer/scene/scene.h"

namespace aperture {

/// "FILE:LINE:COL: warning: ..." lines for camera frame `frame` (std::out_of_range for an
/// invalid frame):
/// - no object wears a material with EMITTANCE > 0 (naming the emitting materials nobody
///   wears), or every worn emitter has radiance RGB * EMITTANCE = 0;
/// - every emitting cube or sphere lies inside one opaque (REFR 0) cube or sphere that does not
///   contain the camera's ray origin: no path from the camera reaches an emitter.
/// Empty when the scene can be lit. Emissive meshes count as reachable.
std::vector<std::string> BlackImageWarnings(const Scene& scene, int frame);

}  // namespace aperture
