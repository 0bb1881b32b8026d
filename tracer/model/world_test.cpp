#include "tracer/model/world_test.h"

#include <cmath>

namespace aperture {

void SetWorldTest(const glm::dmat4& toWorld, gpu::GpuShape& shape) {
    shape.worldLo = glm::vec4(0.0f);
    shape.worldHi = glm::vec4(0.0f);
    const uint32_t type = shape.info.x;
    if (type != gpu::kShapeCube && type != gpu::kShapeSphere)
        return;
    glm::dvec3 scale;  // |the one non-zero entry| of each row of the linear part
    for (int row = 0; row < 3; ++row) {
        int nonZero = 0;
        for (int col = 0; col < 3; ++col) {
            const double m = toWorld[col][row];  // glm is column-major
            if (m != 0.0) {
                ++nonZero;
                scale[row] = std::abs(m);
            }
        }
        if (nonZero != 1 || !std::isfinite(scale[row]))
            return;  // turned off the axes (or degenerate): the object-space test
    }
    const glm::dvec3 centre(toWorld[3]);
    if (type == gpu::kShapeSphere) {
        if (scale.x != scale.y || scale.x != scale.z)
            return;  // an ellipsoid
        const double r = 0.5 * scale.x;
        shape.worldLo = glm::vec4(glm::vec3(centre), 1.0f);
        shape.worldHi = glm::vec4(float(r * r), 0.0f, 0.0f, 0.0f);
        return;
    }
    glm::vec3 lo, hi;
    for (int row = 0; row < 3; ++row) {
        const double half = 0.5 * scale[row];
        lo[row] = float(centre[row] - half);
        hi[row] = float(centre[row] + half);
        const float magnitude = std::max(std::abs(lo[row]), std::abs(hi[row]));
        const float ulp = std::nextafter(magnitude, INFINITY) - magnitude;
        if (!std::isfinite(magnitude) || hi[row] - lo[row] < kWorldSlabMinUlps * ulp)
            return;
    }
    shape.worldLo = glm::vec4(lo, 1.0f);
    shape.worldHi = glm::vec4(hi, 0.0f);
}

}  // namespace aperture
