// The megakernel baked (tracer/kernels/baked_kernel.h; which scenes qualify and the constants
// are tested there): the cache, and that the kernel with the scene compiled in renders what
// the data-driven kernel renders.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "shaders/megakernel_glsl_sources.h"
#include "tracer/kernels/baked_kernel.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/render_test_util.h"
#include "tracer/testing/test_scenes.h"
#include "tracer/util/test_folder.h"

namespace aperture {
namespace {

GpuSceneData SampleScene() {
    return BuildGpuScene(LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt"), 0);
}

TEST(BakedKernel, SecondRequestComesFromTheCache) {
    const std::filesystem::path dir = testing::FreshTestFolder("aperture-bake-test-");
    setenv("APERTURE_CACHE_DIR", dir.c_str(), 1);
    GpuSceneData scene = SampleScene();
    scene.materials[0].diffuse.r =
        0.123f;  // a scene no other test bakes, so the first compile is real
    double first = -1.0, second = -1.0;
    const std::vector<uint32_t> a =
        BakedKernel(scene, shaders::kMegakernelGlslSources, "path_trace.comp", &first);
    const std::vector<uint32_t> b =
        BakedKernel(scene, shaders::kMegakernelGlslSources, "path_trace.comp", &second);
    EXPECT_GT(first, 0.0);
    EXPECT_EQ(second, 0.0);
    EXPECT_EQ(a, b);
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a[0], 0x07230203u);  // SPIR-V magic
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "kernels"),
                            std::filesystem::directory_iterator{}),
              1);
    unsetenv("APERTURE_CACHE_DIR");
    std::filesystem::remove_all(dir);
}

// Same estimator, same random numbers: the baked pipeline's film equals the specialized one's
// to rounding (the compiler folds the constants, so the last bits may differ).
TEST(BakedKernel, RendersWhatTheDataDrivenKernelRenders) {
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    const int res = 24;
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, res, res);
    RenderSettings s{
        .width = res, .height = res, .spp = 8, .seed = 5, .kernel = KernelChoice::Baked};
    EXPECT_EQ(tracer.VariantFor(s, camera).Name(), "baked none");
    const FilmSums baked = tracer.Render(s, camera, {}, nullptr, nullptr);
    s.kernel = KernelChoice::Specialized;
    const FilmSums data = tracer.Render(s, camera, {}, nullptr, nullptr);
    ASSERT_EQ(baked.sum.size(), data.sum.size());
    size_t differing = 0;
    for (size_t i = 0; i < data.sum.size(); ++i) {
        EXPECT_EQ(baked.sum[i].a, data.sum[i].a) << "pixel " << i;
        for (int c = 0; c < 3; ++c) {
            const double a = baked.sum[i][c], b = data.sum[i][c];
            // A path may turn differently after a rounding difference at a grazing hit, so a
            // few pixels may differ by a whole sample; the image as a whole may not.
            if (std::abs(a - b) > 1e-4 * std::max(1.0, std::abs(b)))
                ++differing;
        }
    }
    EXPECT_LE(differing, data.sum.size() * 3 / 100) << "of " << data.sum.size() * 3;
}

// Walls asked along their thin axis first (BakeChoices::slabAxisFirst, on GPUs) render the same
// bits as without: SlabAxisMayMeet says no only where the slab test would miss, by the same
// products. (Record selects against loads may differ in the last bits on a GPU, whose
// compiler folds the selected constants into its arithmetic.)
TEST(BakedKernel, WallsAskedAlongTheirThinAxisFirstRenderTheSameBits) {
    for (const char* file : {"/scenes/sampleScene.txt", "/bench/scenes/ceiling_cornell.txt"}) {
        const Scene scene = LoadScene(std::string(APERTURE_SOURCE_DIR) + file);
        const RenderSettings s{.width = 32, .height = 32, .spp = 8, .seed = 3};
        EXPECT_EQ(testing::PixelsThatSlabAxisFirstChanges<MegakernelRenderer>(scene, s), 0u)
            << file;
    }
}

TEST(BakedKernel, AskingToBakeAMeshSceneIsAnError) {
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/meshes/meshScene.txt");
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    RenderSettings s{.width = 8, .height = 8, .spp = 1, .kernel = KernelChoice::Baked};
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, 8, 8);
    EXPECT_THROW(tracer.VariantFor(s, camera), std::runtime_error);
    s.kernel = KernelChoice::Auto;
    EXPECT_EQ(tracer.VariantFor(s, camera).kind, KernelChoice::Specialized);
}

// GLSL has no literal for an infinity or a NaN: a light whose RGB x EMITTANCE overflows the float
// range (the emitter table holds an infinite luminance) still bakes, and the baked kernel counts
// the same non-finite samples as the data-driven one.
TEST(BakedKernel, BakesAnEmissionPastTheFloatRange) {
    const Scene scene =
        ParseSceneText(testing::MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0) +
                           testing::MaterialBlock(1, "4 4 4", 0, 0, 0, 3e38f) +
                           testing::CameraBlock(8, 40.0f, "0 0 3", "0 0 -1") +
                           testing::ObjectBlock(0, "cube", 0, "0 -1 0", "0 0 0", "6 0.2 6") +
                           testing::ObjectBlock(1, "sphere", 1, "0 1 -1", "0 0 0", "1 1 1"),
                       "overflowing_light.txt", ".");
    const GpuSceneData data = BuildGpuScene(scene, 0);
    ASSERT_TRUE(std::isinf(data.emitters.at(0).selectCdf.y));  // the luminance: a constant
    MegakernelRenderer tracer(vk::DefaultContext(), data);
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, 8, 8);
    RenderSettings s{.width = 8, .height = 8, .spp = 4, .seed = 2, .kernel = KernelChoice::Baked};
    RenderStats baked, generic;
    tracer.Render(s, camera, {}, nullptr, &baked);
    s.kernel = KernelChoice::Generic;
    tracer.Render(s, camera, {}, nullptr, &generic);
    EXPECT_GT(baked.nonFiniteSamples, 0u);
    EXPECT_EQ(baked.nonFiniteSamples, generic.nonFiniteSamples);
}

}  // namespace
}  // namespace aperture
