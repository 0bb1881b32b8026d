// The traffic model's bytes, by hand from the kernels' loads and stores.
#include "tracer/renderers/wavefront/wavefront_traffic.h"

#include <gtest/gtest.h>

#include "shaders/shared/gpu_types.h"
#include "tracer/renderers/wavefront/wf_types.h"

namespace aperture {
namespace {

enum { kGenerate, kExtend, kSort, kShade, kCompact, kAccumulate };

TEST(WavefrontTraffic, SubgroupAppendMovesTheStateOncePerVertex) {
    const WavefrontWork work{
        .samples = 10, .extended = 30, .slotIterations = 1000, .pixelBatches = 5};
    const auto bytes = WavefrontStageBytes({.compaction = gpu::kCompactionSubgroup}, work);
    // generate: free slot 4 + StorePath 68 + info 16 + radiance 16 + queue 4 = 104 - 4 (info.y
    // is part of the whole info) = 104 per sample.
    EXPECT_DOUBLE_EQ(bytes[kGenerate], 10 * 104.0);
    // extend: queue 4, origin and direction 32, direction.w 4, info.zw 8.
    EXPECT_DOUBLE_EQ(bytes[kExtend], 30 * 48.0);
    EXPECT_DOUBLE_EQ(bytes[kSort], 0.0);
    // shade: queue 4, six vec4 read 96, StorePath 68, radiance 16, the append 4.
    EXPECT_DOUBLE_EQ(bytes[kShade], 30 * 188.0);
    EXPECT_DOUBLE_EQ(bytes[kCompact], 0.0);  // inside shade
    EXPECT_DOUBLE_EQ(bytes[kAccumulate], 10 * 16.0 + 5 * 64.0);
}

TEST(WavefrontTraffic, NoCompactionReadsEverySlotsFlagInEachKernel) {
    const WavefrontWork work{.samples = 10, .extended = 30, .slotIterations = 1000};
    const auto none = WavefrontStageBytes({.compaction = gpu::kCompactionNone}, work);
    const auto subgroup = WavefrontStageBytes({.compaction = gpu::kCompactionSubgroup}, work);
    for (int stage : {kGenerate, kExtend, kShade})
        EXPECT_DOUBLE_EQ(none[stage] - subgroup[stage], 4000.0) << stage;
    EXPECT_DOUBLE_EQ(none[kCompact], 4000.0);
}

TEST(WavefrontTraffic, ScanSortMeshesAndMotionAddTheirBuffers) {
    const WavefrontWork work{.samples = 1, .extended = 100, .slotIterations = 1000};
    const auto plain = WavefrontStageBytes({.compaction = gpu::kCompactionScan}, work);
    EXPECT_DOUBLE_EQ(plain[kCompact], 1000 * 12.0);  // over every slot: two flag reads, a write
    const auto all = WavefrontStageBytes(
        {.compaction = gpu::kCompactionScan, .sorted = true, .meshes = true, .motionBlur = true},
        work);
    EXPECT_DOUBLE_EQ(all[kExtend] - plain[kExtend], 100 * (8.0 + 4.0 + 8.0));
    EXPECT_DOUBLE_EQ(all[kShade] - plain[kShade], 100 * 8.0);
    EXPECT_DOUBLE_EQ(all[kSort], 100 * 12.0);
}

}  // namespace
}  // namespace aperture
