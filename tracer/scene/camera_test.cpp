#include "tracer/scene/camera.h"

#include <gtest/gtest.h>

namespace aperture {
namespace {

Camera MakeCamera(float fovy, glm::vec3 view, float dof = 0.0f, float aperture = 0.0f) {
    Camera cam;
    cam.width = 800;
    cam.height = 800;
    cam.fovyDeg = fovy;
    cam.iterations = 1;
    CameraFrame f;
    f.eye = {0.0f, 4.5f, 12.0f};
    f.view = view;
    f.up = {0.0f, 1.0f, 0.0f};
    f.dof = dof;
    f.aperture = aperture;
    cam.frames.push_back(f);
    return cam;
}

TEST(Camera, CentreRayFollowsView) {
    const Camera cam = MakeCamera(25.0f, {0, 0, -1});
    const CameraBasis b = ComputeCameraBasis(cam, 0, 800, 800);
    const Ray r = GeneratePrimaryRay(b, {400.0f, 400.0f}, {0.0f, 0.0f}, 800, 800);
    EXPECT_NEAR(r.direction.x, 0.0f, 1e-6f);
    EXPECT_NEAR(r.direction.y, 0.0f, 1e-6f);
    EXPECT_NEAR(r.direction.z, -1.0f, 1e-6f);
    EXPECT_EQ(r.origin, cam.frames[0].eye);
}

TEST(Camera, FovyIsTheVerticalHalfAngle) {
    const Camera cam = MakeCamera(25.0f, {0, 0, -1});
    const CameraBasis b = ComputeCameraBasis(cam, 0, 800, 800);
    // The top edge of the film, centre column: 25 degrees above the view direction.
    const Ray top = GeneratePrimaryRay(b, {400.0f, 0.0f}, {0.0f, 0.0f}, 800, 800);
    EXPECT_NEAR(glm::degrees(std::atan2(top.direction.y, -top.direction.z)), 25.0f, 1e-4f);
    // Left edge, middle row: towards -x (row 0 is the top, column 0 the left, no flip).
    const Ray left = GeneratePrimaryRay(b, {0.0f, 400.0f}, {0.0f, 0.0f}, 800, 800);
    EXPECT_LT(left.direction.x, 0.0f);
    EXPECT_NEAR(glm::degrees(std::atan2(-left.direction.x, -left.direction.z)), 25.0f, 1e-4f);
}

TEST(Camera, WideOutputWidensHorizontalFieldOnly) {
    const Camera cam = MakeCamera(25.0f, {0, 0, -1});
    const CameraBasis b = ComputeCameraBasis(cam, 0, 1600, 800);
    EXPECT_NEAR(b.tanHalfX, 2.0f * std::tan(glm::radians(25.0f)), 1e-6f);
    EXPECT_NEAR(b.tanHalfY, std::tan(glm::radians(25.0f)), 1e-6f);
}

TEST(Camera, NonOrthogonalUpIsOrthogonalised) {
    Camera cam = MakeCamera(25.0f, {0, 0, -2});
    cam.frames[0].up = {0.0f, 1.0f, 1.0f};
    const CameraBasis b = ComputeCameraBasis(cam, 0, 800, 800);
    EXPECT_NEAR(glm::dot(b.up, b.forward), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(b.right, b.forward), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(b.up), 1.0f, 1e-6f);
    EXPECT_NEAR(b.viewLength, 2.0f, 1e-6f);
}

TEST(Camera, LensFollowsTheFormatAuthorsUnits) {
    // pr15: DOF 12, APERATURE 1500, RES 800, FOVY 25, |VIEW| 1.
    const Camera cam = MakeCamera(25.0f, {0, 0, -1}, 12.0f, 1500.0f);
    const CameraBasis b = ComputeCameraBasis(cam, 0, 800, 800);
    const float diameter = 1500.0f * std::tan(glm::radians(25.0f)) / 800.0f;
    EXPECT_NEAR(2.0f * b.lensRadius, diameter, 1e-6f);
    // A preview at another resolution keeps the same lens.
    EXPECT_NEAR(ComputeCameraBasis(cam, 0, 200, 200).lensRadius, b.lensRadius, 1e-7f);
}

TEST(Camera, ThinLensRaysMeetOnTheFocalSphere) {
    const Camera cam = MakeCamera(25.0f, {0, 0, -1}, 12.0f, 1500.0f);
    const CameraBasis b = ComputeCameraBasis(cam, 0, 800, 800);
    const glm::vec2 film{123.0f, 456.0f};
    const Ray a = GeneratePrimaryRay(b, film, {0.0f, 0.0f}, 800, 800);
    const Ray c = GeneratePrimaryRay(b, film, {0.7f, -0.5f}, 800, 800);
    // Both rays pass through F = eye + normalize(P - eye) * DOF.
    const Ray pin =
        GeneratePrimaryRay(ComputeCameraBasis(MakeCamera(25.0f, {0, 0, -1}), 0, 800, 800), film,
                           {0.0f, 0.0f}, 800, 800);
    const glm::vec3 focus = cam.frames[0].eye + pin.direction * 12.0f;
    for (const Ray& r : {a, c}) {
        const float t = glm::dot(focus - r.origin, r.direction);
        EXPECT_LT(glm::length(r.origin + t * r.direction - focus), 1e-4f);
    }
    // Origins lie on the image plane, |VIEW| in front of the eye.
    EXPECT_NEAR(glm::dot(c.origin - cam.frames[0].eye, b.forward), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace aperture
