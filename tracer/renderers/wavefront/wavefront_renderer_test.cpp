// The wavefront integrator against the megakernel on the default Vulkan device (lavapipe in
// CI, subgroup size 8): every compaction variant must give an image statistically equal to
// the megakernel's (per-pixel Welch test plus image-mean z, validation/image_compare.h), with
// independent seeds, on the sample scene and on a scene of glass, an absorbing medium, a
// scattering medium and a mirror. Small path pools force regeneration into free slots.
// wavefront_equality_test.cpp covers each scene class at 128x128 under each kernel build.
// The material sort (MaterialSort tests below) must leave every bit of the image unchanged,
// and its sorted queue must be the live queue grouped by bin.
#include "tracer/renderers/wavefront/wavefront_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>

#include "shaders/shared/gpu_types.h"
#include "tracer/render/film.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/renderers/wavefront/wf_types.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/mesh_test_util.h"
#include "tracer/testing/nan_scene.h"
#include "tracer/testing/render_test_util.h"
#include "tracer/testing/test_scenes.h"
#include "validation/image_compare.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;
using testing::RenderAndReadBack;
using testing::RenderResult;

Scene SampleScene() {
    return LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
}

// Glass sphere, a glass cube with Beer-Lambert absorption, a scattering sphere and a mirror
// in a closed box with a ceiling light.
Scene GlassAndMediaScene() {
    const std::string medium =
        "MATERIAL 5\nRGB 0 0 0\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 1\nREFRIOR 1.33\n"
        "SCATTER 1\nABSCOEFF 0.2 0.5 1.0\nRSCTCOEFF 1.5\nEMITTANCE 0\n\n";
    const std::string absorbing =
        "MATERIAL 6\nRGB 0 0 0\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 1\nREFRIOR 1.5\n"
        "SCATTER 0\nABSCOEFF 1.5 0.3 0.1\nRSCTCOEFF 0\nEMITTANCE 0\n\n";
    const std::string text =
        MaterialBlock(0, "1 1 1", 0, 0, 0, 8) + MaterialBlock(1, "0.75 0.75 0.75", 0, 0, 0, 0) +
        MaterialBlock(2, "0.7 0.2 0.2", 0, 0, 0, 0) + MaterialBlock(3, "1 1 1", 0, 1, 1.5, 0) +
        MaterialBlock(4, "0.2 0.2 0.2", 0.8, 0, 0, 0, 20, "0.9 0.9 0.9") + medium + absorbing +
        CameraBlock(16, 40.0f, "0 4.5 11", "0 0 -1") +
        ObjectBlock(0, "cube", 0, "0 9.9 0", "0 0 0", "3 0.2 3") +
        ObjectBlock(1, "cube", 1, "0 0 0", "0 0 0", "10 0.01 10") +
        ObjectBlock(2, "cube", 1, "0 5 -5", "0 0 90", "0.01 10 10") +
        ObjectBlock(3, "cube", 1, "0 10 0", "0 0 90", "0.01 10 10") +
        ObjectBlock(4, "cube", 2, "-5 5 0", "0 0 0", "0.01 10 10") +
        ObjectBlock(5, "cube", 1, "5 5 0", "0 0 0", "0.01 10 10") +
        ObjectBlock(6, "sphere", 3, "-2.5 2 0", "0 0 0", "3 3 3") +
        ObjectBlock(7, "sphere", 5, "2.5 2 1", "0 0 0", "3 3 3") +
        ObjectBlock(8, "cube", 6, "0 1.5 -2.5", "0 30 0", "2 3 2") +
        ObjectBlock(9, "sphere", 4, "0 6 -3", "0 0 0", "2 2 2");
    return ParseSceneText(text, "glass_media.txt", ".");
}

RenderSettings Settings(int res, int64_t spp, uint32_t seed, uint32_t compaction,
                        uint32_t paths = 0) {
    RenderSettings s{.width = res, .height = res, .spp = spp, .seed = seed, .maxDepth = 8};
    s.compaction = compaction;
    s.wavefrontPaths = paths;
    return s;
}

RenderResult RenderWavefront(const Scene& scene, const RenderSettings& s,
                             uint32_t sort = gpu::kMaterialSortOff,
                             WavefrontRenderer::SortCapture* capture = nullptr,
                             std::array<uint64_t, WavefrontRenderer::kSortBins>* bins = nullptr) {
    WavefrontRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    tracer.CaptureSort(capture);
    RenderSettings sorted = s;
    sorted.materialSort = sort;
    RenderResult r = RenderAndReadBack(tracer, scene, sorted);
    if (bins)
        *bins = tracer.BinTotals();
    return r;
}

RenderResult RenderMegakernel(const Scene& scene, const RenderSettings& s) {
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    return RenderAndReadBack(tracer, scene, s);
}

validation::Estimate ToEstimate(const FilmSums& film) {
    return {FilmMean(film), FilmVarianceOfMean(film), double(film.spp)};
}

void ExpectStatisticallyEqual(const RenderResult& wavefront, const RenderResult& megakernel) {
    const validation::PixelTestResult t =
        validation::PixelTest(ToEstimate(wavefront.film), ToEstimate(megakernel.film));
    EXPECT_TRUE(t.passed) << validation::Describe(t);
    EXPECT_EQ(wavefront.stats.nonFiniteSamples, 0u);
}

// Per-pixel sample counts: sum.a counts the finite samples of each pixel.
void ExpectExactSpp(const FilmSums& film, int64_t spp) {
    EXPECT_EQ(film.spp, spp);
    for (const glm::vec4& v : film.sum)
        ASSERT_EQ(v.a, float(spp));
}

class WavefrontVariant : public ::testing::TestWithParam<uint32_t> {};

TEST_P(WavefrontVariant, SampleSceneMatchesTheMegakernel) {
    const Scene scene = SampleScene();
    // 32x32 at 48 spp: 49k samples through a pool of 4096 slots, so most paths run in slots
    // that finished paths freed.
    const RenderResult w = RenderWavefront(scene, Settings(32, 48, 7, GetParam(), 4096));
    const RenderResult m = RenderMegakernel(scene, Settings(32, 48, 1001, GetParam()));
    ExpectStatisticallyEqual(w, m);
    ExpectExactSpp(w.film, 48);
    // Same histogram total and a comparable number of rays per sample.
    const uint64_t paths = std::accumulate(w.stats.pathLengthHistogram.begin(),
                                           w.stats.pathLengthHistogram.end(), uint64_t(0));
    EXPECT_EQ(paths, 32u * 32u * 48u);
    EXPECT_NEAR(double(w.stats.rays) / double(m.stats.rays), 1.0, 0.02);
    // Paths extended per iteration sum to the extension rays; the stages were timed.
    ASSERT_FALSE(w.stats.pathsPerIteration.empty());
    EXPECT_LE(w.stats.pathsPerIteration[0], 4096u * uint64_t(w.stats.batches));
    ASSERT_EQ(w.stats.stageSeconds.size(), 6u);
    if (vk::DefaultContext().TimestampValidBits() > 0) {
        EXPECT_GT(w.stats.gpuSeconds, 0.0);
    }
}

TEST_P(WavefrontVariant, GlassAndMediaMatchTheMegakernel) {
    const Scene scene = GlassAndMediaScene();
    const RenderResult w = RenderWavefront(scene, Settings(24, 64, 3, GetParam(), 3000));
    const RenderResult m = RenderMegakernel(scene, Settings(24, 64, 2002, GetParam()));
    ExpectStatisticallyEqual(w, m);
    ExpectExactSpp(w.film, 64);
}

TEST_P(WavefrontVariant, SameSeedDrawsTheMegakernelsSamples) {
    // Both integrators draw the same random numbers per (pixel, sample, seed) and run the same
    // path code, so pixels agree closely on any device (on lavapipe to the bit, which
    // wavefront_equality_test.cpp asserts); a GPU may round a few paths another way.
    const Scene scene = SampleScene();
    const RenderResult w = RenderWavefront(scene, Settings(16, 8, 5, GetParam(), 500));
    const RenderResult m = RenderMegakernel(scene, Settings(16, 8, 5, GetParam()));
    size_t close = 0;
    for (size_t i = 0; i < w.film.sum.size(); ++i) {
        const glm::vec4 a = w.film.sum[i], b = m.film.sum[i];
        const float scale = std::max(1e-3f, std::max(a.r + a.g + a.b, b.r + b.g + b.b));
        if (std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) <= 1e-3f * scale)
            ++close;
    }
    EXPECT_GE(double(close), 0.95 * double(w.film.sum.size()));
}

TEST_P(WavefrontVariant, FixedSeedIsDeterministic) {
    const Scene scene = SampleScene();
    // Several batches (the first holds one sample per pixel) and heavy regeneration.
    RenderSettings s = Settings(16, 6, 9, GetParam(), 300);
    s.targetBatchSeconds = 1e-6;
    const RenderResult a = RenderWavefront(scene, s);
    const RenderResult b = RenderWavefront(scene, s);
    EXPECT_GT(a.stats.batches, 1);
    ASSERT_EQ(a.film.sum.size(), b.film.sum.size());
    EXPECT_EQ(0, std::memcmp(a.film.sum.data(), b.film.sum.data(),
                             a.film.sum.size() * sizeof(glm::vec4)));
    EXPECT_EQ(0, std::memcmp(a.film.sumSq.data(), b.film.sumSq.data(),
                             a.film.sumSq.size() * sizeof(glm::vec4)));
    EXPECT_EQ(a.stats.rays, b.stats.rays);
    ExpectExactSpp(a.film, 6);
}

TEST_P(WavefrontVariant, MeshesMatchTheMegakernel) {
    // The triangle kernels: an emissive OBJ cube (light sampling by the triangle CDF), a
    // bumpy sphere with shading normals, a glass OBJ cube and analytic walls in a BVH.
    BumpySphereOptions bumpy;
    bumpy.normals = true;
    const std::string sphere = testing::WriteBumpySphereObj("wf_bumpy.obj", bumpy);
    const std::string cube = testing::WriteCubeObj("wf_cube.obj");
    const std::string text =
        MaterialBlock(0, "1 1 1", 0, 0, 0, 6) + MaterialBlock(1, "0.7 0.7 0.7", 0, 0, 0, 0) +
        MaterialBlock(2, "0.2 0.6 0.3", 0, 0, 0, 0, 10, "0.5 0.5 0.5") +
        MaterialBlock(3, "1 1 1", 0, 1, 1.5, 0) + CameraBlock(16, 35.0f, "0 4 10", "0 0 -1") +
        ObjectBlock(0, cube, 0, "0 8 0", "0 0 0", "3 0.2 3") +
        ObjectBlock(1, "cube", 1, "0 0 0", "0 0 0", "12 0.02 12") +
        ObjectBlock(2, "cube", 1, "0 4 -4", "0 0 0", "12 10 0.02") +
        ObjectBlock(3, sphere, 2, "-1.5 1.5 0", "0 30 0", "3 3 3") +
        ObjectBlock(4, cube, 3, "1.8 1 0.5", "0 30 10", "1.5 2 1.5");
    const Scene scene = testing::ParseMeshScene(text);
    ASSERT_FALSE(BuildGpuScene(scene, 0).meshes->triangles.empty());
    const RenderResult w = RenderWavefront(scene, Settings(24, 48, 5, GetParam(), 2000));
    const RenderResult m = RenderMegakernel(scene, Settings(24, 48, 3003, GetParam()));
    ExpectStatisticallyEqual(w, m);
    ExpectExactSpp(w.film, 48);
    const ImageRGB mean = FilmMean(w.film);
    double total = 0.0;
    for (float v : mean.rgb)
        total += v;
    EXPECT_GT(total / double(mean.rgb.size()), 0.05);  // lit, not a black image
}

// Every compaction of kCompactionChoices: a new mode gets these tests by itself.
INSTANTIATE_TEST_SUITE_P(Compaction, WavefrontVariant,
                         ::testing::Range(uint32_t(0), uint32_t(gpu::kCompactionCount)),
                         [](const ::testing::TestParamInfo<uint32_t>& info) {
                             return std::string(CompactionName(info.param));
                         });

TEST(Wavefront, TheComparisonSeesADifferentEstimator) {
    // Negative control: one bounce fewer is a visibly darker image and must fail the test
    // the variants pass, at the same resolution and sample count.
    const Scene scene = SampleScene();
    RenderSettings s = Settings(32, 48, 7, gpu::kCompactionSubgroup, 4096);
    s.maxDepth = 2;
    const RenderResult w = RenderWavefront(scene, s);
    s.maxDepth = 3;
    s.seed = 1001;
    const RenderResult m = RenderMegakernel(scene, s);
    EXPECT_FALSE(validation::PixelTest(ToEstimate(w.film), ToEstimate(m.film)).passed);
}

TEST(Wavefront, ExactSppAcrossBatchesAndAOddPool) {
    // 13 spp in growing batches through 97 slots: every pixel gets exactly 13 samples.
    const Scene scene = SampleScene();
    RenderSettings s = Settings(12, 13, 4, gpu::kCompactionSubgroup, 97);
    s.targetBatchSeconds = 1e-6;
    const RenderResult r = RenderWavefront(scene, s);
    ExpectExactSpp(r.film, 13);
    EXPECT_GT(r.stats.batches, 2);
}

TEST(Wavefront, TimeLimitEndsTheRenderWithEveryPixelAtTheFilmsCount) {
    // 2^30 spp would take days: the limit ends the render (BatchWithinTimeLimit, batching.h),
    // after whole batches, so every pixel holds every sample of the count the film reports.
    RenderSettings s = Settings(8, int64_t(1) << 30, 4, gpu::kCompactionSubgroup, 256);
    s.timeLimit = 0.3;
    s.targetBatchSeconds = 0.02;
    const RenderResult r = RenderWavefront(SampleScene(), s);
    EXPECT_GT(r.film.spp, 0);
    EXPECT_LT(r.film.spp, s.spp);
    EXPECT_LT(r.stats.seconds, 5.0);  // ended by the limit, not by a runaway batch
    ExpectExactSpp(r.film, r.film.spp);
}

TEST(Wavefront, ChunksOfSampleIndicesAddUpToTheWholeRender) {
    // firstSample selects the random stream (multi-device chunks): samples [0, 4) and [4, 10)
    // together give the sums of [0, 10) up to float rounding of the two partial sums.
    const Scene scene = SampleScene();
    RenderSettings whole = Settings(8, 10, 3, gpu::kCompactionSubgroup, 64);
    RenderSettings first = whole, second = whole;
    first.spp = 4;
    second.spp = 6;
    second.firstSample = 4;
    const RenderResult a = RenderWavefront(scene, first), b = RenderWavefront(scene, second);
    const RenderResult w = RenderWavefront(scene, whole);
    for (size_t i = 0; i < w.film.sum.size(); ++i) {
        const glm::vec4 parts = a.film.sum[i] + b.film.sum[i];
        for (int c = 0; c < 4; ++c) {
            ASSERT_NEAR(parts[c], w.film.sum[i][c], 1e-4f * std::max(1.0f, w.film.sum[i][c])) << i;
        }
    }
}

TEST(Wavefront, CountsNonFiniteSamplesLikeTheMegakernel) {
    // The left wall's emission is NaN (nan_scene.h): every sample of the left half is NaN.
    const Scene scene = testing::SplitWallsScene(8);
    for (const uint32_t compaction : {gpu::kCompactionScan, gpu::kCompactionAtomic}) {
        WavefrontRenderer tracer(vk::DefaultContext(), testing::NanLeftWall(scene));
        // 8x8 at 12 spp through 64 path slots: the samples reach the film in many iterations.
        const RenderResult r = RenderAndReadBack(tracer, scene, Settings(8, 12, 4, compaction, 64));
        EXPECT_EQ(r.stats.nonFiniteSamples, 4u * 8u * 12u) << "compaction " << compaction;
        for (int i = 0; i < 64; ++i) {
            ASSERT_EQ(r.film.sum[i], i % 8 < 4 ? glm::vec4(0.0f) : glm::vec4(6, 6, 6, 12))
                << "pixel " << i << ", compaction " << compaction;
        }
    }
}

TEST(Wavefront, DirectIntegratorMatchesTheMegakernel) {
    const Scene scene = GlassAndMediaScene();
    RenderSettings s = Settings(16, 32, 8, gpu::kCompactionAtomic, 1000);
    s.integrator = gpu::kIntegratorDirect;
    RenderSettings sm = s;
    sm.seed = 9;
    ExpectStatisticallyEqual(RenderWavefront(scene, s), RenderMegakernel(scene, sm));
}

// Its shade stage's shadow test with walls asked along their thin axis first (a GPU's
// BakeChoices::slabAxisFirst) renders the same bits as without, as the megakernel's does.
TEST(Wavefront, WallsAskedAlongTheirThinAxisFirstRenderTheSameBits) {
    EXPECT_EQ(testing::PixelsThatSlabAxisFirstChanges<WavefrontRenderer>(
                  SampleScene(), Settings(24, 4, 3, gpu::kCompactionAtomic)),
              0u);
}

TEST(Wavefront, RefusesAdaptiveSampling) {
    RenderSettings s = Settings(4, 8, 0, gpu::kCompactionScan);
    s.adaptive = true;
    EXPECT_THROW(RenderWavefront(SampleScene(), s), std::invalid_argument);
}

TEST(Wavefront, RejectsAnUnknownCompaction) {
    RenderSettings s = Settings(4, 1, 0, 17);
    EXPECT_THROW(RenderWavefront(SampleScene(), s), std::invalid_argument);
    uint32_t c = 0;
    EXPECT_TRUE(ParseCompaction("scan", &c));
    EXPECT_EQ(c, gpu::kCompactionScan);
    EXPECT_FALSE(ParseCompaction("sort", &c));
}

// The sample scene's box with diffuse, Phong, mirror, clear and absorbing glass, a mixed
// diffuse + mirror material and two emitters: every bin of the material sort.
Scene MaterialsScene() {
    return LoadScene(APERTURE_SOURCE_DIR "/scenes/materials.txt");
}

void ExpectBitwiseEqual(const RenderResult& a, const RenderResult& b) {
    ASSERT_EQ(a.film.sum.size(), b.film.sum.size());
    EXPECT_EQ(0, std::memcmp(a.film.sum.data(), b.film.sum.data(),
                             a.film.sum.size() * sizeof(glm::vec4)));
    EXPECT_EQ(0, std::memcmp(a.film.sumSq.data(), b.film.sumSq.data(),
                             a.film.sumSq.size() * sizeof(glm::vec4)));
    EXPECT_EQ(a.stats.rays, b.stats.rays);
    EXPECT_EQ(a.stats.pathLengthHistogram, b.stats.pathLengthHistogram);
    EXPECT_EQ(a.stats.nonFiniteSamples, b.stats.nonFiniteSamples);
}

// The subgroup size the kernels run at (8 on lavapipe, 32 on NVIDIA), for the log.
uint32_t SubgroupSize() {
    VkPhysicalDeviceSubgroupProperties subgroup{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                      .pNext = &subgroup};
    // The context first: it loads the Vulkan entry points (volk), this one among them.
    const VkPhysicalDevice device = vk::DefaultContext().PhysicalDevice();
    vkGetPhysicalDeviceProperties2(device, &props);
    return subgroup.subgroupSize;
}

class MaterialSort : public ::testing::TestWithParam<uint32_t> {};

TEST_P(MaterialSort, ImagesAreBitForBitTheUnsortedOnes) {
    // Each path's step reads only its own state and the film is summed in sample order, so
    // the order shade sees the paths in cannot change a bit: several batches, heavy
    // regeneration through 300 slots (not a multiple of any subgroup size), two scenes.
    std::printf("subgroup size %u\n", SubgroupSize());
    for (const Scene& scene : {SampleScene(), MaterialsScene()}) {
        RenderSettings s = Settings(16, 6, 9, GetParam(), 300);
        s.targetBatchSeconds = 1e-6;
        const RenderResult off = RenderWavefront(scene, s, gpu::kMaterialSortOff);
        const RenderResult bin = RenderWavefront(scene, s, gpu::kMaterialSortBin);
        EXPECT_GT(bin.stats.batches, 1);
        ExpectBitwiseEqual(off, bin);
        ExpectExactSpp(bin.film, 6);
    }
}

TEST(ScanCompaction, QueueIsInSlotOrder) {
    // Scan compacts over the slots: after it, the queue is the survivors in slot order, then
    // the slots regenerated this iteration, also in slot order (the free list comes out of the
    // same scan). An append in arrival order breaks this after the first recycled slots.
    // 2304 samples through 1000 slots (the first batch); the capture needs the sort.
    const Scene scene = MaterialsScene();
    for (uint32_t iteration : {2u, 5u}) {
        WavefrontRenderer::SortCapture capture{.iteration = iteration};
        RenderWavefront(scene, Settings(48, 1, 2, gpu::kCompactionScan, 1000),
                        gpu::kMaterialSortBin, &capture);
        ASSERT_TRUE(capture.captured) << iteration;
        const std::vector<uint32_t>& q = capture.queue;
        ASSERT_GT(q.size(), 2u) << iteration;
        size_t descents = 0;
        for (size_t j = 1; j < q.size(); ++j)
            descents += q[j] < q[j - 1];
        EXPECT_LE(descents, 1u) << "iteration " << iteration << ": " << q.size() << " entries";
    }
}

TEST_P(MaterialSort, SortedQueueIsTheLiveQueueGroupedByBin) {
    // Iteration 0 (camera paths), 2 and 5 (survivors plus regenerated paths), read back after
    // the sort kernel, with 2304 samples (the first batch) through an odd pool of 1000 slots.
    const Scene scene = MaterialsScene();
    std::array<uint32_t, WavefrontRenderer::kSortBins> binsSeen{};
    for (uint32_t iteration : {0u, 2u, 5u}) {
        WavefrontRenderer::SortCapture capture{.iteration = iteration};
        RenderWavefront(scene, Settings(48, 1, 2, GetParam(), 1000), gpu::kMaterialSortBin,
                        &capture);
        ASSERT_TRUE(capture.captured) << iteration;
        const size_t n = capture.queue.size();
        ASSERT_GT(n, 0u) << iteration;
        ASSERT_EQ(capture.keys.size(), n);
        ASSERT_EQ(capture.sorted.size(), n);
        // Extend's counts are the keys' histogram.
        std::array<uint32_t, WavefrontRenderer::kSortBins> histogram{};
        std::map<uint32_t, uint32_t> keyOfSlot;
        for (size_t j = 0; j < n; ++j) {
            ASSERT_LT(capture.keys[j], WavefrontRenderer::kSortBins);
            ++histogram[capture.keys[j]];
            ASSERT_TRUE(keyOfSlot.emplace(capture.queue[j], capture.keys[j]).second)
                << "slot twice in the queue: iteration " << iteration << ", entry " << j << " of "
                << n;
        }
        EXPECT_EQ(histogram, capture.counts) << iteration;
        // A permutation of the queue ...
        std::vector<uint32_t> a = capture.queue, b = capture.sorted;
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        ASSERT_EQ(a, b) << iteration;
        // ... whose bins are contiguous, in bin order, each as long as its count.
        uint32_t start = 0;
        for (uint32_t bin = 0; bin < WavefrontRenderer::kSortBins; ++bin) {
            for (uint32_t j = start; j < start + histogram[bin]; ++j) {
                ASSERT_EQ(keyOfSlot.at(capture.sorted[j]), bin)
                    << "iteration " << iteration << ", entry " << j;
            }
            start += histogram[bin];
        }
        for (uint32_t bin = 0; bin < WavefrontRenderer::kSortBins; ++bin)
            binsSeen[bin] += histogram[bin];
    }
    // The captures between them sorted most of the bins (the scene has them all).
    EXPECT_GE(std::count_if(binsSeen.begin(), binsSeen.end(), [](uint32_t c) { return c > 0; }), 6);
}

TEST_P(MaterialSort, ManyMaterialsMatchTheMegakernel) {
    const Scene scene = MaterialsScene();
    const RenderResult w =
        RenderWavefront(scene, Settings(24, 64, 3, GetParam(), 3000), gpu::kMaterialSortBin);
    const RenderResult m = RenderMegakernel(scene, Settings(24, 64, 2002, GetParam()));
    ExpectStatisticallyEqual(w, m);
    ExpectExactSpp(w.film, 64);
}

INSTANTIATE_TEST_SUITE_P(Compaction, MaterialSort,
                         ::testing::Values(gpu::kCompactionAtomic, gpu::kCompactionSubgroup,
                                           gpu::kCompactionScan),
                         [](const ::testing::TestParamInfo<uint32_t>& info) {
                             return std::string(CompactionName(info.param));
                         });

TEST(MaterialSortBins, EveryBinSeesPathsAndTheyAddUpToThePathsExtended) {
    // One wave (every sample in flight at once), so pathsPerIteration covers every iteration.
    std::array<uint64_t, WavefrontRenderer::kSortBins> bins{};
    const RenderResult r =
        RenderWavefront(MaterialsScene(), Settings(32, 8, 4, gpu::kCompactionSubgroup),
                        gpu::kMaterialSortBin, nullptr, &bins);
    for (uint32_t b = 0; b < WavefrontRenderer::kSortBins; ++b)
        EXPECT_GT(bins[b], 0u) << MaterialBinName(b);
    EXPECT_EQ(std::accumulate(bins.begin(), bins.end(), uint64_t(0)),
              std::accumulate(r.stats.pathsPerIteration.begin(), r.stats.pathsPerIteration.end(),
                              uint64_t(0)));
    // The sort's scatter was timed as its own stage.
    if (vk::DefaultContext().TimestampValidBits() > 0) {
        EXPECT_EQ(r.stats.stageSeconds[2].first, "sort");
        EXPECT_GT(r.stats.stageSeconds[2].second, 0.0);
    }
    // Without the sort the totals stay zero.
    std::array<uint64_t, WavefrontRenderer::kSortBins> none{};
    RenderWavefront(MaterialsScene(), Settings(8, 1, 4, gpu::kCompactionSubgroup),
                    gpu::kMaterialSortOff, nullptr, &none);
    EXPECT_EQ(std::accumulate(none.begin(), none.end(), uint64_t(0)), 0u);
}

TEST(MaterialSortBins, RefusesCompactionNoneAndUnknownModes) {
    EXPECT_THROW(RenderWavefront(SampleScene(), Settings(4, 1, 0, gpu::kCompactionNone),
                                 gpu::kMaterialSortBin),
                 std::invalid_argument);
    EXPECT_THROW(RenderWavefront(SampleScene(), Settings(4, 1, 0, gpu::kCompactionSubgroup),
                                 gpu::kMaterialSortCount),
                 std::invalid_argument);
    uint32_t m = 7;
    EXPECT_TRUE(ParseMaterialSort("bin", &m));
    EXPECT_EQ(m, gpu::kMaterialSortBin);
    EXPECT_TRUE(ParseMaterialSort("off", &m));
    EXPECT_EQ(m, gpu::kMaterialSortOff);
    EXPECT_FALSE(ParseMaterialSort("thrust", &m));
}

}  // namespace
}  // namespace aperture
