#include "tracer/model/world_test.h"

#include <gtest/gtest.h>

#include "tracer/model/gpu_scene.h"
#include "tracer/scene/parser.h"

namespace aperture {
namespace {

gpu::GpuShape Cube() {
    gpu::GpuShape s{};
    s.info = glm::uvec4(gpu::kShapeCube, 0u, gpu::kNoEmitter, 0u);
    return s;
}

TEST(WorldTest, AxisAlignedCubeGetsItsWorldBounds) {
    glm::dmat4 m(1.0);
    m[0][0] = 2.0;   // x scaled by 2
    m[1][2] = -4.0;  // object y onto world -z (a quarter turn), extent 4
    m[2][1] = 1.0;   // object z onto world y
    m[1][1] = 0.0;
    m[2][2] = 0.0;
    m[3] = glm::dvec4(1.0, 2.0, 3.0, 1.0);
    gpu::GpuShape s = Cube();
    SetWorldTest(m, s);
    EXPECT_EQ(s.worldLo.w, 1.0f);
    EXPECT_EQ(glm::vec3(s.worldLo), glm::vec3(0.0f, 1.5f, 1.0f));
    EXPECT_EQ(glm::vec3(s.worldHi), glm::vec3(2.0f, 2.5f, 5.0f));
}

TEST(WorldTest, TurnedCubeAndEllipsoidKeepTheObjectTest) {
    glm::dmat4 turned(1.0);
    turned[0][1] = 1e-8;  // not a quarter turn: two non-zero entries in row y
    gpu::GpuShape cube = Cube();
    SetWorldTest(turned, cube);
    EXPECT_EQ(cube.worldLo.w, 0.0f);
    gpu::GpuShape sphere = Cube();
    sphere.info.x = gpu::kShapeSphere;
    glm::dmat4 ellipsoid(1.0);
    ellipsoid[1][1] = 2.0;
    SetWorldTest(ellipsoid, sphere);
    EXPECT_EQ(sphere.worldLo.w, 0.0f);
}

TEST(WorldTest, SphereScaledAlikeGetsItsCentreAndSquaredRadius) {
    glm::dmat4 m(0.0);
    m[0][0] = -3.0;  // turned by 180 degrees about y, SCALE 3 3 3
    m[1][1] = 3.0;
    m[2][2] = -3.0;
    m[3] = glm::dvec4(1.0, -2.0, 0.5, 1.0);
    gpu::GpuShape s = Cube();
    s.info.x = gpu::kShapeSphere;
    SetWorldTest(m, s);
    EXPECT_EQ(s.worldLo, glm::vec4(1.0f, -2.0f, 0.5f, 1.0f));
    EXPECT_EQ(s.worldHi.x, 2.25f);
}

TEST(WorldTest, ThinAgainstItsPositionKeepsTheObjectTest) {
    glm::dmat4 m(1.0);
    m[1][1] = 1e-6;
    m[3] = glm::dvec4(0.0, 3.5, 0.0, 1.0);  // the stress slab's height about the camera
    gpu::GpuShape s = Cube();
    SetWorldTest(m, s);
    EXPECT_EQ(s.worldLo.w, 0.0f);
    m[3].y = 0.0;  // at 0 the same thickness is millions of ulps
    SetWorldTest(m, s);
    EXPECT_EQ(s.worldLo.w, 1.0f);
}

TEST(WorldTest, SampleSceneShapesAreTestedInWorldSpaceThinSlabIsNot) {
    const GpuSceneData sample =
        BuildGpuScene(LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt"), 0);
    int world = 0;
    for (const gpu::GpuShape& s : sample.shapes)
        world += s.worldLo.w == 1.0f;
    EXPECT_EQ(world, 9);  // five walls, the light and the three spheres (SCALE s s s)
    const GpuSceneData thin =
        BuildGpuScene(LoadScene(APERTURE_SOURCE_DIR "/scenes/stress/thin_slab_1e-6.txt"), 0);
    EXPECT_EQ(thin.shapes.back().worldLo.w, 0.0f);
    EXPECT_EQ(thin.shapes[0].worldLo.w, 1.0f);
}

}  // namespace
}  // namespace aperture
