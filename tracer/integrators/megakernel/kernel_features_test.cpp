// Scene-driven specialization: the features found in a scene, and a specialized pipeline that
// renders the same image as the generic one (the removed code was never reached).
#include "tracer/render/kernel_features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tracer/integrators/megakernel/path_tracer.h"
#include "tracer/render/test_scenes.h"
#include "tracer/scene/parser.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

KernelFeatures Features(const std::string& materials) {
    const std::string text = materials + CameraBlock(8, 45.0f, "0 0 5", "0 0 -1") +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "1 1 1");
    return FeaturesOf(BuildGpuScene(ParseSceneText(text, "test.txt", "."), 0));
}

TEST(KernelFeatures, DiffuseOnlyNeedsNothing) {
    const KernelFeatures f = Features(MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0));
    EXPECT_FALSE(f.mirror);
    EXPECT_FALSE(f.dielectric);
    EXPECT_FALSE(f.phong);
    EXPECT_FALSE(f.medium);
    EXPECT_EQ(f.Name(), "lens");  // the lens depends on the camera, decided at render time
}

TEST(KernelFeatures, EachMaterialKindTurnsOnItsCode) {
    EXPECT_TRUE(Features(MaterialBlock(0, "0 0 0", 1, 0, 0, 0)).mirror);
    EXPECT_TRUE(Features(MaterialBlock(0, "0 0 0", 0, 1, 1.5f, 0)).dielectric);
    EXPECT_FALSE(Features(MaterialBlock(0, "0 0 0", 0, 1, 1.5f, 0)).medium);
    EXPECT_TRUE(Features(MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0, 20.0f)).phong);
}

TEST(KernelFeatures, UnusedMaterialsDoNotCount) {
    // Material 1 is glass, but the only object is made of material 0.
    const KernelFeatures f = Features(MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0) +
                                      MaterialBlock(1, "0 0 0", 0, 1, 1.5f, 0));
    EXPECT_FALSE(f.dielectric);
}

// The sample scene defines a glass with an absorbing medium (material 5) that no object uses.
TEST(KernelFeatures, SampleSceneIsDiffuseOnly) {
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    const KernelFeatures f = FeaturesOf(BuildGpuScene(scene, 0));
    EXPECT_FALSE(f.mirror);
    EXPECT_FALSE(f.dielectric);
    EXPECT_FALSE(f.phong);
    EXPECT_FALSE(f.medium);
}

// The specialized pipeline drops the code of every unused feature; what is left computes the
// same estimator from the same random numbers, so the films agree to rounding.
class SpecializedVsGeneric : public ::testing::TestWithParam<const char*> {};

TEST_P(SpecializedVsGeneric, RendersTheSameFilm) {
    const Scene scene = LoadScene(std::string(APERTURE_SOURCE_DIR "/scenes/") + GetParam());
    PathTracer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    const int res = 24;
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, res, res);
    RenderSettings s{
        .width = res, .height = res, .spp = 8, .seed = 3, .kernel = KernelChoice::Specialized};
    const KernelVariant variant = tracer.VariantFor(s, camera);
    EXPECT_NE(variant.features, KernelFeatures::All()) << variant.Name();
    const FilmSums specialized = tracer.Render(s, camera, {}, nullptr, nullptr);
    s.kernel = KernelChoice::Generic;
    EXPECT_EQ(tracer.VariantFor(s, camera).features, KernelFeatures::All());
    const FilmSums generic = tracer.Render(s, camera, {}, nullptr, nullptr);
    ASSERT_EQ(specialized.sum.size(), generic.sum.size());
    double total = 0.0;
    for (size_t i = 0; i < generic.sum.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            const double a = specialized.sum[i][c], b = generic.sum[i][c];
            EXPECT_NEAR(a, b, 1e-4 * std::max(1.0, std::abs(b)))
                << "pixel " << i << " channel " << c;
        }
        total += generic.sum[i].r;
    }
    EXPECT_GT(total, 0.0);
}

// Diffuse only (none), and glass in glass with an absorbing medium (glass+medium).
INSTANTIATE_TEST_SUITE_P(Scenes, SpecializedVsGeneric,
                         ::testing::Values("sampleScene.txt", "stress/nested_glass.txt"));

}  // namespace
}  // namespace aperture
