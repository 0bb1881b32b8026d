// Geometry placement (`--geometry`, tracer/kernels/geometry_placement.h) through the megakernel:
// the uniform and shared placements must render what storage renders. The reads are the same values
// through another memory and the arithmetic is the same, so the same seed must give the same bits
// (on lavapipe it does; a stronger test than a statistical one). Independent seeds must also pass
// the per-pixel Welch test: the criterion that would remain for a driver that compiled the
// arithmetic of two pipelines differently. Scenes that do not fit must fall back to storage, say
// why, and match it bitwise.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "tracer/kernels/geometry_placement.h"
#include "tracer/render/film.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"
#include "validation/image_compare.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

constexpr GeometryPlacement kPlacements[] = {GeometryPlacement::Storage, GeometryPlacement::Uniform,
                                             GeometryPlacement::Shared};

Scene SampleScene() {
    return LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
}

// A light above a floor and `spheres` small grey spheres in a grid: more shape records than a
// placement holds, and a top-level BVH rather than one leaf.
Scene ManySpheres(int spheres) {
    std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 10) +
                       MaterialBlock(1, "0.7 0.7 0.7", 0, 0, 0, 0) +
                       CameraBlock(16, 35.0f, "0 6 14", "0 -0.3 -1") +
                       ObjectBlock(0, "cube", 0, "0 12 0", "0 0 0", "4 0.2 4") +
                       ObjectBlock(1, "cube", 1, "0 -0.5 0", "0 0 0", "30 1 30");
    for (int i = 0; i < spheres; ++i) {
        const std::string trans =
            std::to_string(-12 + 0.8 * (i % 30)) + " 0.4 " + std::to_string(-8 + 0.8 * (i / 30));
        text += ObjectBlock(2 + i, "sphere", 1, trans, "0 0 0", "0.5 0.5 0.5");
    }
    return ParseSceneText(text, "many_spheres.txt", ".");
}

// The tiny scene's sphere moves between frames 0 and 1 (motion blur reads placed records too).
Scene MovingSphere() {
    const std::string text =
        MaterialBlock(0, "0.6 0.5 0.4", 0, 0, 0, 0) + MaterialBlock(1, "1 1 1", 0, 0, 0, 5) +
        "CAMERA\nRES 16 16\nFOVY 30\nITERATIONS 4\nFILE img.bmp\n"
        "frame 0\nEYE 0 0 6\nVIEW 0 0 -1\nUP 0 1 0\nframe 1\nEYE 0 0 6\nVIEW 0 0 -1\nUP 0 1 0\n\n"
        "OBJECT 0\nsphere\nmaterial 0\nframe 0\nTRANS -1 0 0\nROTAT 0 0 0\nSCALE 2 2 2\n"
        "frame 1\nTRANS 1 0.5 0\nROTAT 0 40 0\nSCALE 2 2 2\n\n"
        "OBJECT 1\ncube\nmaterial 1\nframe 0\nTRANS 0 4 0\nROTAT 0 0 0\nSCALE 2 0.2 2\n"
        "frame 1\nTRANS 0 4 0\nROTAT 0 0 0\nSCALE 2 0.2 2\n";
    return ParseSceneText(text, "moving.txt", ".");
}

struct Render {
    FilmSums film;
    KernelVariant variant;
};

Render RenderWith(const Scene& scene, const GpuSceneData& data, int res, int64_t spp, uint32_t seed,
                  KernelChoice kernel, GeometryPlacement geometry) {
    MegakernelRenderer tracer(vk::DefaultContext(), data);
    const RenderSettings s{.width = res,
                           .height = res,
                           .spp = spp,
                           .seed = seed,
                           .maxDepth = 8,
                           .kernel = kernel,
                           .geometry = geometry};
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, res, res);
    Render r;
    r.variant = tracer.VariantFor(s, camera);
    r.film = tracer.Render(s, camera, {}, nullptr, nullptr);
    return r;
}

bool Bitwise(const FilmSums& a, const FilmSums& b) {
    return a.sum.size() == b.sum.size() &&
           std::memcmp(a.sum.data(), b.sum.data(), a.sum.size() * sizeof(glm::vec4)) == 0 &&
           std::memcmp(a.sumSq.data(), b.sumSq.data(), a.sumSq.size() * sizeof(glm::vec4)) == 0;
}

validation::Estimate ToEstimate(const FilmSums& film) {
    return {FilmMean(film), FilmVarianceOfMean(film), double(film.spp)};
}

class PlacementOnSampleScene : public ::testing::TestWithParam<KernelChoice> {};

TEST_P(PlacementOnSampleScene, SameSeedGivesTheSameBitsAsStorage) {
    const Scene scene = SampleScene();
    const GpuSceneData data = BuildGpuScene(scene, 0);
    const Render storage =
        RenderWith(scene, data, 24, 6, 5, GetParam(), GeometryPlacement::Storage);
    ASSERT_EQ(storage.variant.geometry, GeometryPlacement::Storage);
    for (GeometryPlacement p : {GeometryPlacement::Uniform, GeometryPlacement::Shared}) {
        const Render placed = RenderWith(scene, data, 24, 6, 5, GetParam(), p);
        EXPECT_EQ(placed.variant.geometry, p) << "the sample scene fits every placement";
        EXPECT_TRUE(Bitwise(placed.film, storage.film)) << GeometryPlacementName(p);
    }
}

TEST_P(PlacementOnSampleScene, IndependentSeedsAreStatisticallyEqualToStorage) {
    const Scene scene = SampleScene();
    const GpuSceneData data = BuildGpuScene(scene, 0);
    const Render storage =
        RenderWith(scene, data, 32, 32, 101, GetParam(), GeometryPlacement::Storage);
    uint32_t seed = 202;
    for (GeometryPlacement p : {GeometryPlacement::Uniform, GeometryPlacement::Shared}) {
        const Render placed = RenderWith(scene, data, 32, 32, seed++, GetParam(), p);
        const validation::PixelTestResult t =
            validation::PixelTest(ToEstimate(placed.film), ToEstimate(storage.film));
        EXPECT_TRUE(t.passed) << GeometryPlacementName(p) << ": " << validation::Describe(t);
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, PlacementOnSampleScene,
                         ::testing::Values(KernelChoice::Generic, KernelChoice::Specialized,
                                           KernelChoice::Baked),
                         [](const auto& info) {
                             return std::string(KernelChoiceName(info.param));
                         });

TEST(GeometryPlacement, SceneTooLargeForEitherFallsBackToStorageAndSaysWhy) {
    const Scene scene =
        ManySpheres(600);  // over the 512 uniform records and any 64 KiB of shared memory
    const GpuSceneData data = BuildGpuScene(scene, 0);
    const Render storage =
        RenderWith(scene, data, 16, 2, 9, KernelChoice::Specialized, GeometryPlacement::Storage);
    MegakernelRenderer tracer(vk::DefaultContext(), data);
    for (GeometryPlacement p : {GeometryPlacement::Uniform, GeometryPlacement::Shared}) {
        EXPECT_NE(tracer.GeometryMisfit(p).find("602 shapes"), std::string::npos)
            << tracer.GeometryMisfit(p);
        const Render placed = RenderWith(scene, data, 16, 2, 9, KernelChoice::Specialized, p);
        EXPECT_EQ(placed.variant.geometry, GeometryPlacement::Storage) << GeometryPlacementName(p);
        EXPECT_TRUE(Bitwise(placed.film, storage.film)) << GeometryPlacementName(p);
    }
}

TEST(GeometryPlacement, UniformRunsWithATopLevelBvhWhereSharedFallsBack) {
    // One more shape than this device's shared memory holds, still within the uniform arrays:
    // the uniform placement runs through the BVH traversal, the shared one falls back.
    const uint32_t shared = vk::DefaultContext().Limits().maxComputeSharedMemorySize;
    const int spheres = int(shared / sizeof(gpu::GpuShape)) + 1 - 2;
    ASSERT_LE(spheres + 2, int(gpu::kMaxUniformShapes));
    const Scene scene = ManySpheres(spheres);
    const GpuSceneData data = BuildGpuScene(scene, 0);
    ASSERT_GT(data.topNodes.size(), 1u);
    const Render storage =
        RenderWith(scene, data, 16, 2, 3, KernelChoice::Generic, GeometryPlacement::Storage);
    const Render uniform =
        RenderWith(scene, data, 16, 2, 3, KernelChoice::Generic, GeometryPlacement::Uniform);
    const Render fallback =
        RenderWith(scene, data, 16, 2, 3, KernelChoice::Generic, GeometryPlacement::Shared);
    EXPECT_EQ(uniform.variant.geometry, GeometryPlacement::Uniform);
    EXPECT_EQ(fallback.variant.geometry, GeometryPlacement::Storage);
    EXPECT_TRUE(Bitwise(uniform.film, storage.film));
    EXPECT_TRUE(Bitwise(fallback.film, storage.film));
}

TEST(GeometryPlacement, MotionBlurReadsThePlacedRecords) {
    const Scene scene = MovingSphere();
    const GpuSceneData data = BuildGpuScene(scene, 0, MotionBlur::On);
    ASSERT_TRUE(data.HasMotion());
    const Render storage =
        RenderWith(scene, data, 16, 8, 4, KernelChoice::Specialized, GeometryPlacement::Storage);
    for (GeometryPlacement p : {GeometryPlacement::Uniform, GeometryPlacement::Shared}) {
        const Render placed = RenderWith(scene, data, 16, 8, 4, KernelChoice::Specialized, p);
        EXPECT_EQ(placed.variant.geometry, p);
        EXPECT_TRUE(Bitwise(placed.film, storage.film)) << GeometryPlacementName(p);
    }
}

}  // namespace
}  // namespace aperture
