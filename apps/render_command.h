#pragma once

#include "apps/options.h"

namespace aperture {

/// `aperture render`: returns the process exit status (0 done, 1 error, 130 interrupted).
int RunRender(const RenderOptions& options);

}  // namespace aperture
