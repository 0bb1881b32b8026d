// The numerical-stress scenes of scenes/stress/ (written by make_stress_scenes.py) on the
// default Vulkan device. Pass criteria (validation-methods.md section 5): no non-finite or
// negative samples, no light leaks, and each scaled or moved copy of the sample scene
// statistically equal to the sample itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tracer/render/film.h"
#include "tracer/scene/parser.h"
#include "validation/image_compare.h"
#include "validation/render_harness.h"

namespace aperture::validation {
namespace {

const std::string kStressDir = APERTURE_SOURCE_DIR "/scenes/stress";

std::vector<std::string> StressScenes() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(kStressDir)) {
        if (e.path().extension() == ".txt") names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

TEST(StressScenes, TheGeneratedSetIsComplete) {
    // A scene silently missing would shrink the parametrized tests below.
    EXPECT_EQ(StressScenes().size(), 11u);
}

class StressScene : public ::testing::TestWithParam<std::string> {};

TEST_P(StressScene, RendersOnlyFiniteNonNegativeValues) {
    const Scene scene = LoadScene(kStressDir + "/" + GetParam());
    const RenderOutput out = RenderScene(scene, 24, 8, 5, 8);
    EXPECT_EQ(out.stats.nonFiniteSamples, 0u);
    for (float v : out.estimate.mean.rgb) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, 0.0f);
    }
}

INSTANTIATE_TEST_SUITE_P(All, StressScene, ::testing::ValuesIn(StressScenes()),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return n;
                         });

class ScaledSample : public ::testing::TestWithParam<std::string> {};

TEST_P(ScaledSample, MatchesTheSampleScene) {
    // The same image in expectation: the camera scales and moves with the scene.
    static const RenderOutput reference =
        RenderScene(LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt"), 32, 64, 1, 8);
    const RenderOutput scaled = RenderScene(LoadScene(kStressDir + "/" + GetParam()), 32, 64, 2, 8);
    const PixelTestResult r = PixelTest(reference.estimate, scaled.estimate);
    EXPECT_TRUE(r.passed) << GetParam() << ": " << Describe(r);
}

INSTANTIATE_TEST_SUITE_P(Sample, ScaledSample,
                         ::testing::Values("sample_scale_1e-3.txt", "sample_scale_1e3.txt",
                                           "sample_scale_1e4.txt", "sample_moved_1e5.txt"),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return n;
                         });

TEST(StressScenes, AWallOneMillionthThickLeaksNoLight) {
    // The light is above the wall and the camera below: every pixel must be exactly 0.
    const RenderOutput out = RenderScene(LoadScene(kStressDir + "/leak_thin_wall.txt"), 32, 32, 3, 8);
    double sum = 0.0;
    size_t lit = 0;
    for (float v : out.estimate.mean.rgb) {
        sum += v;
        lit += v > 0.0f;
    }
    EXPECT_EQ(lit, 0u) << "mean " << sum / double(out.estimate.mean.rgb.size());
}

}  // namespace
}  // namespace aperture::validation
