#include "tracer/viewer/orbit_camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/epsilon.hpp>

namespace aperture::viewer {
namespace {

CameraBasis SampleBasis() {
    Camera camera;
    camera.width = camera.height = 100;
    camera.fovyDeg = 25.0f;
    camera.frames.push_back(CameraFrame{.eye = {0, 4.5f, 12}, .view = {0, 0, -1}, .up = {0, 1, 0}});
    return ComputeCameraBasis(camera, 0, 100, 100);
}

void ExpectNear(glm::vec3 a, glm::vec3 b) {
    EXPECT_TRUE(glm::all(glm::epsilonEqual(a, b, 1e-4f)))
        << a.x << " " << a.y << " " << a.z << " vs " << b.x << " " << b.y << " " << b.z;
}

TEST(OrbitCamera, UnmovedIsExactlyTheKeyframe) {
    const CameraBasis b = SampleBasis();
    const OrbitCamera cam(b, {0, 1, 0}, 12.0f);
    const CameraBasis out = cam.Basis(false);
    EXPECT_EQ(out.eye, b.eye);
    EXPECT_EQ(out.forward, b.forward);
    EXPECT_EQ(out.right, b.right);
    EXPECT_EQ(out.up, b.up);
    EXPECT_FALSE(cam.Moved());
    ExpectNear(cam.Pivot(), {0, 4.5f, 0});
}

TEST(OrbitCamera, OrbitKeepsThePivotCentredAndTheDistance) {
    OrbitCamera cam(SampleBasis(), {0, 1, 0}, 12.0f);
    cam.Orbit(360.0f, 0.0f);  // 90 degrees: dragging right turns the scene right, the eye to -x
    const CameraBasis b = cam.Basis(false);
    ExpectNear(b.eye, {-12, 4.5f, 0});
    ExpectNear(b.forward, {1, 0, 0});
    ExpectNear(b.up, {0, 1, 0});
    ExpectNear(b.eye + b.forward * 12.0f, cam.Pivot());
    cam.Orbit(0.0f, 1e6f);  // dragging down raises the eye; it stops short of the pole
    const CameraBasis top = cam.Basis(false);
    EXPECT_LT(top.forward.y, -0.99f);
    EXPECT_GT(top.eye.y, 4.5f + 11.9f);
    EXPECT_TRUE(std::isfinite(top.right.x));
    EXPECT_NEAR(glm::length(top.eye - cam.Pivot()), 12.0f, 1e-3f);
}

TEST(OrbitCamera, PanMovesEyeAndPivotTogetherAndZoomApproaches) {
    OrbitCamera cam(SampleBasis(), {0, 1, 0}, 12.0f);
    cam.Pan(50.0f, 0.0f, 100);  // half the image to the right: the scene follows the cursor
    const CameraBasis b = cam.Basis(false);
    const float halfWidth = 12.0f * std::tan(glm::radians(25.0f));
    ExpectNear(b.eye, {-halfWidth, 4.5f, 12});
    ExpectNear(b.forward, {0, 0, -1});
    cam.Zoom(1.0f);
    EXPECT_NEAR(cam.PivotDistance(), 10.8f, 1e-4f);
    EXPECT_NEAR(cam.Basis(false).eye.z, 10.8f, 1e-4f);
}

TEST(OrbitCamera, DofUsesTheKeyframeLensOrFocusesOnThePivot) {
    CameraBasis b = SampleBasis();
    OrbitCamera pinhole(b, {0, 1, 0}, 12.0f);
    EXPECT_EQ(pinhole.Basis(false).lensRadius, 0.0f);
    EXPECT_FLOAT_EQ(pinhole.Basis(true).focusDistance, 12.0f);
    EXPECT_FLOAT_EQ(pinhole.Basis(true).lensRadius, 0.24f);
    b.focusDistance = 7.0f;
    b.lensRadius = 0.5f;
    const OrbitCamera lens(b, {0, 1, 0}, 7.0f);
    EXPECT_EQ(lens.Basis(true).focusDistance, 7.0f);
    EXPECT_EQ(lens.Basis(true).lensRadius, 0.5f);
    EXPECT_EQ(lens.Basis(false).lensRadius, 0.0f);
}

}  // namespace
}  // namespace aperture::viewer
