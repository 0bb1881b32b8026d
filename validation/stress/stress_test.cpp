// The numerical-stress scenes of scenes/stress/ (written by make_stress_scenes.py) on the
// default Vulkan device. Pass criteria (validation-methods.md section 5): no non-finite or
// negative samples, no light leaks, and each scaled or moved copy of the sample scene
// statistically equal to the sample itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tracer/io/exr_io.h"
#include "tracer/render/film.h"
#include "tracer/scene/obj_loader.h"
#include "tracer/scene/parser.h"
#include "validation/image_compare.h"
#include "validation/render_harness.h"

namespace aperture::validation {
namespace {

const std::string kStressDir = APERTURE_SOURCE_DIR "/scenes/stress";

std::vector<std::string> StressScenes() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(kStressDir)) {
        if (e.path().extension() == ".txt")
            names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

TEST(StressScenes, TheGeneratedSetIsComplete) {
    // A scene silently missing would shrink the parametrized tests below.
    EXPECT_EQ(StressScenes().size(), 14u);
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
                             for (char& c : n)
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return n;
                         });

// Finite and non-negative says nothing about the value. The glass, TIR, nested-glass,
// thin-slab and grazing scenes are also compared with Mitsuba 3 renders stored with their
// variance (validation/references/stress_NAME.exr, 16 runs x 128 spp at 24x24, against 512 spp
// here; by aperture_tools.references.regenerate in python/): the per-pixel Welch test and the
// image-mean z-test, and the same render scaled by 1.02 must fail (the comparison's power).
class StressReference : public ::testing::TestWithParam<std::string> {};

TEST_P(StressReference, AgreesWithItsStoredMitsubaRender) {
    const std::string name = GetParam();
    const Estimate reference =
        ReadEstimate(APERTURE_SOURCE_DIR "/validation/references/stress_" + name + ".exr");
    ASSERT_TRUE(reference.varianceOfMean);
    const RenderOutput out =
        RenderScene(LoadScene(kStressDir + "/" + name + ".txt"), 24, 512, 11, 8);
    const PixelTestResult r = PixelTest(out.estimate, reference);
    EXPECT_TRUE(r.passed) << name << ": " << Describe(r);
    EXPECT_FALSE(PixelTest(Scaled(out.estimate, 1.02), reference).passed)
        << name << ": 2% too bright passes";
}

INSTANTIATE_TEST_SUITE_P(Mitsuba, StressReference,
                         ::testing::Values("glass_ior_4", "tir_trap", "nested_glass",
                                           "thin_slab_1e-6", "grazing_camera", "glass_ior_1.0001"),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (char& c : n)
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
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
                             for (char& c : n)
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return n;
                         });

TEST(StressScenes, AWallOneMillionthThickLeaksNoLight) {
    // The light is above the wall and the camera below: every pixel must be exactly 0.
    const RenderOutput out =
        RenderScene(LoadScene(kStressDir + "/leak_thin_wall.txt"), 32, 32, 3, 8);
    double sum = 0.0;
    size_t lit = 0;
    for (float v : out.estimate.mean.rgb) {
        sum += v;
        lit += v > 0.0f;
    }
    EXPECT_EQ(lit, 0u) << "mean " << sum / double(out.estimate.mean.rgb.size());
}

TEST(StressScenes, ALightInsideAClosedBoxOfSliversLeaksNoLight) {
    // 192 slivers of aspect 1e6 close the box (make_stress_scenes.py): a ray that slips
    // between two of them, or an offset that lands inside, lights a pixel.
    const RenderOutput out =
        RenderScene(LoadScene(kStressDir + "/leak_sliver_box.txt"), 32, 32, 3, 8);
    double sum = 0.0;
    size_t lit = 0;
    for (float v : out.estimate.mean.rgb) {
        sum += v;
        lit += v > 0.0f;
    }
    EXPECT_EQ(out.stats.nonFiniteSamples, 0u);
    EXPECT_EQ(lit, 0u) << "mean " << sum / double(out.estimate.mean.rgb.size());
    // The control: without the box the camera does see the light's effect.
    Scene open = LoadScene(kStressDir + "/leak_sliver_box.txt");
    std::erase_if(open.objects, [](const Object& o) { return o.type == ShapeType::Mesh; });
    ASSERT_EQ(open.objects.size(), 2u);
    const RenderOutput control = RenderScene(open, 16, 4, 3, 8);
    size_t litOpen = 0;
    for (float v : control.estimate.mean.rgb)
        litOpen += v > 0.0f;
    EXPECT_GT(litOpen, control.estimate.mean.rgb.size() / 2);
}

// The counts make_stress_scenes.py writes into sliver_box_degenerate.obj's first line.
constexpr size_t kZeroAreaTriangles = 72;   // repeated vertices, collinear grid points
constexpr size_t kCollinearInDecimal = 24;  // off the line in float by ~1e-8: kept

TEST(SliverMeshes, TheLoaderDropsTheZeroAreaTrianglesAndKeepsTheRest) {
    std::vector<std::string> cleanWarnings, warnings;
    const TriangleMesh clean = LoadObj(kStressDir + "/meshes/sliver_box.obj", &cleanWarnings);
    const TriangleMesh mixed = LoadObj(kStressDir + "/meshes/sliver_box_degenerate.obj", &warnings);
    EXPECT_TRUE(cleanWarnings.empty());
    EXPECT_EQ(clean.triangles.size(), 576u);  // every sliver kept: dropping one opens a hole
    EXPECT_EQ(mixed.triangles.size(), clean.triangles.size() + kCollinearInDecimal);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find(std::to_string(kZeroAreaTriangles) + " degenerate triangles"),
              std::string::npos)
        << warnings[0];
}

TEST(SliverMeshes, DegenerateTrianglesMixedInRenderTheSameImage) {
    // Both boxes (white glossy and glass) with and without the degenerate triangles, other
    // seeds: equal in distribution, per pixel and in the image mean.
    const RenderOutput clean = RenderScene(LoadScene(kStressDir + "/sliver_box.txt"), 32, 64, 1, 8);
    const RenderOutput mixed =
        RenderScene(LoadScene(kStressDir + "/sliver_box_degenerate.txt"), 32, 64, 2, 8);
    EXPECT_EQ(mixed.stats.nonFiniteSamples, 0u);
    const PixelTestResult r = PixelTest(clean.estimate, mixed.estimate);
    EXPECT_TRUE(r.passed) << Describe(r);
}

}  // namespace
}  // namespace aperture::validation
