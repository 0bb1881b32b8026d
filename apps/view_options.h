// Command-line options of `aperture view`: its own table, then the render options it shares
// with `aperture render` (the same rows, checks and meaning: render_options.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "apps/options.h"

namespace aperture::viewer {

struct ViewOptions {
    RenderOptions render;    // scene, --spp (stop there), --seed, --res, --max-depth, ...
    float exposure = 0.0f;   // --exposure STOPS, display only
    std::string script;      // --script TEXT, or the contents of --script-file FILE
    int64_t batchSpp = 0;    // --batch-spp N: samples per Render call; 0 = adapt to ~0.1 s
    std::string savePrefix;  // --save-prefix P: the S key writes P.N.exr and P.N.png
    bool dof = true;         // --no-dof: start without the keyframe's lens
};

/// Throws UsageError for a bad or render-only flag (-o, --time-limit, --stats).
ViewOptions ParseViewOptions(const std::vector<std::string>& args);

/// `aperture view --help`, from the tables.
std::string ViewUsage();

}  // namespace aperture::viewer
