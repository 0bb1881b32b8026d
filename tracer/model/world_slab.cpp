#include "tracer/model/world_slab.h"

#include <cmath>

namespace aperture {

void SetWorldSlab(const glm::dmat4& toWorld, gpu::GpuShape& shape) {
    shape.worldLo = glm::vec4(0.0f);
    shape.worldHi = glm::vec4(0.0f);
    if (shape.info.x != gpu::kShapeCube)
        return;
    glm::vec3 lo, hi;
    for (int row = 0; row < 3; ++row) {
        int nonZero = 0;
        double half = 0.0;
        for (int col = 0; col < 3; ++col) {
            const double m = toWorld[col][row];  // glm is column-major
            if (m != 0.0) {
                ++nonZero;
                half = 0.5 * std::abs(m);
            }
        }
        if (nonZero != 1 || !std::isfinite(half))
            return;  // turned off the axes (or degenerate): the object-space test
        const double c = toWorld[3][row];
        lo[row] = float(c - half);
        hi[row] = float(c + half);
        const float magnitude = std::max(std::abs(lo[row]), std::abs(hi[row]));
        const float ulp = std::nextafter(magnitude, INFINITY) - magnitude;
        if (!std::isfinite(magnitude) || hi[row] - lo[row] < kWorldSlabMinUlps * ulp)
            return;
    }
    shape.worldLo = glm::vec4(lo, 1.0f);
    shape.worldHi = glm::vec4(hi, 0.0f);
}

}  // namespace aperture
