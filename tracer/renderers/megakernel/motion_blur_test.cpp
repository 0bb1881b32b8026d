// Motion blur (BuildGpuScene with MotionBlur, shaders/lib/motion.glsl) on the default Vulkan
// device. An emissive sphere of radiance 1 against black, seen by a pinhole camera, makes every
// sample 0 or 1, so each pixel's mean is a binomial proportion whose expectation has a closed
// form over time: the sphere covers a camera ray while the distance from its moving centre to
// the ray's line is below its radius, a quadratic in the shutter time. That time, averaged over
// the pixel (a fine quadrature), is what the film must show within a few binomial standard errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "tracer/model/gpu_scene.h"
#include "tracer/render/film.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/mesh_test_util.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

using testing::MaterialBlock;

constexpr int kWidth = 64;
constexpr int kHeight = 24;
constexpr float kFovy = 10.0f;
constexpr double kRadius = 1.0;  // sphere SCALE 2

struct Keyframe {
    std::string a, b;  // frame 0 and frame 1 ("" = no frame 1)
};

std::string CameraText(const Keyframe& eye, const Keyframe& view = {"0 0 -1", "0 0 -1"}) {
    std::ostringstream s;
    s << "CAMERA\nRES " << kWidth << " " << kHeight << "\nFOVY " << kFovy
      << "\nITERATIONS 16\nFILE test.png\nframe 0\nEYE " << eye.a << "\nVIEW " << view.a
      << "\nUP 0 1 0\n";
    if (!eye.b.empty())
        s << "frame 1\nEYE " << eye.b << "\nVIEW " << view.b << "\nUP 0 1 0\n";
    return s.str() + "\n";
}

std::string ObjectText(int id, const std::string& type, int material, const Keyframe& trans,
                       const Keyframe& rotat = {"0 0 0", "0 0 0"},
                       const Keyframe& scale = {"1 1 1", "1 1 1"}) {
    std::ostringstream s;
    s << "OBJECT " << id << "\n"
      << type << "\nmaterial " << material << "\nframe 0\nTRANS " << trans.a << "\nROTAT "
      << rotat.a << "\nSCALE " << scale.a << "\n";
    if (!trans.b.empty())
        s << "frame 1\nTRANS " << trans.b << "\nROTAT " << rotat.b << "\nSCALE " << scale.b << "\n";
    return s.str() + "\n";
}

// Material 0: radiance 1; material 1: black (absorbs everything).
std::string Materials() {
    return MaterialBlock(0, "1 1 1", 0, 0, 0, 1) + MaterialBlock(1, "0 0 0", 0, 0, 0, 0);
}

// `count` black cubes behind the camera (no camera ray reaches them): they give the top level
// several nodes, so the render goes through the BVH traversal instead of the one-leaf loop.
std::string Clutter(int firstId, int count) {
    std::string s;
    for (int i = 0; i < count; ++i) {
        const std::string at = std::to_string(-20 + 2 * i) + " 0 40";
        s += ObjectText(firstId + i, "cube", 1, {at, ""});
    }
    return s;
}

FilmSums Render(const Scene& scene, MotionBlur motion, int64_t spp, uint32_t seed = 3,
                GpuSceneData* built = nullptr) {
    GpuSceneData data = BuildGpuScene(scene, 0, motion);
    MegakernelRenderer tracer(vk::DefaultContext(), data);
    const RenderSettings s{
        .width = kWidth, .height = kHeight, .spp = spp, .seed = seed, .maxDepth = 4};
    FilmSums film = tracer.Render(s, ComputeCameraBasis(scene.camera, 0, kWidth, kHeight), {},
                                  nullptr, nullptr);
    if (built)
        *built = std::move(data);
    return film;
}

// Fraction of the shutter during which a sphere whose centre moves linearly from c0 to c1 and
// whose radius grows linearly from r0 to r1 covers the ray from eye along d (unit): where
// |offset of the centre from the line|^2 - r^2, a quadratic in t, is negative.
double CoveredTime(glm::dvec3 eye, glm::dvec3 d, glm::dvec3 c0, glm::dvec3 c1, double r0,
                   double r1) {
    const glm::dvec3 w0 = c0 - eye, motion = c1 - c0;
    const glm::dvec3 p = w0 - glm::dot(w0, d) * d;  // centre's offset from the line at t = 0
    const glm::dvec3 q = motion - glm::dot(motion, d) * d;
    const double dr = r1 - r0;
    const double a = glm::dot(q, q) - dr * dr, b = 2.0 * (glm::dot(p, q) - r0 * dr),
                 c = glm::dot(p, p) - r0 * r0;
    std::vector<double> cuts{0.0, 1.0};
    const double disc = b * b - 4.0 * a * c;
    if (a != 0.0 && disc > 0.0) {
        for (double sign : {-1.0, 1.0}) {
            const double t = (-b + sign * std::sqrt(disc)) / (2.0 * a);
            if (t > 0.0 && t < 1.0)
                cuts.push_back(t);
        }
    } else if (a == 0.0 && b != 0.0 && -c / b > 0.0 && -c / b < 1.0) {
        cuts.push_back(-c / b);
    }
    std::sort(cuts.begin(), cuts.end());
    double covered = 0.0;
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double t = 0.5 * (cuts[i] + cuts[i + 1]);
        if ((a * t + b) * t + c < 0.0)
            covered += cuts[i + 1] - cuts[i];
    }
    return covered;
}

// Expected mean of each pixel: the covered time averaged over a grid of film points in it,
// through the frame-0 camera (a camera that only translates is the sphere moving the other way).
std::vector<double> ExpectedCoverage(const Scene& scene, glm::dvec3 c0, glm::dvec3 c1,
                                     double r0 = kRadius, double r1 = kRadius) {
    const CameraBasis b = ComputeCameraBasis(scene.camera, 0, kWidth, kHeight);
    constexpr int kGrid = 24;
    std::vector<double> expected(size_t(kWidth) * kHeight);
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            double sum = 0.0;
            for (int j = 0; j < kGrid; ++j) {
                for (int i = 0; i < kGrid; ++i) {
                    const glm::vec2 film(float(x) + (float(i) + 0.5f) / kGrid,
                                         float(y) + (float(j) + 0.5f) / kGrid);
                    const Ray ray = GeneratePrimaryRay(b, film, glm::vec2(0.0f), kWidth, kHeight);
                    sum += CoveredTime(glm::dvec3(ray.origin),
                                       glm::normalize(glm::dvec3(ray.direction)), c0, c1, r0, r1);
                }
            }
            expected[size_t(y) * kWidth + x] = sum / (kGrid * kGrid);
        }
    }
    return expected;
}

// Every pixel's mean (red channel; all three are equal) within 5 binomial standard errors of its
// expectation (plus the quadrature's error), and the normalised squared errors of the partly
// covered pixels averaging about 1, as they must if the spread is binomial around the truth.
void ExpectCoverage(const FilmSums& film, const std::vector<double>& expected) {
    const double n = double(film.spp);
    const ImageRGB mean = FilmMean(film);
    double chi2 = 0.0;
    int partial = 0, failures = 0;
    double partialSum = 0.0;
    for (size_t i = 0; i < expected.size(); ++i) {
        const double p = expected[i], m = mean.rgb[3 * i];
        const double sigma = std::sqrt(std::max(p * (1.0 - p), 0.0) / n);
        if (std::abs(m - p) > 5.0 * sigma + 0.01 && failures++ < 10) {
            ADD_FAILURE() << "pixel (" << i % kWidth << ", " << i / kWidth << "): mean " << m
                          << ", expected " << p << " +- " << sigma;
        }
        if (p > 0.05 && p < 0.95) {
            chi2 += (m - p) * (m - p) / (sigma * sigma);
            partialSum += p;
            ++partial;
        }
    }
    EXPECT_EQ(failures, 0);
    ASSERT_GT(partial, 200) << "the test scene must blur most of the sphere's pixels";
    EXPECT_LT(chi2 / partial, 1.5)
        << partial << " partly covered pixels, mean coverage " << partialSum / partial;
}

const Keyframe kStill{"0 0 10", ""};

std::string MovingSphere(int clutter = 0) {
    return Materials() + CameraText({"0 0 10", "0 0 10"}) +
           ObjectText(0, "sphere", 0, {"-1.5 0.2 0", "1.5 -0.3 0"}, {"0 0 0", "0 0 0"},
                      {"2 2 2", "2 2 2"}) +
           Clutter(1, clutter);
}

TEST(MotionBlur, MovingSphereCoversEachPixelForItsAnalyticFractionOfTheShutter) {
    const Scene scene = ParseSceneText(MovingSphere(), "test.txt", ".");
    GpuSceneData data;
    const FilmSums film = Render(scene, MotionBlur::On, 256, 3, &data);
    ASSERT_TRUE(data.HasMotion());
    ASSERT_EQ(data.topNodes.size(), 1u);  // the one-leaf loop of Trace and Occluded
    ExpectCoverage(film, ExpectedCoverage(scene, {-1.5, 0.2, 0}, {1.5, -0.3, 0}));
}

TEST(MotionBlur, MovingSphereThroughTheTopLevelBvhSweptBounds) {
    const Scene scene = ParseSceneText(MovingSphere(24), "test.txt", ".");
    GpuSceneData data;
    const FilmSums film = Render(scene, MotionBlur::On, 256, 4, &data);
    ASSERT_GT(data.topNodes.size(), 1u);  // TraceScene, whose boxes must hold the whole sweep
    ExpectCoverage(film, ExpectedCoverage(scene, {-1.5, 0.2, 0}, {1.5, -0.3, 0}));
}

TEST(MotionBlur, GrowingSphereWithOrWithoutTurning) {
    // SCALE 1.6 -> 2.6: the radius grows linearly, 0.8 -> 1.3, at a fixed ROTAT or turning.
    for (const Keyframe& rotat :
         {Keyframe{"20 30 40", "20 30 40"}, Keyframe{"20 30 40", "-50 80 10"}}) {
        const Scene scene = ParseSceneText(Materials() + CameraText({"0 0 10", "0 0 10"}) +
                                               ObjectText(0, "sphere", 0, {"-1.2 0 0", "1.2 0.3 0"},
                                                          rotat, {"1.6 1.6 1.6", "2.6 2.6 2.6"}),
                                           "test.txt", ".");
        GpuSceneData data;
        const FilmSums film = Render(scene, MotionBlur::On, 256, 9, &data);
        ASSERT_TRUE(data.HasMotion());
        ExpectCoverage(film, ExpectedCoverage(scene, {-1.2, 0, 0}, {1.2, 0.3, 0}, 0.8, 1.3));
    }
}

TEST(MotionBlur, MovingCameraBlursAsTheSceneMovingTheOtherWay) {
    // The camera slides from (1.5, -0.2) to (-1.5, 0.3) past a still sphere: seen from its first
    // position, the sphere moves from (0, 0) to (3, -0.5).
    const Scene scene =
        ParseSceneText(Materials() + CameraText({"1.5 -0.2 10", "-1.5 0.3 10"}) +
                           ObjectText(0, "sphere", 0, {"0 0 0", ""}, {"0 0 0", ""}, {"2 2 2", ""}),
                       "test.txt", ".");
    GpuSceneData data;
    const FilmSums film = Render(scene, MotionBlur::On, 256, 5, &data);
    ASSERT_TRUE(data.HasMotion());
    EXPECT_EQ(data.shapeMotion[0].translate[0].w, 0.0f);  // the sphere itself is still
    ExpectCoverage(film, ExpectedCoverage(scene, {0, 0, 0}, {3, -0.5, 0}));
}

TEST(MotionBlur, WithoutMotionBlurTheImageIsFrameZerosBitForBit) {
    const Scene moving = ParseSceneText(MovingSphere(), "test.txt", ".");
    const Scene frameZero = ParseSceneText(
        Materials() + CameraText(kStill) +
            ObjectText(0, "sphere", 0, {"-1.5 0.2 0", ""}, {"0 0 0", ""}, {"2 2 2", ""}),
        "test.txt", ".");
    const FilmSums reference = Render(frameZero, MotionBlur::Off, 16);
    for (const auto& [scene, motion] :
         {std::pair{&moving, MotionBlur::Off}, std::pair{&frameZero, MotionBlur::On}}) {
        const FilmSums film = Render(*scene, motion, 16);
        ASSERT_EQ(film.sum.size(), reference.sum.size());
        EXPECT_EQ(
            std::memcmp(film.sum.data(), reference.sum.data(), film.sum.size() * sizeof(glm::vec4)),
            0);
        EXPECT_EQ(std::memcmp(film.sumSq.data(), reference.sumSq.data(),
                              film.sum.size() * sizeof(glm::vec4)),
                  0);
    }
    // And the sharp frame differs from the blurred one, so the comparison above can fail.
    const ImageRGB sharp = FilmMean(reference),
                   blurred = FilmMean(Render(moving, MotionBlur::On, 16));
    double difference = 0.0;
    for (size_t i = 0; i < sharp.rgb.size(); ++i)
        difference += std::abs(sharp.rgb[i] - blurred.rgb[i]);
    EXPECT_GT(difference / double(sharp.rgb.size()), 0.05);
}

// A lit scene of rotated, non-uniformly scaled cubes and ellipsoids, emitters among them, whose
// frame 1 repeats frame 0, so nothing moves.
std::string StillLitScene(bool twoFrames) {
    const auto still = [&](const std::string& v) { return Keyframe{v, twoFrames ? v : ""}; };
    return MaterialBlock(0, "1 1 1", 0, 0, 0, 20) + MaterialBlock(1, "0.7 0.6 0.5", 0, 0, 0, 0) +
           MaterialBlock(2, "0.3 0.5 0.7", 0.3, 0, 0, 0, 20, "0.5 0.5 0.5") +
           CameraText(still("0.3 0.5 14"), still("0 -0.05 -1")) +
           ObjectText(0, "cube", 0, still("-2 2.5 -1"), still("20 35 50"), still("1.5 0.3 0.8")) +
           ObjectText(1, "sphere", 0, still("2.5 2 0"), still("10 -30 60"), still("0.5 1.5 0.8")) +
           ObjectText(2, "cube", 1, still("0 -2 0"), still("5 20 -10"), still("8 0.5 4")) +
           ObjectText(3, "cube", 2, still("-1 0 0.5"), still("30 45 60"), still("1 2 0.7")) +
           ObjectText(4, "sphere", 1, still("1.2 -0.3 0"), still("0 40 -25"), still("2.2 1 1.4"));
}

TEST(MotionBlur, StillSceneWithMotionBlurIsTheSameRender) {
    // Nothing moves: the kernel without motion code, so the very same image.
    const Scene scene = ParseSceneText(StillLitScene(true), "test.txt", ".");
    GpuSceneData data;
    const FilmSums with = Render(scene, MotionBlur::On, 8, 6, &data);
    EXPECT_FALSE(data.HasMotion());
    const FilmSums without = Render(scene, MotionBlur::Off, 8, 6);
    EXPECT_EQ(std::memcmp(with.sum.data(), without.sum.data(), with.sum.size() * sizeof(glm::vec4)),
              0);
}

TEST(MotionBlur, InterpolatedTransformsEqualTheParsersComposition) {
    // The motion kernel forced on a still scene composes every shape's T Rx Ry Rz S and the
    // camera in the shader, and recomputes the emitters' areas there; with the same random
    // numbers, the image must be the host-composed one up to float rounding at silhouettes.
    const Scene scene = ParseSceneText(StillLitScene(true), "test.txt", ".");
    GpuSceneData data;
    const FilmSums forced = Render(scene, MotionBlur::Always, 64, 7, &data);
    ASSERT_TRUE(data.HasMotion());
    const FilmSums plain =
        Render(ParseSceneText(StillLitScene(false), "test.txt", "."), MotionBlur::Off, 64, 7);
    const ImageRGB a = FilmMean(forced), b = FilmMean(plain);
    const ImageRGB va = FilmVarianceOfMean(forced), vb = FilmVarianceOfMean(plain);
    int outliers = 0;
    double meanA = 0.0, meanB = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        meanA += a.rgb[i];
        meanB += b.rgb[i];
        if (std::abs(a.rgb[i] - b.rgb[i]) > 4.0 * std::sqrt(va.rgb[i] + vb.rgb[i]) + 1e-3)
            ++outliers;
    }
    EXPECT_GT(meanB / double(a.rgb.size()), 0.05);  // the scene is lit
    EXPECT_NEAR(meanA, meanB, 1e-3 * std::abs(meanB));
    EXPECT_LE(outliers, int(a.rgb.size() / 200)) << "of " << a.rgb.size() << " pixel channels";
}

// Inside an enclosure of radiance 1, a convex diffuse object of albedo a reflects exactly a
// whatever the enclosure's shape (megakernel_renderer_test.cpp), so also while the enclosure grows,
// stretches and turns during the shutter: light sampling must use its area at the sample's time.
void ExpectMovingFurnace(const std::string& enclosure) {
    const Scene scene = ParseSceneText(
        MaterialBlock(0, "1 1 1", 0, 0, 0, 1) + MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0) +
            CameraText({"0 0 1.5", "0 0 1.5"}) +  // the object fills the view at all times
            ObjectText(0, enclosure, 0, {"0 0.5 0", "1 0 0.5"}, {"0 0 0", "20 40 -30"},
                       {"12 30 20", "30 20 25"}) +
            ObjectText(1, "sphere", 1, {"0 0 0", "0.2 0.1 -0.3"}, {"0 0 0", "0 0 0"},
                       {"2 2 2", "2.2 2.2 2.2"}),
        "test.txt", ".");
    GpuSceneData data;
    const FilmSums film = Render(scene, MotionBlur::On, 32, 8, &data);
    ASSERT_TRUE(data.HasMotion());
    const ImageRGB m = FilmMean(film), v = FilmVarianceOfMean(film);
    double sum = 0.0, var = 0.0;
    for (size_t i = 0; i < m.rgb.size(); ++i) {
        sum += m.rgb[i];
        var += v.rgb[i];
    }
    const double n = double(m.rgb.size());
    EXPECT_NEAR(sum / n, 0.5, 4.0 * std::sqrt(var) / n + 1e-4) << enclosure;
}

TEST(MotionBlur, DiffuseInAMovingCubeFurnaceReflectsItsAlbedo) {
    ExpectMovingFurnace("cube");
}
TEST(MotionBlur, DiffuseInAMovingEllipsoidFurnaceReflectsItsAlbedo) {
    ExpectMovingFurnace("sphere");
}

TEST(MotionBlur, MovingMeshBlursAsTheSameAnalyticCube) {
    // The mesh kernel: an OBJ of the format's cube moving and turning through the shutter blurs
    // as the analytic cube does (the same random numbers; rounding differs only at edges).
    const std::string obj = testing::WriteCubeObj("motion_cube.obj");
    const auto scene = [&](const std::string& type) {
        return testing::ParseMeshScene(Materials() + CameraText({"0 0 10", "0 0 10"}) +
                                       ObjectText(0, type, 0, {"-1.5 0.2 0", "1.5 -0.3 0"},
                                                  {"10 20 30", "40 -30 90"},
                                                  {"1.5 1.2 1", "1 1.5 1.2"}));
    };
    GpuSceneData meshData;
    const FilmSums mesh = Render(scene(obj), MotionBlur::On, 128, 10, &meshData);
    ASSERT_FALSE(meshData.meshes->triangles.empty());
    const FilmSums cube = Render(scene("cube"), MotionBlur::On, 128, 10);
    const ImageRGB a = FilmMean(mesh), b = FilmMean(cube);
    int differing = 0, blurred = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3) {
        const double p = 0.5 * (a.rgb[i] + b.rgb[i]);
        if (p > 0.05 && p < 0.95)
            ++blurred;
        if (std::abs(a.rgb[i] - b.rgb[i]) >
            4.0 * std::sqrt(std::max(p * (1.0 - p), 0.01) * 2.0 / 128.0))
            ++differing;
    }
    EXPECT_GT(blurred, 200);
    EXPECT_LE(differing, 2) << "of " << a.rgb.size() / 3 << " pixels";
}

TEST(MotionBlur, TopLevelBoundsHoldEveryShapeThroughTheShutter) {
    // Rotating, scaling and translating cubes: at sampled shutter times, every corner of each
    // (composed as the parser composes a frame) lies in the box of its top-level leaf.
    std::string text = Materials() + CameraText({"0 0 30", "0 0 30"});
    for (int i = 0; i < 30; ++i) {
        const std::string a = std::to_string(i % 6 - 3) + " " + std::to_string(i / 6 - 2) + " 0";
        const std::string b = std::to_string(i % 5 - 2) + " " + std::to_string(i / 5 - 3) + " " +
                              std::to_string(i % 3);
        text += ObjectText(i, "cube", 1, {a, b}, {"0 10 20", std::to_string(30 * i) + " 90 -45"},
                           {"1 0.5 2", "0.3 " + std::to_string(1 + i % 4) + " 1"});
    }
    const Scene scene = ParseSceneText(text, "test.txt", ".");
    const GpuSceneData data = BuildGpuScene(scene, 0, MotionBlur::On);
    ASSERT_EQ(data.shapeMotion.size(), scene.objects.size());
    ASSERT_GT(data.topNodes.size(), 1u);
    int checked = 0;
    for (const gpu::GpuBvhNode& node : data.topNodes) {
        const uint32_t offset = std::bit_cast<uint32_t>(node.lo.w),
                       count = std::bit_cast<uint32_t>(node.hi.w);
        for (uint32_t slot = offset; slot < offset + count; ++slot) {
            const Object& obj = scene.objects[data.topShapes[slot]];
            const ObjectFrame &f0 = obj.FrameAt(0), &f1 = obj.FrameAt(1);
            for (int k = 0; k <= 16; ++k) {
                const float t = float(k) / 16.0f;
                ObjectFrame f;
                f.translate = glm::mix(f0.translate, f1.translate, t);
                f.rotateDeg = glm::mix(f0.rotateDeg, f1.rotateDeg, t);
                f.scale = glm::mix(f0.scale, f1.scale, t);
                const glm::dmat4 m = ObjectToWorldExact(f, data.origin);
                for (int c = 0; c < 8; ++c) {
                    const glm::dvec3 corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5,
                                            c & 4 ? 0.5 : -0.5);
                    const glm::vec3 p(m * glm::dvec4(corner, 1.0));
                    EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, glm::vec3(node.lo))) &&
                                glm::all(glm::lessThanEqual(p, glm::vec3(node.hi))))
                        << "shape " << data.topShapes[slot] << " at t = " << t << " corner " << c;
                    ++checked;
                }
            }
        }
    }
    EXPECT_EQ(checked, 30 * 17 * 8);
}

}  // namespace
}  // namespace aperture
