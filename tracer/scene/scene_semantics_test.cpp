// What the parsed sample scene means: ROTAT in degrees with T * Rx * Ry * Rz * S, the camera
// looking down -z with world -x on the left, and sphere normals by the inverse transpose.
#include <gtest/gtest.h>

#include <optional>

#include "tracer/scene/camera.h"
#include "tracer/scene/parser.h"
#include "tracer/scene/scene_test_util.h"

namespace aperture {
namespace {

const std::string kSampleScene = APERTURE_SOURCE_DIR "/scenes/sampleScene.txt";

TEST(SampleScene, Contents) {
    const Scene s = LoadScene(kSampleScene, {.strict = true});
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.materials.size(), 9u);  // MATERIAL 0 to 8
    EXPECT_EQ(s.objects.size(), 9u);    // OBJECT 0 to 8
    EXPECT_EQ(s.camera.width, 800);
    EXPECT_EQ(s.camera.height, 800);
    EXPECT_EQ(s.camera.fovyDeg, 25.0f);
    EXPECT_EQ(s.camera.iterations, 5000);
    EXPECT_EQ(s.camera.file, "test.bmp");
    ASSERT_EQ(s.camera.frames.size(), 1u);
    EXPECT_EQ(s.camera.frames[0].view, glm::vec3(0, 0, -1));
    EXPECT_EQ(s.materials[1].rgb, glm::vec3(0.63f, 0.06f, 0.04f));
    EXPECT_EQ(s.materials[5].refr, 1.0f);
    EXPECT_EQ(s.materials[5].ior, 2.2f);
    EXPECT_EQ(s.materials[8].emittance, 15.0f);
    EXPECT_TRUE(s.materials[8].IsEmitter());
    EXPECT_EQ(s.objects[5].type, ShapeType::Sphere);
    EXPECT_EQ(s.objects[8].material, 8);
}

TEST(SampleScene, FloorCornersProveDegreesAndOrder) {
    const Scene s = LoadScene(kSampleScene);
    const ObjectFrame& floor = s.objects.at(0).FrameAt(0);
    ASSERT_EQ(floor.rotateDeg, glm::vec3(0, 0, 90));
    ASSERT_EQ(floor.scale, glm::vec3(0.01f, 10, 10));
    const glm::mat4 m = ObjectToWorld(floor);
    int signs = 0;  // one bit per octant reached: all 8 corners are distinct
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 c((k & 1) ? 0.5f : -0.5f, (k & 2) ? 0.5f : -0.5f, (k & 4) ? 0.5f : -0.5f);
        const glm::vec3 p = glm::vec3(m * glm::vec4(c, 1.0f));
        EXPECT_NEAR(std::fabs(p.x), 5.0f, 1e-5f) << k;
        EXPECT_NEAR(std::fabs(p.y), 0.005f, 1e-5f) << k;
        EXPECT_NEAR(std::fabs(p.z), 5.0f, 1e-5f) << k;
        signs |= 1 << ((p.x > 0) + 2 * (p.y > 0) + 4 * (p.z > 0));
    }
    EXPECT_EQ(signs, 0xFF);
}

TEST(SceneSemantics, AllThreeRotationsAgainstHandComputedMatrix) {
    using testing_util::WithLine;
    std::string text = WithLine(testing_util::kMinimalScene, 27, "TRANS 10 20 30");
    text = WithLine(text, 28, "ROTAT 90 90 90");
    const Scene s = testing_util::Parse(text);
    const glm::mat4 m = ObjectToWorld(s.objects[0].frames[0]);
    // By hand: Rx(90) Ry(90) Rz(90) = [[0,0,1],[0,-1,0],[1,0,0]] (rows); times S = (1,2,3)
    // scales its columns; T adds (10,20,30). glm is column-major: m[column][row].
    const float expected[4][4] = {{0, 0, 1, 0}, {0, -2, 0, 0}, {3, 0, 0, 0}, {10, 20, 30, 1}};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(m[c][r], expected[c][r], 1e-6f) << c << "," << r;
    // (1,1,1): scaled (1,2,3), rotated (3,-2,1), moved (13,18,31). Rz Ry Rx would give (13,22,29).
    const glm::vec3 p = glm::vec3(m * glm::vec4(1, 1, 1, 1));
    EXPECT_NEAR(glm::distance(p, glm::vec3(13, 18, 31)), 0.0f, 1e-5f);

    // Angles with no symmetry: the closed form of Rx(a) Ry(b) Rz(c), written out by hand.
    const Scene t = testing_util::Parse(WithLine(text, 28, "ROTAT 30 45 60"));
    const glm::mat4 n = ObjectToWorld(t.objects[0].frames[0]);
    const double a = glm::radians(30.0), b = glm::radians(45.0), c = glm::radians(60.0);
    const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
                 cc = std::cos(c), sc = std::sin(c);
    const double r[3][3] = {{cb * cc, -cb * sc, sb},
                            {sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb},
                            {-ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb}};
    const double scale[3] = {1, 2, 3};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            EXPECT_NEAR(n[col][row], r[row][col] * scale[col], 1e-6) << row << "," << col;
}

// Nearest hit of `ray` with the scene's cubes and spheres at frame 0 (test-side reference).
std::optional<size_t> NearestObject(const Scene& scene, const Ray& ray) {
    std::optional<size_t> nearest;
    float best = 1e30f;
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        const glm::mat4 inv = glm::inverse(ObjectToWorld(scene.objects[k].FrameAt(0)));
        const glm::vec3 o = glm::vec3(inv * glm::vec4(ray.origin, 1.0f));
        const glm::vec3 d = glm::vec3(inv * glm::vec4(ray.direction, 0.0f));
        float t = -1.0f;
        if (scene.objects[k].type == ShapeType::Cube) {
            float t0 = -1e30f, t1 = 1e30f;
            for (int i = 0; i < 3; ++i) {
                const float a = (-0.5f - o[i]) / d[i], b = (0.5f - o[i]) / d[i];
                t0 = std::max(t0, std::min(a, b));
                t1 = std::min(t1, std::max(a, b));
            }
            if (t0 <= t1)
                t = t0 > 0.0f ? t0 : t1;
        } else {
            const float qa = glm::dot(d, d), qb = glm::dot(o, d), qc = glm::dot(o, o) - 0.25f;
            const float disc = qb * qb - qa * qc;
            if (disc >= 0.0f) {
                const float t0 = (-qb - std::sqrt(disc)) / qa, t1 = (-qb + std::sqrt(disc)) / qa;
                t = t0 > 0.0f ? t0 : t1;
            }
        }
        if (t > 0.0f && t < best) {
            best = t;
            nearest = k;
        }
    }
    return nearest;
}

TEST(SampleScene, CameraRaysHitTheExpectedWalls) {
    const Scene s = LoadScene(kSampleScene);
    const int w = s.camera.width, h = s.camera.height;
    const CameraBasis basis = ComputeCameraBasis(s.camera, 0, w, h);
    const auto objectAt = [&](float px, float py) {
        const Ray ray = GeneratePrimaryRay(basis, {px, py}, {0.0f, 0.0f}, w, h);
        return NearestObject(s, ray);
    };
    // Left edge, middle row: toward -x, onto the red wall (OBJECT 3 at x = -5, material 1).
    const Ray left = GeneratePrimaryRay(basis, {0.0f, 0.5f * h}, {0.0f, 0.0f}, w, h);
    EXPECT_LT(left.direction.x, -0.4f);
    EXPECT_NEAR(left.direction.y, 0.0f, 1e-6f);
    ASSERT_EQ(objectAt(0.0f, 0.5f * h), std::optional<size_t>(3));
    EXPECT_EQ(s.objects[3].frames[0].translate.x, -5.0f);
    EXPECT_EQ(s.materials[s.objects[3].material].rgb, glm::vec3(0.63f, 0.06f, 0.04f));
    // Right edge: the green wall (OBJECT 4); centre: the back wall (OBJECT 1); bottom: floor.
    EXPECT_EQ(objectAt(float(w), 0.5f * h), std::optional<size_t>(4));
    EXPECT_EQ(objectAt(0.5f * w, 0.5f * h), std::optional<size_t>(1));
    EXPECT_EQ(objectAt(0.5f * w, h - 0.5f), std::optional<size_t>(0));
}

TEST(SceneSemantics, SphereNormalByInverseTransposeIsPerpendicularToEllipsoid) {
    ObjectFrame f;
    f.translate = {1, 2, 3};
    f.rotateDeg = {10, 20, 30};
    f.scale = {1, 2, 3};  // strongly non-uniform
    const glm::dmat4 m = glm::dmat4(ObjectToWorld(f));
    const glm::dmat4 inv = glm::inverse(m);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(m)));
    // The world-space ellipsoid as an implicit surface F(P) = 0; its gradient by central
    // differences is the reference normal, independent of the matrix algebra under test.
    const auto implicitF = [&](const glm::dvec3& p) {
        const glm::dvec3 q = glm::dvec3(inv * glm::dvec4(p, 1.0));
        return glm::dot(q, q) - 0.25;
    };
    double worstNaive = 0.0;
    for (const glm::dvec3 dir : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(1, 1, 0),
                                 glm::dvec3(1, -2, 3), glm::dvec3(-0.3, 0.5, -1)}) {
        const glm::dvec3 local = 0.5 * glm::normalize(dir);  // object-space normal direction too
        const glm::dvec3 world = glm::dvec3(m * glm::dvec4(local, 1.0));
        ASSERT_NEAR(implicitF(world), 0.0, 1e-9);
        const double h = 1e-6;
        glm::dvec3 grad;
        for (int i = 0; i < 3; ++i) {
            glm::dvec3 e(0.0);
            e[i] = h;
            grad[i] = (implicitF(world + e) - implicitF(world - e)) / (2.0 * h);
        }
        const glm::dvec3 n = glm::normalize(normalMatrix * local);
        EXPECT_NEAR(glm::length(glm::cross(n, glm::normalize(grad))), 0.0, 1e-6);
        EXPECT_GT(glm::dot(n, grad), 0.0);  // outward
        // Perpendicular to surface tangents: images of object-space tangents of the sphere.
        for (const glm::dvec3 axis : {glm::dvec3(0, 0, 1), glm::dvec3(1, 1, 1)}) {
            const glm::dvec3 tangent = glm::dmat3(m) * glm::cross(local, axis);
            if (glm::length(tangent) > 1e-9) {
                EXPECT_NEAR(glm::dot(n, glm::normalize(tangent)), 0.0, 1e-9);
            }
        }
        // The seed's normalize(hit - centre) is wrong for this scale: the check can tell.
        const glm::dvec3 naive = glm::normalize(world - glm::dvec3(f.translate));
        worstNaive = std::max(worstNaive, glm::length(glm::cross(naive, glm::normalize(grad))));
    }
    EXPECT_GT(worstNaive, 0.1);
}

}  // namespace
}  // namespace aperture
