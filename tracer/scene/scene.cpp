#include "tracer/scene/scene.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace aperture {

glm::dvec2 SinCosDegrees(double deg) {
    // Quarter turns exactly: cos(radians(90.0)) is 6e-17, and such entries in an axis-aligned
    // box's matrix are products no compiler may fold away (docs/notes/ceiling.md).
    const double turns = deg / 90.0;
    if (turns == std::floor(turns) && std::abs(turns) < 1e15) {
        static constexpr double kSin[4] = {0.0, 1.0, 0.0, -1.0};
        const int q = int(std::fmod(std::fmod(turns, 4.0) + 4.0, 4.0));
        return {kSin[q], kSin[(q + 1) % 4]};
    }
    const double r = glm::radians(deg);
    return {std::sin(r), std::cos(r)};
}

glm::dmat4 RotationXyzDegrees(const glm::dvec3& deg) {
    // The rotations glm::rotate builds about each axis, counter-clockwise seen from +axis.
    const glm::dvec2 x = SinCosDegrees(deg.x), y = SinCosDegrees(deg.y), z = SinCosDegrees(deg.z);
    glm::dmat4 rx(1.0), ry(1.0), rz(1.0);
    rx[1][1] = x.y, rx[1][2] = x.x, rx[2][1] = -x.x, rx[2][2] = x.y;
    ry[0][0] = y.y, ry[0][2] = -y.x, ry[2][0] = y.x, ry[2][2] = y.y;
    rz[0][0] = z.y, rz[0][1] = z.x, rz[1][0] = -z.x, rz[1][1] = z.y;
    return rx * ry * rz;
}

glm::dmat4 ObjectToWorldExact(const ObjectFrame& f, const glm::dvec3& origin) {
    const glm::dmat4 t = glm::translate(glm::dmat4(1.0), glm::dvec3(f.translate) - origin);
    return glm::scale(t * RotationXyzDegrees(glm::dvec3(f.rotateDeg)), glm::dvec3(f.scale));
}

glm::mat4 ObjectToWorld(const ObjectFrame& f) {
    return glm::mat4(ObjectToWorldExact(f, {}));
}

}  // namespace aperture
