// --adaptive on the default Vulkan device (lavapipe in CI): the budget is spent exactly, the
// counts are the pilot's (AllocateAdaptiveSamples of a plain render of the pilot's samples),
// the image holds the samples after the pilot only, and its mean is right in a closed furnace.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "tracer/model/gpu_scene.h"
#include "tracer/render/film.h"
#include "tracer/renderers/megakernel/adaptive_sampling.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/render_test_util.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;
using testing::RenderAndReadBack;
using testing::RenderResult;

// A unit-radiance emitting sphere around a diffuse sphere of albedo 0.5 at depth 1: a pixel
// on the object has the exact value 0.5 and a noisy estimate. At 32x32 with fovy 60 the
// object is a disc of radius 10 pixels in the middle, so the four corner tiles (8x8) see the
// emitter alone, exactly 1 in every sample.
std::string FurnaceScene(float fovy) {
    return MaterialBlock(0, "1 1 1", 0, 0, 0, 1) + MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0) +
           CameraBlock(32, fovy, "0 0 3", "0 0 -1") +
           ObjectBlock(0, "sphere", 0, "0 0.5 0", "0 0 0", "20 20 20") +
           ObjectBlock(1, "sphere", 1, "0 0 0", "0 0 0", "2 2 2");
}

RenderSettings Settings(int res, int64_t spp, bool adaptive) {
    return {.width = res,
            .height = res,
            .spp = spp,
            .seed = 3,
            .maxDepth = 1,
            .targetBatchSeconds = 0.05,
            .adaptive = adaptive};
}

RenderResult Render(const Scene& scene, const RenderSettings& s) {
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    return RenderAndReadBack(tracer, scene, s);
}

TEST(AdaptiveRender, SpendsTheBudgetAndTheImageHoldsOnlyTheSamplesAfterThePilot) {
    const Scene scene = ParseSceneText(FurnaceScene(60.0f), "adaptive.txt", ".");
    const RenderSettings s = Settings(32, 64, true);
    const RenderResult r = Render(scene, s);
    const int64_t pilot = AdaptivePilotSpp(s.spp);
    ASSERT_EQ(pilot, 4);
    EXPECT_EQ(r.film.spp, s.spp);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    double inImage = 0.0;
    for (const glm::vec4& p : r.film.sum)
        inImage += p.a;
    EXPECT_EQ(inImage, double(s.spp - pilot) * 1024.0);
    // Every sample drawn, the pilot's too, ends one path: the histogram counts them all.
    const uint64_t paths = std::accumulate(r.stats.pathLengthHistogram.begin(),
                                           r.stats.pathLengthHistogram.end(), uint64_t(0));
    EXPECT_EQ(paths, uint64_t(s.spp) * 1024u);
    EXPECT_EQ(r.stats.adaptive.pilotSpp, pilot);
    EXPECT_LT(r.stats.adaptive.minCount, r.stats.adaptive.maxCount);  // it did adapt
}

TEST(AdaptiveRender, CountsAreThePilotsAndTheConstantEmitterGetsTheFloor) {
    const Scene scene = ParseSceneText(FurnaceScene(60.0f), "adaptive.txt", ".");
    const RenderSettings s = Settings(32, 64, true);
    const RenderResult adaptive = Render(scene, s);
    // The pilot is sample indices [0, 4): a plain render of 4 spp with the same seed.
    const int64_t pilot = AdaptivePilotSpp(s.spp);
    const RenderResult plain = Render(scene, Settings(32, pilot, false));
    const std::vector<uint32_t> expected = AllocateAdaptiveSamples(plain.film, s.spp - pilot);
    for (size_t i = 0; i < expected.size(); ++i)
        ASSERT_EQ(adaptive.film.sum[i].a, float(expected[i])) << "pixel " << i;
    const uint32_t floor =
        uint32_t(std::ceil(AdaptiveBounds{}.floorFraction * double(s.spp - pilot)));
    for (int corner : {0, 31, 31 * 32, 1023})  // their tiles see only the emitter
        EXPECT_EQ(adaptive.film.sum[corner].a, float(floor)) << corner;
    const int centre = 16 * 32 + 16;  // its tile sees the noisy object
    EXPECT_GT(adaptive.film.sum[centre].a, float(s.spp - pilot));
}

TEST(AdaptiveRender, APixelsSumsAreThoseOfItsSamplesAfterThePilot) {
    // Bitwise: a pixel given n samples holds exactly the plain render of indices
    // [pilot, pilot + n), so no pilot sample reaches the image and each index is drawn once.
    const Scene scene = ParseSceneText(FurnaceScene(60.0f), "adaptive.txt", ".");
    const RenderResult adaptive = Render(scene, Settings(32, 64, true));
    const uint32_t n = adaptive.stats.adaptive.medianCount;
    RenderSettings rest = Settings(32, n, false);
    rest.firstSample = AdaptivePilotSpp(64);
    const RenderResult plain = Render(scene, rest);
    int compared = 0;
    for (size_t i = 0; i < plain.film.sum.size(); ++i) {
        if (adaptive.film.sum[i].a != float(n))
            continue;
        ++compared;
        EXPECT_EQ(std::memcmp(&adaptive.film.sum[i], &plain.film.sum[i], sizeof(glm::vec4)), 0);
        EXPECT_EQ(std::memcmp(&adaptive.film.sumSq[i], &plain.film.sumSq[i], sizeof(glm::vec4)), 0);
    }
    EXPECT_GT(compared, 0);
}

TEST(AdaptiveRender, FurnaceMeanIsTheAlbedoWithinItsStandardError) {
    // Every pixel on the object, so every pixel's value is 0.5; the counts vary with the
    // pilot's noise, which is where reusing the pilot would bias the mean.
    const Scene scene = ParseSceneText(FurnaceScene(5.0f), "adaptive.txt", ".");
    const RenderResult r = Render(scene, Settings(32, 128, true));
    ASSERT_LT(r.stats.adaptive.minCount, r.stats.adaptive.maxCount);
    const ImageRGB m = FilmMean(r.film);
    const ImageRGB v = FilmVarianceOfMean(r.film);  // s^2 / n with each pixel's own n
    double sum = 0.0, var = 0.0;
    for (size_t i = 0; i < m.rgb.size(); ++i) {
        sum += m.rgb[i];
        var += v.rgb[i];
    }
    const double n = double(m.rgb.size());
    const double mean = sum / n, se = std::sqrt(var) / n;
    EXPECT_GT(se, 0.0);
    EXPECT_NEAR(mean, 0.5, 4.0 * se + 1e-4) << "standard error " << se;
}

TEST(AdaptiveRender, RegenerationGivesTheSameBits) {
    const Scene scene = ParseSceneText(FurnaceScene(60.0f), "adaptive.txt", ".");
    RenderSettings s = Settings(32, 32, true);
    s.maxDepth = 4;
    s.regenerate = RegenerateChoice::On;
    const RenderResult on = Render(scene, s);
    s.regenerate = RegenerateChoice::Off;
    const RenderResult off = Render(scene, s);
    ASSERT_EQ(on.film.sum.size(), off.film.sum.size());
    EXPECT_EQ(std::memcmp(on.film.sum.data(), off.film.sum.data(), on.film.sum.size() * 16), 0);
    EXPECT_EQ(std::memcmp(on.film.sumSq.data(), off.film.sumSq.data(), on.film.sum.size() * 16), 0);
}

TEST(AdaptiveRender, TooFewSamplesOrATimeLimitAreErrors) {
    const Scene scene = ParseSceneText(FurnaceScene(60.0f), "adaptive.txt", ".");
    EXPECT_THROW(Render(scene, Settings(8, kMinAdaptiveSpp - 1, true)), std::invalid_argument);
    RenderSettings limited = Settings(8, 64, true);
    limited.timeLimit = 10.0;
    EXPECT_THROW(Render(scene, limited), std::invalid_argument);
}

}  // namespace
}  // namespace aperture
