// The tracer's emitter sampling (lib/emitters.glsl) through shaders/tests/emitter_eval.comp:
// what SampleEmitter draws must follow the density EmitterAreaPdf reports (the megakernel
// divides NEE by one and weighs MIS with the other), on non-uniformly scaled, rotated
// spheres and cubes, by area and as solid angle from inside; the emitter choice must follow
// the host's power-proportional table.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tracer/model/gpu_scene.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"
#include "validation/chi2.h"
#include "validation/emitter_test_util.h"
#include "validation/glsl_harness.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

using namespace emitter_testing;
using aperture::testing::CameraBlock;
using aperture::testing::MaterialBlock;
using aperture::testing::ObjectBlock;

const double kAlpha = Alpha();

TEST(GlslEmitters, EllipsoidAreaSamplingMatchesEmitterAreaPdf) {
    const GpuSceneData scene = BuildScene(OneShape(kEllipsoid));
    const Affine a = ShapeTransform(scene.shapes[0]);
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const EmitterSamples s = Sample(scene, count, glm::vec3(0.0f));  // a sphere: any point
    // Bin the canonical unit normal of each sample: a uniform sphere sample maps to it.
    Chi2Grid grid = Chi2Grid::Spherical(101, 51);
    double worst = 0.0;
    for (uint32_t i = 0; i < count; ++i) {
        const glm::dvec3 n = glm::normalize(a.inverse * (glm::dvec3(s.raw[2 * i]) - a.offset));
        grid.AddDirection(n);
        // NEE's density at its own sample against the true one, 1 / (pi J).
        const double truth = 1.0 / (kPi * Jacobian(a, n));
        worst = std::max(worst, std::abs(s.raw[2 * i].w - truth) / truth);
    }
    EXPECT_LT(worst, 1e-4) << "sampled pdfArea differs from 1 / (pi |det M| |M^-T n|)";
    // Expected density over canonical normals: EmitterAreaPdf at the node's surface point
    // (found by a ray from the centre, as a BSDF ray would hit it) times dA_world / dOmega.
    std::vector<glm::vec4> dirs;
    for (const glm::dvec2& p : grid.Nodes())
        dirs.push_back(glm::vec4(glm::vec3(a.linear * FromSpherical(p)), 0.0f));
    const std::vector<glm::vec4> h = Hits(scene, glm::vec3(a.offset), dirs);
    std::vector<double> density;
    for (size_t k = 0; k < dirs.size(); ++k) {
        ASSERT_EQ(h[2 * k].w, 0.0f) << "ray from the centre missed the emitter";
        density.push_back(h[2 * k + 1].x * h[2 * k].x *
                          Jacobian(a, FromSpherical(grid.Nodes()[k])) * 0.25);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("ellipsoid by area: %s\n", r.Describe().c_str());
}

TEST(GlslEmitters, BoxAreaSamplingMatchesEmitterAreaPdf) {
    const Affine a = ShapeTransform(BuildScene(OneShape("cube")).shapes[0]);
    ExpectBoxArea(glm::vec3(a.offset), "inside");
}

// From outside only the faces the point sees are sampled (here three of the six).
TEST(GlslEmitters, BoxAreaSamplingFromOutsideKeepsToTheVisibleFaces) {
    const GpuSceneData scene = BuildScene(OneShape("cube"));
    ExpectBoxArea(glm::vec3(glm::dvec3(4.0, 1.0, 5.0) - scene.origin), "outside");
}

TEST(GlslEmitters, EllipsoidSolidAngleFromInsideMatchesMisDensity) {
    ExpectSolidAngle("sphere", {0.9f, -0.3f, 2.1f}, true);
}

TEST(GlslEmitters, BoxSolidAngleFromInsideMatchesMisDensity) {
    ExpectSolidAngle("cube", {0.6f, -0.2f, 2.0f}, true);
}

TEST(GlslEmitters, VisibleSolidAngleDensityIntegratesToTheVisibleFraction) {
    // From outside, NEE draws points on a sphere's far side too (their shadow rays are
    // blocked), on a box only on the faces the point sees. The MIS density over directions
    // must integrate to the fraction of front-facing samples (1 for the box).
    for (const std::string type : {"sphere", "cube"}) {
        const GpuSceneData scene = BuildScene(OneShape(type));
        const glm::vec3 x(4.0f, 1.0f, 5.0f);
        const uint32_t count = 1u << 20;
        const EmitterSamples s = Sample(scene, count, x);
        double visible = 0.0;
        for (uint32_t i = 0; i < count; ++i) {
            if (glm::dot(glm::vec3(s.raw[2 * i + 1]), x - glm::vec3(s.raw[2 * i])) > 0.0f)
                visible += 1.0;
        }
        visible /= count;
        // Uniform directions from x (stratified in (phi, cos theta)).
        const Integral i =
            MisDensityIntegral(scene, x, StratifiedDirections(1024, 1024, 3), 4.0 * kPi);
        const double integral = i.value;
        const double se =
            std::sqrt(i.standardError * i.standardError + visible * (1 - visible) / count);
        EXPECT_NEAR(integral, visible, 4.0 * se + 1e-4) << type;
        std::printf(
            "%s from outside: visible fraction %.5f, integral of MIS density %.5f (se %.1e)\n",
            type.c_str(), visible, integral, se);
    }
}

TEST(GlslEmitters, SelectionFollowsPowerTable) {
    // Three emitters of different size and radiance; the host table is area * luminance.
    const GpuSceneData scene = BuildScene(ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "1 1 1") +
                                          ObjectBlock(1, "cube", 1, "5 0 0", "10 20 30", "2 1 3") +
                                          ObjectBlock(2, "sphere", 1, "-5 0 0", "0 0 0", "3 3 3"));
    ASSERT_EQ(scene.emitters.size(), 3u);
    const double lum0 = 2.0, lum1 = 7.0 * (0.2126 + 0.7152 * 0.5 + 0.0722 * 0.5);
    const double power[3] = {kPi * lum0, 22.0 * lum1, 9.0 * kPi * lum1};
    const double total = power[0] + power[1] + power[2];
    for (int e = 0; e < 3; ++e)
        EXPECT_NEAR(scene.emitters[e].faceCdf1.w, power[e] / total, 2e-5) << e;
    const uint32_t count = 1u << 20;
    const EmitterSamples s = Sample(scene, count, glm::vec3(0.0f));
    std::vector<double> observed(3, 0.0), expected(3);
    for (uint32_t i = 0; i < count; ++i)
        observed[size_t(s.raw[2 * i + 1].w)] += 1.0;
    for (int e = 0; e < 3; ++e)
        expected[e] = count * scene.emitters[e].faceCdf1.w;
    const ChiSquareResult r = PearsonChiSquare(observed, expected);
    EXPECT_GE(r.pValue, kAlpha) << "chi2 " << r.statistic;
    std::printf("emitter selection: chi2 %.2f dof %d p %.4g\n", r.statistic, r.dof, r.pValue);
}

}  // namespace
}  // namespace aperture::validation
