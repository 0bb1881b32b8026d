#include "tracer/render/batch_loop.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "tracer/vk/context.h"

namespace aperture {
namespace {

struct LoopRun {
    int64_t done = 0;
    std::vector<std::pair<int64_t, int64_t>> batches;  // (first, count)
    RenderStats stats;
};

LoopRun RunLoop(const RenderSettings& s, int64_t maxBatch, const std::atomic<bool>* stop = nullptr,
                int stopAfter = -1, std::atomic<bool>* stopFlag = nullptr) {
    vk::Context& ctx = vk::DefaultContext();
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    vk::Buffer sum(ctx, 16, usage, vk::MemoryKind::Device),
        sumSq(ctx, 16, usage, vk::MemoryKind::Device);
    ctx.Submit([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, sum.Handle(), 0, VK_WHOLE_SIZE, 0);
        vkCmdFillBuffer(cmd, sumSq.Handle(), 0, VK_WHOLE_SIZE, 0);
    });
    FilmCheckpoint checkpoint;
    LoopRun run;
    run.done = RunBatchLoop(ctx, s, maxBatch, {}, stop, sum, sumSq, checkpoint, run.stats,
                            [&](int64_t first, int64_t count) {
                                run.batches.emplace_back(first, count);
                                if (stopFlag && int(run.batches.size()) == stopAfter)
                                    stopFlag->store(true);
                            });
    return run;
}

TEST(RunBatchLoop, BatchesCoverTheSamplesInOrderWithinTheCap) {
    // A target no batch reaches: batches start at 1 spp and double up to the cap.
    const RenderSettings s{.width = 1, .height = 1, .spp = 40, .targetBatchSeconds = 1e6};
    const LoopRun run = RunLoop(s, 8);
    EXPECT_EQ(run.done, 40);
    int64_t next = 0;
    for (const auto& [first, count] : run.batches) {
        EXPECT_EQ(first, next);
        EXPECT_GE(count, 1);
        EXPECT_LE(count, 8);
        next += count;
    }
    EXPECT_EQ(next, 40);
    ASSERT_GE(run.batches.size(), 4u);
    EXPECT_EQ(run.batches[0].second, 1);
    EXPECT_EQ(run.batches[1].second, 2);
    EXPECT_EQ(run.batches[2].second, 4);
    EXPECT_EQ(run.batches[3].second, 8);
    EXPECT_GE(run.stats.seconds, 0.0);
}

TEST(RunBatchLoop, StopEndsTheLoopAfterTheBatchInFlight) {
    const RenderSettings s{.width = 1, .height = 1, .spp = 1000, .targetBatchSeconds = 1e6};
    std::atomic<bool> stop{false};
    const LoopRun run = RunLoop(s, 4, &stop, 3, &stop);
    ASSERT_EQ(run.batches.size(), 3u);
    EXPECT_EQ(run.done, 1 + 2 + 4);  // 1, 2, then 4 (the cap); the stop set during the third
}

}  // namespace
}  // namespace aperture
