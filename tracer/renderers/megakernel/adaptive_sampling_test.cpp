// The allocation of --adaptive (adaptive_sampling.h) on pilots made up here: the budget is
// spent exactly, within the bounds, in proportion to the pilot's relative deviation.
#include "tracer/renderers/megakernel/adaptive_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace aperture {
namespace {

// A pilot of n samples per pixel whose pixel i has mean mean[i] and sample variance var[i]
// in every channel (the sums that give exactly those).
FilmSums Pilot(const std::vector<double>& mean, const std::vector<double>& var, double n) {
    FilmSums f{.width = int(mean.size()), .height = 1, .spp = int64_t(n)};
    for (size_t i = 0; i < mean.size(); ++i) {
        const float s = float(n * mean[i]);
        const float sq = float(var[i] * (n - 1.0) + n * mean[i] * mean[i]);
        f.sum.push_back({s, s, s, float(n)});
        f.sumSq.push_back({sq, sq, sq, 0.0f});
    }
    return f;
}

int64_t Total(const std::vector<uint32_t>& c) {
    return std::accumulate(c.begin(), c.end(), int64_t(0));
}

TEST(AdaptivePilot, ASixteenthBetweenItsBounds) {
    EXPECT_EQ(AdaptivePilotSpp(3), 0);  // below kMinAdaptiveSpp: no split
    EXPECT_EQ(AdaptivePilotSpp(4), 2);  // half, so that half is left
    EXPECT_EQ(AdaptivePilotSpp(6), 3);
    EXPECT_EQ(AdaptivePilotSpp(16), 4);
    EXPECT_EQ(AdaptivePilotSpp(64), 4);
    EXPECT_EQ(AdaptivePilotSpp(256), 16);
    EXPECT_EQ(AdaptivePilotSpp(512), 32);
    EXPECT_EQ(AdaptivePilotSpp(4096), 32);
    EXPECT_EQ(AdaptivePilotSpp(int64_t(1) << 31), 32);
}

TEST(AdaptiveAllocation, SpendsTheBudgetExactlyWithinTheBounds) {
    std::mt19937 rng(5);
    std::lognormal_distribution<double> spread(0.0, 2.0);
    for (int64_t rest : {1, 3, 7, 56, 960}) {
        std::vector<double> mean, var;
        for (int i = 0; i < 997; ++i) {  // a prime: no even split
            mean.push_back(spread(rng) * 0.1);
            var.push_back(i % 5 == 0 ? 0.0 : spread(rng));
        }
        const std::vector<uint32_t> c = AllocateAdaptiveSamples(Pilot(mean, var, 8), rest);
        ASSERT_EQ(c.size(), mean.size());
        EXPECT_EQ(Total(c), rest * int64_t(mean.size())) << rest;
        const AdaptiveBounds b;
        const uint32_t lo = uint32_t(std::ceil(std::max(1.0, b.floorFraction * double(rest))));
        const uint32_t hi = uint32_t(std::floor(b.capFactor * double(rest)));
        for (uint32_t n : c) {
            ASSERT_GE(n, lo) << rest;
            ASSERT_LE(n, hi) << rest;
        }
        EXPECT_EQ(c, AllocateAdaptiveSamples(Pilot(mean, var, 8), rest));  // deterministic
    }
}

TEST(AdaptiveAllocation, CountsFollowTheRelativeDeviation) {
    // Pixels 0-9 see a constant emitter (no variance): the floor. Pixels 10-19 and 20-29 have
    // relative variances 1 and 9 (the relMSE metric's epsilon is kept off by bright means):
    // counts in the ratio of the deviations, 1 : 3.
    std::vector<double> mean(30, 10.0), var(30, 0.0);
    for (int i = 10; i < 20; ++i)
        var[i] = 100.0 + 0.01;  // relative variance per channel (var / (mean^2 + eps)) ~ 1
    for (int i = 20; i < 30; ++i)
        var[i] = 9.0 * (100.0 + 0.01);
    const int64_t rest = 40;
    const std::vector<uint32_t> c =
        AllocateAdaptiveSamples(Pilot(mean, var, 16), rest, {.tile = 1});
    EXPECT_EQ(Total(c), rest * 30);
    for (int i = 0; i < 10; ++i)
        EXPECT_EQ(c[i], 10u) << i;  // floorFraction 0.25 x 40
    // The other 1100 samples: 275 per unit of deviation, 10 pixels of 1 and 10 of 3.
    for (int i = 10; i < 20; ++i)
        EXPECT_NEAR(c[i], 27.5, 0.5) << i;
    for (int i = 20; i < 30; ++i)
        EXPECT_NEAR(c[i], 82.5, 0.5) << i;
}

TEST(AdaptiveAllocation, TheCapHoldsAndItsExcessGoesToTheOthers) {
    // One pixel far noisier than the rest would take most of the budget; it stops at the cap.
    std::vector<double> mean(100, 1.0), var(100, 0.1);
    var[7] = 1e6;
    const std::vector<uint32_t> c = AllocateAdaptiveSamples(Pilot(mean, var, 8), 10, {.tile = 1});
    EXPECT_EQ(c[7], 40u);  // capFactor 4 x 10
    EXPECT_EQ(Total(c), 1000);
    for (int i = 0; i < 100; ++i) {
        if (i != 7)
            EXPECT_NEAR(c[i], 960.0 / 99.0, 1.0) << i;
    }
}

TEST(AdaptiveAllocation, NoVarianceAnywhereSpreadsEvenly) {
    const std::vector<uint32_t> c = AllocateAdaptiveSamples(
        Pilot(std::vector<double>(9, 2.0), std::vector<double>(9, 0.0), 8), 5);
    EXPECT_EQ(c, std::vector<uint32_t>(9, 5u));
}

TEST(AdaptiveAllocation, APixelWithoutAnEstimateGetsTheAverageWeight) {
    // Pixel 1's pilot kept one finite sample: no variance estimate. It weighs the mean of the
    // others' weights (0, w, w), 2w/3: of the 30 samples above pixel 0's floor of 2, 7.5 go
    // to it and 11.25 to each of pixels 2 and 3.
    FilmSums p = Pilot({1.0, 1.0, 1.0, 1.0}, {0.0, 1.0, 1.0, 1.0}, 8);
    p.sum[1].a = 1.0f;
    const std::vector<uint32_t> c = AllocateAdaptiveSamples(p, 8, {.tile = 1});
    EXPECT_EQ(c[0], 2u);
    EXPECT_NEAR(c[1], 7.5, 0.5);
    EXPECT_NEAR(c[2], 11.25, 1.0);
    EXPECT_NEAR(c[3], 11.25, 1.0);
    EXPECT_EQ(Total(c), 32);
}

TEST(AdaptiveAllocation, ATilesPixelsShareTheSquareRootOfItsMeanRelativeVariance) {
    // A 16x8 film, two 8x8 tiles. Left: one pixel of relative variance 64 x 3, the rest none
    // (mean 3 per pixel); right: 4 x 3 everywhere. Weights sqrt(3) : sqrt(12), 1 : 2.
    std::vector<double> mean(128, 10.0), var(128, 0.0);
    var[3 * 16 + 2] = 64.0 * 100.01;
    for (int y = 0; y < 8; ++y)
        for (int x = 8; x < 16; ++x)
            var[y * 16 + x] = 4.0 * 100.01;
    FilmSums p = Pilot(mean, var, 8);
    p.width = 16;
    p.height = 8;
    const std::vector<uint32_t> c = AllocateAdaptiveSamples(p, 30);
    EXPECT_EQ(Total(c), 30 * 128);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 16; ++x) {
            // 3840 samples = 64 (n + 2n): n = 20 on the left, 40 on the right (within one).
            EXPECT_NEAR(c[y * 16 + x], x < 8 ? 20.0 : 40.0, 1.0) << x << "," << y;
        }
    }
}

TEST(AdaptiveAllocation, SummaryIsMinMedianMax) {
    const AdaptiveStats s = SummarizeAdaptive(8, {5, 1, 9, 3, 7});
    EXPECT_EQ(s.pilotSpp, 8);
    EXPECT_EQ(s.minCount, 1u);
    EXPECT_EQ(s.medianCount, 5u);
    EXPECT_EQ(s.maxCount, 9u);
}

}  // namespace
}  // namespace aperture
