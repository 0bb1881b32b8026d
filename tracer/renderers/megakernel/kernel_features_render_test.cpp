// Scene-driven specialization through the megakernel: a specialized pipeline renders the same
// image as the generic one (the removed code was never reached; tracer/render/
// kernel_features_test.cpp tests which features a scene turns on).
#include <gtest/gtest.h>

#include <cmath>

#include "tracer/kernels/kernel_features.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

// The specialized pipeline drops the code of every unused feature; what is left computes the
// same estimator from the same random numbers, so the films agree to rounding.
class SpecializedVsGeneric : public ::testing::TestWithParam<const char*> {};

TEST_P(SpecializedVsGeneric, RendersTheSameFilm) {
    const Scene scene = LoadScene(std::string(APERTURE_SOURCE_DIR "/scenes/") + GetParam());
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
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
