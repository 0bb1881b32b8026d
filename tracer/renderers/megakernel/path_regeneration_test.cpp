// Path regeneration (`--regenerate`, RegenerateChoice in kernel_features.h): a lane whose path
// ends starts its pixel's next sample in the same loop. Every sample still draws the random
// numbers of its own (pixel, sample index, seed) and reaches the film in index order, so with
// regeneration on and off the same seed must give the same bits, and the same counters: for
// every material, a medium that scatters, the direct integrator, motion blur and the NaN guard.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/render_test_util.h"
#include "tracer/testing/test_scenes.h"
#include "tracer/vk/context.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;
using testing::RenderAndReadBack;

// The render and the pipeline variant it ran.
struct Result : testing::RenderResult {
    KernelVariant variant;
};

// `edit` changes the GPU scene before the render (a test's NaN, for one).
Result RenderWith(const Scene& scene, RegenerateChoice regenerate, KernelChoice kernel,
                  uint32_t integrator = gpu::kIntegratorPath, MotionBlur motion = MotionBlur::Off,
                  const std::function<void(GpuSceneData&)>& edit = {}) {
    GpuSceneData data = BuildGpuScene(scene, 0, motion);
    if (edit)
        edit(data);
    MegakernelRenderer tracer(vk::DefaultContext(), data);
    // A tiny batch target makes the batches 1, 2, 4, ... spp: regeneration spans several
    // samples per lane only within a batch, so both the first and the later batches are covered.
    const RenderSettings s{.width = 16,
                           .height = 16,
                           .spp = 11,
                           .seed = 3,
                           .maxDepth = 12,
                           .integrator = integrator,
                           .targetBatchSeconds = 1e9,
                           .kernel = kernel,
                           .regenerate = regenerate};
    const KernelVariant variant = tracer.VariantFor(s, ComputeCameraBasis(scene.camera, 0, 16, 16));
    return Result{RenderAndReadBack(tracer, scene, s), variant};
}

bool Bitwise(const FilmSums& a, const FilmSums& b) {
    return a.sum.size() == b.sum.size() && a.spp == b.spp &&
           std::memcmp(a.sum.data(), b.sum.data(), a.sum.size() * sizeof(glm::vec4)) == 0 &&
           std::memcmp(a.sumSq.data(), b.sumSq.data(), a.sumSq.size() * sizeof(glm::vec4)) == 0;
}

// Every material kind the megakernel has: diffuse floor, Phong, mirror, and glass around a
// scattering, absorbing medium, under a box light.
Scene EveryMaterial() {
    const std::string medium =
        "MATERIAL 4\nRGB 0.9 0.9 0.9\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 1\nREFRIOR 1.5\n"
        "SCATTER 1\nABSCOEFF 0.3 0.5 0.8\nRSCTCOEFF 2\nEMITTANCE 0\n\n";
    return ParseSceneText(MaterialBlock(0, "1 1 1", 0, 0, 0, 12) +
                              MaterialBlock(1, "0.7 0.6 0.5", 0, 0, 0, 0) +
                              MaterialBlock(2, "0.3 0.5 0.7", 0, 0, 0, 0, 30.0f, "0.8 0.8 0.8") +
                              MaterialBlock(3, "0 0 0", 1, 0, 0, 0, 0.0f, "0.9 0.9 0.9") + medium +
                              CameraBlock(16, 30.0f, "0 3 9", "0 -0.3 -1") +
                              ObjectBlock(0, "cube", 0, "0 6 0", "0 0 0", "2 0.2 2") +
                              ObjectBlock(1, "cube", 1, "0 -0.5 0", "0 0 0", "12 1 12") +
                              ObjectBlock(2, "sphere", 2, "-2 1 0", "0 0 0", "2 2 2") +
                              ObjectBlock(3, "sphere", 3, "0 1 -1", "0 0 0", "2 2 2") +
                              ObjectBlock(4, "sphere", 4, "2 1 0.5", "0 0 0", "2 2 2"),
                          "every_material.txt", ".");
}

void ExpectSame(const Result& on, const Result& off) {
    EXPECT_TRUE(on.variant.regeneratePaths);
    EXPECT_FALSE(off.variant.regeneratePaths);
    EXPECT_TRUE(Bitwise(on.film, off.film));
    EXPECT_EQ(on.stats.rays, off.stats.rays);
    EXPECT_EQ(on.stats.nonFiniteSamples, off.stats.nonFiniteSamples);
    EXPECT_EQ(on.stats.pathLengthHistogram, off.stats.pathLengthHistogram);
    EXPECT_GT(on.stats.batches, 2);
}

TEST(PathRegeneration, NamesRoundTripAndBadNamesAreNamed) {
    for (RegenerateChoice c :
         {RegenerateChoice::Auto, RegenerateChoice::On, RegenerateChoice::Off}) {
        EXPECT_EQ(ParseRegenerateChoice(RegenerateChoiceName(c)), c);
    }
    try {
        ParseRegenerateChoice("yes");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("auto, on or off, got 'yes'"), std::string::npos)
            << e.what();
    }
}

TEST(PathRegeneration, AutoIsOnForGpusFromDepthFourAndNeverForCpuDevices) {
    EXPECT_TRUE(RegeneratesPaths(RegenerateChoice::Auto, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 8));
    EXPECT_TRUE(
        RegeneratesPaths(RegenerateChoice::Auto, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, 4));
    EXPECT_FALSE(RegeneratesPaths(RegenerateChoice::Auto, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 2));
    EXPECT_FALSE(RegeneratesPaths(RegenerateChoice::Auto, VK_PHYSICAL_DEVICE_TYPE_CPU, 64));
    EXPECT_TRUE(RegeneratesPaths(RegenerateChoice::On, VK_PHYSICAL_DEVICE_TYPE_CPU, 1));
    EXPECT_FALSE(RegeneratesPaths(RegenerateChoice::Off, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 64));
}

TEST(PathRegeneration, AutoFollowsTheDevice) {
    const bool cpu = vk::DefaultContext().Info().type == VK_PHYSICAL_DEVICE_TYPE_CPU;
    EXPECT_EQ(RenderWith(EveryMaterial(), RegenerateChoice::Auto, KernelChoice::Generic)
                  .variant.regeneratePaths,
              !cpu);
    EXPECT_EQ(RenderWith(EveryMaterial(), RegenerateChoice::Auto, KernelChoice::Baked)
                  .variant.regeneratePaths,
              !cpu);
}

class RegenerationPerKernel : public ::testing::TestWithParam<KernelChoice> {};

TEST_P(RegenerationPerKernel, EveryMaterialGivesTheSameBitsOnAndOff) {
    ExpectSame(RenderWith(EveryMaterial(), RegenerateChoice::On, GetParam()),
               RenderWith(EveryMaterial(), RegenerateChoice::Off, GetParam()));
}

TEST_P(RegenerationPerKernel, TheSampleSceneGivesTheSameBitsOnAndOff) {
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    ExpectSame(RenderWith(scene, RegenerateChoice::On, GetParam()),
               RenderWith(scene, RegenerateChoice::Off, GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Kernels, RegenerationPerKernel,
                         ::testing::Values(KernelChoice::Generic, KernelChoice::Specialized,
                                           KernelChoice::Baked),
                         [](const auto& info) {
                             return std::string(KernelChoiceName(info.param));
                         });

TEST(PathRegeneration, DirectIntegratorGivesTheSameBitsOnAndOff) {
    ExpectSame(RenderWith(EveryMaterial(), RegenerateChoice::On, KernelChoice::Specialized,
                          gpu::kIntegratorDirect),
               RenderWith(EveryMaterial(), RegenerateChoice::Off, KernelChoice::Specialized,
                          gpu::kIntegratorDirect));
}

TEST(PathRegeneration, NanGuardCountsTheSameSamples) {
    // The Phong sphere's albedo is NaN: every path that meets it, seen or after bounces, ends
    // as a NaN sample, among finite paths of every length.
    const auto poisonPhong = [](GpuSceneData& data) {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        for (gpu::GpuMaterial& m : data.materials) {
            if (m.phong.a == 30.0f)
                m.diffuse = glm::vec4(nan, nan, nan, m.diffuse.a);
        }
    };
    const Result on = RenderWith(EveryMaterial(), RegenerateChoice::On, KernelChoice::Specialized,
                                 gpu::kIntegratorPath, MotionBlur::Off, poisonPhong);
    const Result off = RenderWith(EveryMaterial(), RegenerateChoice::Off, KernelChoice::Specialized,
                                  gpu::kIntegratorPath, MotionBlur::Off, poisonPhong);
    // Each NaN sample is counted once and kept out of its pixel's count of finite samples.
    uint64_t missing = 0;
    for (const glm::vec4& p : on.film.sum)
        missing += uint64_t(11.0f - p.a);
    EXPECT_GT(on.stats.nonFiniteSamples, 0u);
    EXPECT_LT(on.stats.nonFiniteSamples, 16u * 16u * 11u / 2u);
    EXPECT_EQ(on.stats.nonFiniteSamples, missing);
    ExpectSame(on, off);
}

TEST(PathRegeneration, MotionBlurDrawsEachSamplesOwnTime) {
    const Scene scene = ParseSceneText(
        MaterialBlock(0, "0.6 0.5 0.4", 0, 0, 0, 0) + MaterialBlock(1, "1 1 1", 0, 0, 0, 5) +
            "CAMERA\nRES 16 16\nFOVY 30\nITERATIONS 4\nFILE img.bmp\n"
            "frame 0\nEYE 0 0 6\nVIEW 0 0 -1\nUP 0 1 0\nframe 1\nEYE 0 0 6\nVIEW 0 0 -1\nUP 0 1 "
            "0\n\n"
            "OBJECT 0\nsphere\nmaterial 0\nframe 0\nTRANS -1 0 0\nROTAT 0 0 0\nSCALE 2 2 2\n"
            "frame 1\nTRANS 1 0.5 0\nROTAT 0 40 0\nSCALE 2 2 2\n\n"
            "OBJECT 1\ncube\nmaterial 1\nframe 0\nTRANS 0 4 0\nROTAT 0 0 0\nSCALE 2 0.2 2\n"
            "frame 1\nTRANS 0 4 0\nROTAT 0 0 0\nSCALE 2 0.2 2\n",
        "moving.txt", ".");
    ExpectSame(RenderWith(scene, RegenerateChoice::On, KernelChoice::Specialized,
                          gpu::kIntegratorPath, MotionBlur::On),
               RenderWith(scene, RegenerateChoice::Off, KernelChoice::Specialized,
                          gpu::kIntegratorPath, MotionBlur::On));
}

}  // namespace
}  // namespace aperture
