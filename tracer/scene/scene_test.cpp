// ObjectToWorld's rotations: exact at quarter turns (so an axis-aligned box's matrix is a
// permutation with scales and nothing else), glm::rotate's convention everywhere else.
#include "tracer/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace aperture {
namespace {

TEST(SinCosDegrees, QuarterTurnsAreExact) {
    const struct {
        double deg, sin, cos;
    } cases[] = {
        {0, 0, 1},    {90, 1, 0},    {180, 0, -1}, {270, -1, 0},  {360, 0, 1},
        {-90, -1, 0}, {-180, 0, -1}, {450, 1, 0},  {-450, -1, 0}, {720, 0, 1},
    };
    for (const auto& c : cases) {
        const glm::dvec2 sc = SinCosDegrees(c.deg);
        EXPECT_EQ(sc.x, c.sin) << c.deg;
        EXPECT_EQ(sc.y, c.cos) << c.deg;
    }
}

TEST(SinCosDegrees, OtherAnglesAreTheRadiansSinAndCos) {
    for (double deg : {1e-7, 30.0, 45.0, 89.999, 90.001, -137.5, 1000.25}) {
        const double r = deg * 3.14159265358979323846 / 180.0;
        EXPECT_EQ(SinCosDegrees(deg).x, std::sin(r)) << deg;
        EXPECT_EQ(SinCosDegrees(deg).y, std::cos(r)) << deg;
    }
}

TEST(ObjectToWorld, QuarterTurnsGiveExactZerosAndGlmsMatrixOtherwise) {
    const ObjectFrame wall{
        .translate = {0, 5, -5}, .rotateDeg = {0, 90, 0}, .scale = {.01f, 10, 10}};
    const glm::mat4 m = ObjectToWorld(wall);
    // Ry(90) maps x to -z and z to x: the columns are -0.01 z, 10 y and 10 x exactly.
    EXPECT_EQ(m[0], glm::vec4(0, 0, -0.01f, 0));
    EXPECT_EQ(m[1], glm::vec4(0, 10, 0, 0));
    EXPECT_EQ(m[2], glm::vec4(10, 0, 0, 0));
    EXPECT_EQ(m[3], glm::vec4(0, 5, -5, 1));

    const ObjectFrame tilted{
        .translate = {1, 2, 3}, .rotateDeg = {30, -45, 100}, .scale = {2, 3, 4}};
    glm::dmat4 g = glm::translate(glm::dmat4(1.0), glm::dvec3(tilted.translate));
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 a(0.0);
        a[axis] = 1.0;
        g = glm::rotate(g, glm::radians(double(tilted.rotateDeg[axis])), a);
    }
    g = glm::scale(g, glm::dvec3(tilted.scale));
    const glm::dmat4 e = ObjectToWorldExact(tilted, {0.5, 0, 0});
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(e[c][r], g[c][r] - (c == 3 && r == 0 ? 0.5 : 0.0), 1e-14) << c << r;
}

}  // namespace
}  // namespace aperture
