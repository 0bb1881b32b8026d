// The batch loop's arithmetic (batching.h) on exact values (binary fractions): no device.
#include "tracer/render/batching.h"

#include <gtest/gtest.h>

namespace aperture {
namespace {

// 4 spp done in 2 s: 0.5 s a sample; the loop would take 8 next.
TEST(BatchWithinTimeLimit, TakesTheWholeSamplesThatFitInTheTimeLeft) {
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 2.0, 3.25), 2);  // 1.25 s left: 2.5 samples' worth
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 2.0, 3.5), 3);   // 1.5 s left: exactly 3
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 2.0, 5.75), 7);  // 3.75 s left: 7.5
}

TEST(BatchWithinTimeLimit, NeverMoreThanTheLoopAsksNorFewerThanOne) {
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 2.0, 100.0), 8);  // 196 samples' worth left
    EXPECT_EQ(BatchWithinTimeLimit(1, 4, 2.0, 3.25), 1);   // 2.5 batches' worth of 1 spp left
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 2.0, 2.125), 1);  // a quarter of a sample left
}

TEST(BatchWithinTimeLimit, ALimitReachedOrPassedEndsTheRender) {
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 3.25, 3.25), 0);
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 4.0, 3.25), 0);
    EXPECT_EQ(BatchWithinTimeLimit(8, 0, 1.0, 0.5), 0);  // even before the first batch
}

TEST(BatchWithinTimeLimit, NoLimitOrNoSpeedYetLeavesTheBatchAsIs) {
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 1e6, 0.0), 8);   // 0: no limit
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 1e6, -1.0), 8);  // negative: no limit either
    EXPECT_EQ(BatchWithinTimeLimit(8, 0, 0.5, 1.0), 8);   // no batch has run: no speed known
    EXPECT_EQ(BatchWithinTimeLimit(8, 4, 0.0, 1.0), 8);   // the clock has not moved: +inf fits
}

TEST(NextBatchSize, TowardsTheTargetAtMostTwiceTheLastWithinTheCap) {
    // 4 spp in 0.125 s: 1/32 s a sample.
    EXPECT_EQ(NextBatchSize(0.5, 0.125, 4, 1000), 8);      // 16 would fit; twice the last is 8
    EXPECT_EQ(NextBatchSize(0.09375, 0.125, 4, 1000), 3);  // 3 samples' worth
    EXPECT_EQ(NextBatchSize(0.5, 0.125, 4, 6), 6);         // the cap
    EXPECT_EQ(NextBatchSize(0.001, 0.125, 4, 1000), 1);    // under one sample: still 1
}

// Left out, --batch-seconds is 0.2 s on GPUs (well under a display watchdog) and 1 s on CPU
// devices (lavapipe pays a fixed cost per submit).
TEST(DefaultBatchSeconds, LongerOnCpuDevices) {
    EXPECT_EQ(DefaultBatchSeconds(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU), 0.2);
    EXPECT_EQ(DefaultBatchSeconds(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU), 0.2);
    EXPECT_EQ(DefaultBatchSeconds(VK_PHYSICAL_DEVICE_TYPE_CPU), 1.0);
}

TEST(MaxBatchForRayCounter, KeepsTheBatchsRaysUnder2To32) {
    // 64x64 pixels at depth 8: 4096 * (2 * 8 + 2) = 73728 rays a sample; (2^32 - 1) / 73728.
    EXPECT_EQ(MaxBatchForRayCounter(64 * 64, 8), 58254);
    EXPECT_EQ(MaxBatchForRayCounter(800 * 800, 8), 372);
    EXPECT_EQ(MaxBatchForRayCounter(uint64_t(1) << 32, 0), 1);  // not even one sample fits: 1
}

}  // namespace
}  // namespace aperture
