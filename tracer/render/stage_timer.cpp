#include "tracer/render/stage_timer.h"

#include <stdexcept>

#include "tracer/vk/vk_check.h"

namespace aperture {

StageTimer::StageTimer(vk::Context& ctx, uint32_t capacity, uint32_t stages)
    : ctx_(ctx), capacity_(capacity), stageCount_(stages) {
    supported_ = ctx.TimestampValidBits() > 0 && ctx.Limits().timestampPeriod > 0.0f;
    if (!supported_)
        return;
    period_ = ctx.Limits().timestampPeriod * 1e-9;
    const uint32_t bits = ctx.TimestampValidBits();
    mask_ = bits >= 64 ? ~uint64_t(0) : ((uint64_t(1) << bits) - 1);
    const VkQueryPoolCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
        .queryType = VK_QUERY_TYPE_TIMESTAMP,
        .queryCount = capacity,
    };
    VK_CHECK(vkCreateQueryPool(ctx.Device(), &info, nullptr, &pool_));
}

StageTimer::~StageTimer() {
    if (pool_ != VK_NULL_HANDLE)
        vkDestroyQueryPool(ctx_.Device(), pool_, nullptr);
}

void StageTimer::Begin(VkCommandBuffer cmd) {
    stages_.clear();
    if (!supported_)
        return;
    vkCmdResetQueryPool(cmd, pool_, 0, capacity_);
    Write(cmd, stageCount_);  // the start: no stage ends here
}

void StageTimer::Mark(VkCommandBuffer cmd, uint32_t stage) {
    if (supported_)
        Write(cmd, stage);
}

void StageTimer::Collect(std::span<double> seconds) const {
    if (!supported_ || stages_.size() < 2)
        return;
    std::vector<uint64_t> ticks(stages_.size());
    VK_CHECK(vkGetQueryPoolResults(ctx_.Device(), pool_, 0, uint32_t(ticks.size()),
                                   ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    for (size_t q = 1; q < ticks.size(); ++q) {
        seconds[stages_[q]] += double((ticks[q] - ticks[q - 1]) & mask_) * period_;
    }
}

void StageTimer::Write(VkCommandBuffer cmd, uint32_t stage) {
    if (stages_.size() >= capacity_)
        throw std::logic_error("StageTimer: too many timestamps");
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, uint32_t(stages_.size()));
    stages_.push_back(stage);
}

}  // namespace aperture
