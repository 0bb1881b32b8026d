// Chi-square tests of the tracer's warps (lib/sampling.glsl) and of its random stream
// (lib/rng.glsl), run on the default Vulkan device through shaders/tests/sampling_eval.comp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "validation/chi2.h"
#include "validation/glsl_harness.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

constexpr double kPi = std::numbers::pi;
// Every chi-square test in this file shares one family-wise level.
constexpr int kChi2Tests = 8;
const double kAlpha = SidakAlpha(0.01, kChi2Tests);

uint32_t SampleCount() {
    return TierValue(1u << 20, 1u << 22);
}

std::vector<glm::vec4> Warp(uint32_t mode, uint32_t count, float param = 0.0f) {
    static GlslHarness harness(TestKernel::Sampling);
    KernelCall call;
    call.mode = mode;
    call.count = count;
    call.seed = 12345;
    call.params[0] = glm::vec4(param, 0, 0, 0);
    return harness.Run(call);
}

template <typename Pdf>
Chi2Report SphericalTest(const std::vector<glm::vec4>& samples, Pdf pdf) {
    Chi2Grid grid = Chi2Grid::Spherical();
    for (const glm::vec4& s : samples)
        grid.AddDirection(glm::dvec3(s));
    std::vector<double> density;
    for (const glm::dvec2& p : grid.Nodes())
        density.push_back(pdf(FromSpherical(p)));
    return grid.Test(density, double(samples.size()));
}

TEST(GlslWarps, CosineHemisphereChiSquare) {
    const Chi2Report r = SphericalTest(Warp(gpu::kModeCosineHemisphere, SampleCount()),
                                       [](glm::dvec3 w) { return w.z > 0 ? w.z / kPi : 0.0; });
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("cosine hemisphere: %s\n", r.Describe().c_str());
}

TEST(GlslWarps, UniformSphereChiSquare) {
    const Chi2Report r = SphericalTest(Warp(gpu::kModeUniformSphere, SampleCount()),
                                       [](glm::dvec3) { return 0.25 / kPi; });
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("uniform sphere: %s\n", r.Describe().c_str());
}

class GlslPhongLobe : public ::testing::TestWithParam<float> {};

TEST_P(GlslPhongLobe, ChiSquare) {
    const double n = GetParam();
    const Chi2Report r = SphericalTest(
        Warp(gpu::kModePhongLobe, SampleCount(), float(n)),
        [n](glm::dvec3 w) { return w.z > 0 ? (n + 1.0) / (2.0 * kPi) * std::pow(w.z, n) : 0.0; });
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("Phong lobe n=%g: %s\n", n, r.Describe().c_str());
}
INSTANTIATE_TEST_SUITE_P(Exponents, GlslPhongLobe, ::testing::Values(1.0f, 8.0f, 64.0f));

TEST(GlslWarps, ConcentricDiskChiSquare) {
    // Binned over (r^2, phi), where the uniform disk density is flat: 1/pi per area and
    // dA = 1/2 d(r^2) dphi give 1/(2 pi), and no cell straddles the rim.
    const std::vector<glm::vec4> s = Warp(gpu::kModeConcentricDisk, SampleCount());
    Chi2Grid grid({0.0, -kPi}, {1.0, kPi}, 40, 101);
    for (const glm::vec4& p : s)
        grid.Add({double(p.x) * p.x + double(p.y) * p.y, std::atan2(double(p.y), double(p.x))});
    const std::vector<double> density(grid.Nodes().size(), 0.5 / kPi);
    const Chi2Report r = grid.Test(density, double(s.size()));
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("concentric disk: %s\n", r.Describe().c_str());
}

TEST(GlslWarps, FrameFromNormalIsOrthonormalAndRightHanded) {
    static GlslHarness harness(TestKernel::Sampling);
    std::vector<glm::vec4> normals = {{0, 0, 1, 0}, {0, 0, -1, 0}, {1, 0, 0, 0}, {0, -1, 0, 0}};
    // Near the branch point of Duff et al.'s construction (n.z close to -1) and random ones.
    normals.push_back(glm::vec4(glm::normalize(glm::vec3(1e-4f, 2e-4f, -1.0f)), 0));
    for (int i = 0; i < 200; ++i) {
        const float z = -1.0f + 2.0f * (i + 0.5f) / 200.0f, phi = 2.399963f * i;
        const float r = std::sqrt(1.0f - z * z);
        normals.push_back({r * std::cos(phi), r * std::sin(phi), z, 0});
    }
    KernelCall call;
    call.mode = gpu::kModeFrame;
    call.count = uint32_t(normals.size());
    call.outputsPerItem = 3;
    call.inputs = normals;
    const std::vector<glm::vec4> f = harness.Run(call);
    for (size_t i = 0; i < normals.size(); ++i) {
        const glm::vec3 t(f[3 * i]), b(f[3 * i + 1]), n(f[3 * i + 2]);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f) << i;
        EXPECT_NEAR(glm::length(b), 1.0f, 1e-5f) << i;
        EXPECT_NEAR(glm::dot(t, b), 0.0f, 1e-5f) << i;
        EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-5f) << i;
        EXPECT_NEAR(glm::dot(b, n), 0.0f, 1e-5f) << i;
        EXPECT_NEAR(glm::length(glm::cross(t, b) - n), 0.0f, 1e-5f) << i;  // right-handed
        EXPECT_NEAR(glm::length(n - glm::vec3(normals[i])), 0.0f, 1e-6f) << i;
    }
}

TEST(GlslWarps, PowerHeuristicValues) {
    static GlslHarness harness(TestKernel::Sampling);
    const std::vector<glm::vec4> in = {{1, 1, 0, 0},           {3, 1, 0, 0},     {1, 0, 0, 0},
                                       {1e-20f, 1e-20f, 0, 0}, {1, 3, 0, 0},     {0, 1, 0, 0},
                                       {1e-20f, 3e-20f, 0, 0}, {1e-30f, 1, 0, 0}};
    KernelCall call;
    call.mode = gpu::kModePowerHeuristic;
    call.count = uint32_t(in.size());
    call.inputs = in;
    const std::vector<glm::vec4> out = harness.Run(call);
    EXPECT_FLOAT_EQ(out[0].x, 0.5f);
    EXPECT_FLOAT_EQ(out[1].x, 0.9f);
    EXPECT_FLOAT_EQ(out[2].x, 1.0f);
    EXPECT_TRUE(std::isfinite(out[3].x)) << "tiny pdfs underflow to 0/0";
    EXPECT_FLOAT_EQ(out[3].x, 0.5f);
    EXPECT_FLOAT_EQ(out[4].x, 0.1f);  // the smaller pdf's weight
    EXPECT_FLOAT_EQ(out[5].x, 0.0f);
    // Squared, these are denormals that GPUs flush to zero; the ratio keeps the weights.
    EXPECT_FLOAT_EQ(out[6].x, 0.1f);
    EXPECT_GE(out[7].x, 0.0f);
    EXPECT_LT(out[7].x, 1e-30f);
}

// The megakernel's random stream, seeded as it seeds a path: each of the eight dimensions of
// the first two NextRand4 blocks is uniform, and u.w (the mirror/dielectric/remainder choice)
// is independent of u.x (the Fresnel and lobe choice) and of uLight.x (light selection and
// Russian roulette).
TEST(GlslRandom, DimensionsAreUniformAndPairwiseIndependent) {
    static GlslHarness harness(TestKernel::Sampling);
    KernelCall call;
    call.mode = gpu::kModeRandom;
    call.count = SampleCount();
    call.outputsPerItem = 2;
    call.seed = 99;
    call.sampleOffset = 7;
    const std::vector<glm::vec4> u = harness.Run(call);
    const int bins = 20;
    Chi2Grid uw({0, 0}, {1, 1}, bins, bins), wl({0, 0}, {1, 1}, bins, bins);
    std::vector<double> counts(8 * 100, 0.0);
    for (uint32_t i = 0; i < call.count; ++i) {
        const glm::vec4 a = u[2 * i], b = u[2 * i + 1];
        for (int d = 0; d < 8; ++d) {
            const float v = d < 4 ? a[d] : b[d - 4];
            ASSERT_TRUE(v >= 0.0f && v < 1.0f) << v;
            counts[d * 100 + std::min(99, int(v * 100))] += 1.0;
        }
        uw.Add({a.x, a.w});
        wl.Add({a.w, b.x});
    }
    for (int d = 0; d < 8; ++d) {
        const std::vector<double> obs(counts.begin() + d * 100, counts.begin() + (d + 1) * 100);
        const std::vector<double> exp(100, call.count / 100.0);
        const ChiSquareResult r = PearsonChiSquare(obs, exp);
        EXPECT_GE(r.pValue, SidakAlpha(0.01, 8)) << "dimension " << d << " chi2 " << r.statistic;
    }
    const std::vector<double> flat(uw.Nodes().size(), 1.0);
    const Chi2Report r1 = uw.Test(flat, call.count), r2 = wl.Test(flat, call.count);
    EXPECT_TRUE(r1.Passed(kAlpha)) << r1.Describe();
    EXPECT_TRUE(r2.Passed(kAlpha)) << r2.Describe();
    std::printf("(u.x, u.w): %s\n(u.w, uLight.x): %s\n", r1.Describe().c_str(),
                r2.Describe().c_str());
}

}  // namespace
}  // namespace aperture::validation
