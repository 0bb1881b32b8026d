// The per-pixel Welch test on synthetic estimates whose truth is known, and the
// aperture-compare command line on EXR files.
#include "validation/image_compare.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "tracer/io/exr_io.h"
#include "tracer/util/test_folder.h"

namespace aperture::validation {
namespace {

namespace fs = std::filesystem;

// A noisy estimate of `truth` (constant per channel) with the stated variance of the mean;
// `claimedVarianceScale` scales the variance the estimate reports.
Estimate Noisy(int size, float truth, double variance, uint64_t seed,
               double claimedVarianceScale = 1.0, double bias = 0.0) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, std::sqrt(variance));
    Estimate e;
    e.mean = MakeImageRGB(size, size);
    e.varianceOfMean = MakeImageRGB(size, size);
    e.samplesPerPixel = 256;
    for (size_t i = 0; i < e.mean.rgb.size(); ++i) {
        e.mean.rgb[i] = float(truth + bias + g(rng));
        e.varianceOfMean->rgb[i] = float(variance * claimedVarianceScale);
    }
    return e;
}

Estimate Exact(int size, float value) {
    Estimate e;
    e.mean = MakeImageRGB(size, size);
    for (float& v : e.mean.rgb)
        v = value;
    return e;
}

TEST(PixelTest, ExactAgainstItselfPasses) {
    const PixelTestResult r = PixelTest(Exact(8, 0.7f), Exact(8, 0.7f));
    EXPECT_TRUE(r.passed);
    EXPECT_EQ(r.passing, r.tested);
}

TEST(PixelTest, ConsistentNoisePassesAndSidakIsApplied) {
    const PixelTestResult r = PixelTest(Noisy(64, 1.0f, 1e-4, 1), Exact(64, 1.0f));
    EXPECT_TRUE(r.passed) << Describe(r);
    EXPECT_GE(r.passingFraction, 0.9975);
    EXPECT_NEAR(r.sidakAlpha, 1.0 - std::pow(0.99, 1.0 / (64 * 64 * 3)), 1e-12);
    // Two noisy estimates of the same truth (Welch, both variances).
    EXPECT_TRUE(PixelTest(Noisy(64, 1.0f, 1e-4, 2), Noisy(64, 1.0f, 4e-4, 3)).passed);
}

TEST(PixelTest, UnderstatedVarianceFailsPerPixel) {
    const PixelTestResult r = PixelTest(Noisy(64, 1.0f, 1e-4, 4, 0.05), Exact(64, 1.0f));
    EXPECT_FALSE(r.passed);
    EXPECT_LT(r.passingFraction, 0.9975);
}

TEST(PixelTest, SmallUniformBiasFailsOnlyThroughTheImageMean) {
    // 0.3 sigma per pixel is invisible to a Sidak-corrected per-pixel test, but the image mean
    // over 4096 pixels moves by 19 standard errors.
    const PixelTestResult r = PixelTest(Noisy(64, 1.0f, 1e-4, 5, 1.0, 0.003), Exact(64, 1.0f));
    EXPECT_GE(r.passingFraction, 0.9975);
    EXPECT_GT(std::abs(r.meanZ[0]), 4.0);
    EXPECT_FALSE(r.passed);
}

TEST(PixelTest, FewSamplesUseStudentTails) {
    Estimate a = Exact(1, 1.0f), b = Exact(1, 1.1f);
    a.varianceOfMean = MakeImageRGB(1, 1);
    for (float& v : a.varianceOfMean->rgb)
        v = 0.0009f;  // sigma 0.03: t = 3.33
    a.samplesPerPixel = 4;
    const double pFew = PixelTest(a, b).pValues.rgb[0];
    a.samplesPerPixel = 0;  // unknown: normal tails
    const double pNormal = PixelTest(a, b).pValues.rgb[0];
    EXPECT_GT(pFew, 10.0 * pNormal);  // t(3) has far heavier tails
}

TEST(PixelTest, WritesMapsOnRequest) {
    const fs::path folder = testing::FreshTestFolder("aperture_compare_");
    const fs::path dir = folder / "maps";  // not there yet: the writer makes it
    const Estimate a = Noisy(16, 1.0f, 1e-4, 6, 0.01), b = Exact(16, 1.0f);
    const PixelTestResult r = PixelTest(a, b);
    WriteComparisonImages(dir.string(), "case", a, b, r);
    for (const char* f :
         {"case_pvalue.exr", "case_error.png", "case_fail.png", "case_a.exr", "case_b.exr"})
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    const ExrImage p = ReadExr((dir / "case_pvalue.exr").string());
    EXPECT_NEAR(p.radiance.rgb[5], r.pValues.rgb[5], 1e-7);
    fs::remove_all(folder);
}

int RunCompare(const std::string& args) {
    const int status = std::system(
        (std::string(APERTURE_COMPARE_BINARY) + " " + args + " > /dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CompareTool, ExitStatusFollowsTheTest) {
    const fs::path dir = testing::FreshTestFolder("aperture_compare_");
    const Estimate a = Noisy(16, 0.5f, 1e-4, 7), b = Noisy(16, 0.5f, 1e-4, 8);
    const Estimate biased = Noisy(16, 0.6f, 1e-4, 9);
    WriteExr((dir / "a.exr").string(), a.mean, &*a.varianceOfMean, {{"aperture:spp", "256"}});
    WriteExr((dir / "b.exr").string(), b.mean, &*b.varianceOfMean, {{"aperture:spp", "256"}});
    WriteExr((dir / "c.exr").string(), biased.mean, &*biased.varianceOfMean, {});
    EXPECT_EQ(RunCompare((dir / "a.exr").string() + " " + (dir / "b.exr").string()), 0);
    const fs::path out = dir / "maps";
    EXPECT_EQ(RunCompare((dir / "a.exr").string() + " " + (dir / "c.exr").string() +
                         " --alpha 0.01 --out-dir " + out.string()),
              1);
    EXPECT_TRUE(fs::exists(out / "a_vs_c_error.png"));
    EXPECT_TRUE(fs::exists(out / "a_vs_c_pvalue.exr"));
    // Without a variance layer: n/a (3) with the reason, unless the file says it is exact;
    // then the test runs again and fails or passes on the merits.
    const Estimate exact = Exact(16, 0.5f);
    WriteExr((dir / "sobol.exr").string(), b.mean, nullptr,
             {{"aperture:spp", "256"},
              {"aperture:sampler", "sobol"},
              {"aperture:variance", "omitted: under the sobol sampler ..."}});
    WriteExr((dir / "pov.exr").string(), exact.mean, nullptr, {});
    WriteExr((dir / "exact.exr").string(), exact.mean, nullptr, {{"reference:exact", "1"}});
    const std::string a_ = (dir / "a.exr").string() + " ";
    EXPECT_EQ(RunCompare(a_ + (dir / "sobol.exr").string()), 3);
    EXPECT_EQ(RunCompare(a_ + (dir / "pov.exr").string()), 3);
    EXPECT_EQ(RunCompare(a_ + (dir / "exact.exr").string()), 0);
    EXPECT_EQ(RunCompare(a_ + (dir / "pov.exr").string() + " --assume-exact"), 0);
    EXPECT_EQ(RunCompare((dir / "c.exr").string() + " " + (dir / "exact.exr").string() +
                         " --out-dir " + out.string()),
              1);
    EXPECT_EQ(RunCompare((dir / "a.exr").string() + " " + (dir / "missing.exr").string()), 2);
    EXPECT_EQ(RunCompare((dir / "a.exr").string()), 2);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace aperture::validation
