// Multi-device rendering on two logical devices (two VkDevices, two threads) of one physical
// device, lavapipe in CI: the total spp is exact, the merged film holds exactly the samples of
// a one-device render (equal up to float summation order), the image is statistically equal
// to an independent one-device render, the deterministic schedule is bitwise reproducible and
// equal to an ordered merge of the grid's chunks, and --devices lists are checked.
#include "tracer/renderers/multi_device/device_scheduler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "tracer/render/film.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/nan_scene.h"
#include "tracer/testing/test_scenes.h"
#include "validation/image_compare.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

constexpr int kRes = 16;

// The default test device (APERTURE_DEVICE when it is an index, else the first CPU device,
// else device 0), opened twice.
uint32_t TestDeviceIndex() {
    if (const char* env = std::getenv("APERTURE_DEVICE");
        env && *env && std::strspn(env, "0123456789") == std::strlen(env)) {
        return uint32_t(std::atoi(env));
    }
    for (const vk::DeviceInfo& d : vk::ListDevices()) {
        if (d.type == VK_PHYSICAL_DEVICE_TYPE_CPU)
            return d.index;
    }
    return 0;
}

// A closed diffuse room with a small light: multiple bounces, Russian roulette, NEE.
struct Fixture {
    std::vector<std::unique_ptr<vk::Context>> contexts;
    Scene scene;
    GpuSceneData gpu;
    CameraBasis camera;
    std::unique_ptr<DeviceScheduler> pair;
    std::unique_ptr<MegakernelRenderer> single;  // on the first context

    Fixture() {
        const uint32_t index = TestDeviceIndex();
        contexts = CreateDeviceContexts({index, index}, false);
        scene = ParseSceneText(MaterialBlock(0, "0.7 0.6 0.5", 0, 0, 0, 0) +
                                   MaterialBlock(1, "1 1 1", 0, 0, 0, 5) +
                                   MaterialBlock(2, "0.2 0.5 0.8", 0, 0, 0, 0) +
                                   CameraBlock(kRes, 40.0f, "0 0 2", "0 0 -1") +
                                   ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "8 8 8") +
                                   ObjectBlock(1, "cube", 1, "0 2.5 -1", "0 0 0", "1 0.2 1") +
                                   ObjectBlock(2, "sphere", 2, "0.5 -0.5 -1", "0 0 0", "1 1 1"),
                               "multi.txt", ".");
        gpu = BuildGpuScene(scene, 0);
        camera = ComputeCameraBasis(scene.camera, 0, kRes, kRes);
        pair = std::make_unique<DeviceScheduler>(
            std::vector<vk::Context*>{contexts[0].get(), contexts[1].get()}, gpu,
            [](vk::Context& ctx, const GpuSceneData& s) {
                return std::make_unique<MegakernelRenderer>(ctx, s);
            });
        single = std::make_unique<MegakernelRenderer>(*contexts[0], gpu);
    }
};

Fixture& F() {
    static Fixture f;
    return f;
}

RenderSettings Settings(int64_t spp, uint32_t seed, double batchSeconds = 1e-4) {
    return RenderSettings{.width = kRes,
                          .height = kRes,
                          .spp = spp,
                          .seed = seed,
                          .maxDepth = 8,
                          .targetBatchSeconds = batchSeconds};
}

FilmSums RenderOne(const RenderSettings& s, RenderStats* stats = nullptr) {
    return F().single->Render(s, F().camera, {}, nullptr, stats);
}

MultiDeviceResult RenderPair(const RenderSettings& s, const MultiDeviceSettings& m = {}) {
    return F().pair->Schedule(s, m, F().camera, {}, nullptr);
}

bool SameBits(const FilmSums& a, const FilmSums& b) {
    return a.sum.size() == b.sum.size() &&
           std::memcmp(a.sum.data(), b.sum.data(), a.sum.size() * sizeof(glm::vec4)) == 0 &&
           std::memcmp(a.sumSq.data(), b.sumSq.data(), a.sumSq.size() * sizeof(glm::vec4)) == 0;
}

validation::Estimate EstimateOf(const FilmSums& film) {
    return {.mean = FilmMean(film),
            .varianceOfMean = FilmVarianceOfMean(film),
            .samplesPerPixel = double(film.spp)};
}

TEST(ResolveDeviceList, AcceptsIndicesRepeatsAndAll) {
    const std::vector<vk::DeviceInfo> devices = {
        {.index = 0, .name = "llvmpipe", .type = VK_PHYSICAL_DEVICE_TYPE_CPU},
        {.index = 1, .name = "H100 a", .type = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU},
        {.index = 2, .name = "H100 b", .type = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU}};
    EXPECT_EQ(ResolveDeviceList("0,0", devices), (std::vector<uint32_t>{0, 0}));
    EXPECT_EQ(ResolveDeviceList("2,1", devices), (std::vector<uint32_t>{2, 1}));
    EXPECT_EQ(ResolveDeviceList("all", devices), (std::vector<uint32_t>{1, 2}));  // GPUs only
    EXPECT_EQ(ResolveDeviceList("all", {devices[0]}),
              (std::vector<uint32_t>{0}));  // no GPU: the CPU
}

TEST(ResolveDeviceList, OutOfRangeIndexNamesItAndTheDevices) {
    const std::vector<vk::DeviceInfo> devices = {{.index = 0,
                                                  .name = "llvmpipe (LLVM 15.0.6, 256 bits)",
                                                  .type = VK_PHYSICAL_DEVICE_TYPE_CPU}};
    try {
        ResolveDeviceList("0,3", devices);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("device index 3 is out of range"), std::string::npos) << m;
        EXPECT_NE(m.find("0: llvmpipe (LLVM 15.0.6, 256 bits)"), std::string::npos) << m;
    }
}

TEST(ResolveDeviceList, RejectsMalformedLists) {
    const std::vector<vk::DeviceInfo> devices = {{.index = 0, .name = "llvmpipe"},
                                                 {.index = 1, .name = "gpu"}};
    for (const std::string bad : {"", "0,", ",1", "0,,1", "x", "-1", "0;1", "1 ", "ALL"}) {
        EXPECT_THROW(ResolveDeviceList(bad, devices), std::runtime_error) << "'" << bad << "'";
    }
    try {
        ResolveDeviceList("0,gpu", devices);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("'gpu'"), std::string::npos) << e.what();
    }
}

TEST(MultiDevice, TotalIsExactAndTheSamplesAreThoseOfOneDevice) {
    // Tiny chunks: many hand-outs to both devices, boundaries at timing-dependent places.
    const int64_t spp = 97;
    const MultiDeviceResult m = RenderPair(Settings(spp, 11));
    RenderStats oneStats;
    const FilmSums one = RenderOne(Settings(spp, 11, 0.2), &oneStats);
    ASSERT_EQ(m.film.spp, spp);
    ASSERT_EQ(m.devices.size(), 2u);
    EXPECT_EQ(m.devices[0].spp + m.devices[1].spp, spp);
    EXPECT_GT(m.devices[0].chunks, 0);
    EXPECT_GT(m.devices[1].chunks, 0);
    EXPECT_GT(m.devices[0].chunks + m.devices[1].chunks, 2);
    EXPECT_EQ(m.schedule, "dynamic");
    EXPECT_EQ(m.stats.rays, oneStats.rays);  // the same paths, counted once each
    EXPECT_EQ(m.devices[0].rays + m.devices[1].rays, oneStats.rays);
    // Same sample indices, so the same samples: only the float summation order differs
    // (<= 97 * 2^-24 relative), while a missing or doubled sample would move a sum by ~1/97.
    for (size_t i = 0; i < one.sum.size(); ++i) {
        EXPECT_EQ(m.film.sum[i].a, one.sum[i].a) << "pixel " << i;
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(m.film.sum[i][c], one.sum[i][c], 2e-5 * std::abs(one.sum[i][c]) + 1e-7)
                << "pixel " << i;
            EXPECT_NEAR(m.film.sumSq[i][c], one.sumSq[i][c],
                        2e-5 * std::abs(one.sumSq[i][c]) + 1e-7)
                << "pixel " << i;
        }
    }
}

// GPU seconds (timestamp queries) are the devices' summed: more than nothing, and no more than
// the devices could have been busy side by side, wall seconds x device count.
TEST(MultiDevice, GpuSecondsAreTheDevicesTimestampsSummed) {
    for (const bool deterministic : {false, true}) {
        const MultiDeviceResult m = RenderPair(Settings(24, 5), {.deterministic = deterministic});
        ASSERT_EQ(m.film.spp, 24);
        EXPECT_GT(m.stats.gpuSeconds, 0.0) << "deterministic " << deterministic;
        EXPECT_LE(m.stats.gpuSeconds, m.stats.seconds * double(m.devices.size()))
            << "deterministic " << deterministic;
    }
}

TEST(MultiDevice, NonFiniteSamplesAreCountedOnceAcrossDevicesEvenWithTinyChunks) {
    // The left wall's emission is NaN (nan_scene.h): every sample of the left half is NaN, so
    // the merged count is exact only if each sample index ran once, on one device.
    const Scene scene = testing::SplitWallsScene(kRes);
    const GpuSceneData gpu = testing::NanLeftWall(scene);
    DeviceScheduler pair({F().contexts[0].get(), F().contexts[1].get()}, gpu,
                         [](vk::Context& ctx, const GpuSceneData& s) {
                             return std::make_unique<MegakernelRenderer>(ctx, s);
                         });
    const MultiDeviceResult m = pair.Schedule(
        Settings(100, 3), {}, ComputeCameraBasis(scene.camera, 0, kRes, kRes), {}, nullptr);
    EXPECT_EQ(m.film.spp, 100);
    EXPECT_GT(m.devices[0].chunks + m.devices[1].chunks, 2);
    EXPECT_EQ(m.stats.nonFiniteSamples, uint64_t(kRes / 2 * kRes * 100));
    for (int i = 0; i < kRes * kRes; ++i) {
        ASSERT_EQ(m.film.sum[i], i % kRes < kRes / 2 ? glm::vec4(0.0f) : glm::vec4(50, 50, 50, 100))
            << "pixel " << i;
    }
}

TEST(MultiDevice, RefusesAdaptiveSampling) {
    RenderSettings s = Settings(16, 3);
    s.adaptive = true;
    EXPECT_THROW(RenderPair(s), std::invalid_argument);
}

TEST(MultiDevice, ImageIsStatisticallyEqualToAnIndependentOneDeviceRender) {
    const int64_t spp = 256;
    const MultiDeviceResult m = RenderPair(Settings(spp, 21, 2e-3));
    const FilmSums one = RenderOne(Settings(spp, 22, 0.2));
    const validation::PixelTestResult r =
        validation::PixelTest(EstimateOf(m.film), EstimateOf(one));
    EXPECT_TRUE(r.passed) << validation::Describe(r);
}

TEST(MultiDevice, DeterministicScheduleIsBitwiseReproducibleAndAnOrderedMergeOfItsGrid) {
    const int64_t spp = 82, chunk = 10;  // 8 chunks of 10 and one of 2
    const MultiDeviceSettings det{.deterministic = true, .chunkSpp = chunk};
    const MultiDeviceResult a = RenderPair(Settings(spp, 5), det);
    const MultiDeviceResult b = RenderPair(Settings(spp, 5, 0.5), det);  // other timing
    MultiDeviceSettings roundRobin = det;
    roundRobin.staticAssignment = true;
    const MultiDeviceResult c = RenderPair(Settings(spp, 5), roundRobin);
    EXPECT_EQ(a.schedule, "deterministic");
    EXPECT_EQ(c.schedule, "deterministic-static");
    EXPECT_EQ(a.film.spp, spp);
    EXPECT_EQ(c.devices[0].chunks, 5);  // chunks 0, 2, 4, 6, 8
    EXPECT_EQ(c.devices[1].chunks, 4);
    EXPECT_TRUE(SameBits(a.film, b.film));
    EXPECT_TRUE(SameBits(a.film, c.film));

    // The oracle: one device renders each chunk of the grid; sums added in chunk order in double.
    std::vector<glm::dvec4> sum(kRes * kRes, glm::dvec4(0.0)), sumSq(kRes * kRes, glm::dvec4(0.0));
    for (int64_t first = 0; first < spp; first += chunk) {
        RenderSettings s = Settings(std::min(chunk, spp - first), 5, 0.2);
        s.firstSample = first;
        const FilmSums part = RenderOne(s);
        for (size_t i = 0; i < sum.size(); ++i) {
            sum[i] += glm::dvec4(part.sum[i]);
            sumSq[i] += glm::dvec4(part.sumSq[i]);
        }
    }
    FilmSums oracle = a.film;
    for (size_t i = 0; i < sum.size(); ++i) {
        oracle.sum[i] = glm::vec4(sum[i]);
        oracle.sumSq[i] = glm::vec4(sumSq[i]);
    }
    EXPECT_TRUE(SameBits(a.film, oracle));

    // One chunk of the whole budget is exactly a plain one-device render.
    const MultiDeviceResult whole =
        RenderPair(Settings(spp, 5), {.deterministic = true, .chunkSpp = spp});
    EXPECT_TRUE(SameBits(whole.film, RenderOne(Settings(spp, 5, 0.2))));
    // The grid is part of the result: another chunk size sums in another order.
    EXPECT_FALSE(SameBits(
        a.film, RenderPair(Settings(spp, 5), {.deterministic = true, .chunkSpp = 9}).film));
}

TEST(MultiDevice, TimeLimitAndStopEndTheRenderWithAnExactCount) {
    std::atomic<bool> stop{true};
    const MultiDeviceResult stopped =
        F().pair->Schedule(Settings(64, 1), {}, F().camera, {}, &stop);
    EXPECT_EQ(stopped.film.spp, 0);

    RenderSettings s = Settings(int64_t(1) << 30, 1, 0.02);
    s.timeLimit = 0.4;
    int64_t lastProgress = 0;
    const MultiDeviceResult m = F().pair->Schedule(
        s, {}, F().camera,
        [&](int64_t done, double) { lastProgress = std::max(lastProgress, done); }, nullptr);
    EXPECT_LT(m.stats.seconds, 3.0);
    EXPECT_GT(m.film.spp, 0);
    EXPECT_EQ(m.devices[0].spp + m.devices[1].spp, m.film.spp);
    EXPECT_EQ(lastProgress, m.film.spp);
    for (const glm::vec4& p : m.film.sum)
        ASSERT_EQ(p.a, float(m.film.spp));  // every pixel, every sample
}

// The scheduler runs any renderer: the wavefront on two logical devices, deterministic, gives
// the bits of the same chunk grid on one device, and the one-device wavefront's samples.
TEST(DeviceScheduler, RunsTheWavefrontOnSeveralDevices) {
    const auto wavefront = [](vk::Context& ctx, const GpuSceneData& s) {
        return std::make_unique<WavefrontRenderer>(ctx, s);
    };
    DeviceScheduler pair({F().contexts[0].get(), F().contexts[1].get()}, F().gpu, wavefront);
    DeviceScheduler one({F().contexts[0].get()}, F().gpu, wavefront);
    EXPECT_EQ(pair.Kind(), RendererKind::Wavefront);
    const MultiDeviceSettings grid{.deterministic = true, .chunkSpp = 4};
    const RenderSettings s = Settings(16, 3);
    const MultiDeviceResult two = pair.Schedule(s, grid, F().camera, {}, nullptr);
    const MultiDeviceResult single = one.Schedule(s, grid, F().camera, {}, nullptr);
    EXPECT_EQ(two.film.spp, 16);
    EXPECT_TRUE(SameBits(two.film, single.film));
    WavefrontRenderer direct(*F().contexts[0], F().gpu);
    const FilmSums film = direct.Render(s, F().camera, {}, nullptr, nullptr);
    // Chunks merge in another float order than one render's batches: equal to rounding.
    ASSERT_EQ(film.sum.size(), two.film.sum.size());
    for (size_t i = 0; i < film.sum.size(); ++i) {
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(film.sum[i][c], two.film.sum[i][c], 1e-4f * (1.0f + film.sum[i][c]));
    }
}

}  // namespace
}  // namespace aperture
