// `aperture view SCENE`: a window showing the progressive image of one camera keyframe,
// with mouse orbit/pan/zoom and keys for the integrator, depth of field, keyframes,
// exposure and saving (see ViewUsage). Each batch is one Renderer::Render call (the integrator
// the render flags select, tracer/render/renderer.h) with its own seed, accumulated on the host
// (accumulator.h), tone-mapped for the window only.
#pragma once

#include <string>
#include <vector>

#include "apps/view_options.h"

namespace aperture::viewer {

/// Runs the viewer until Q, Esc, the window's close button or a script's quit. Returns 0;
/// 1 with a message when there is no display (or no device can present to it) or the
/// scene is bad; 2 for a usage error.
int ViewMain(const std::vector<std::string>& args);

int RunView(const ViewOptions& options);

}  // namespace aperture::viewer
