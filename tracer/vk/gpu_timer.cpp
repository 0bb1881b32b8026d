#include "tracer/vk/gpu_timer.h"

#include "tracer/vk/vk_check.h"

namespace aperture::vk {

GpuTimer::GpuTimer(Context& ctx) : ctx_(ctx) {
    const uint32_t bits = ctx.TimestampValidBits();
    supported_ = bits > 0 && ctx.Limits().timestampPeriod > 0.0f;
    if (!supported_)
        return;
    period_ = ctx.Limits().timestampPeriod;
    mask_ = bits >= 64 ? ~uint64_t(0) : ((uint64_t(1) << bits) - 1);
    const VkQueryPoolCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
        .queryType = VK_QUERY_TYPE_TIMESTAMP,
        .queryCount = 2,
    };
    VK_CHECK(vkCreateQueryPool(ctx.Device(), &info, nullptr, &pool_));
}

GpuTimer::~GpuTimer() {
    if (pool_ != VK_NULL_HANDLE)
        vkDestroyQueryPool(ctx_.Device(), pool_, nullptr);
}

void GpuTimer::Begin(VkCommandBuffer cmd) {
    if (!supported_)
        return;
    vkCmdResetQueryPool(cmd, pool_, 0, 2);
    // Top of pipe: the span starts once earlier commands have been issued, not finished, so
    // a barrier before Begin() keeps earlier work out of the measurement.
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_, 0);
}

void GpuTimer::End(VkCommandBuffer cmd) {
    if (!supported_)
        return;
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, 1);
}

double GpuTimer::Seconds() const {
    if (!supported_)
        return -1.0;
    uint64_t ticks[2] = {0, 0};
    VK_CHECK(vkGetQueryPoolResults(ctx_.Device(), pool_, 0, 2, sizeof(ticks), ticks,
                                   sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    return double((ticks[1] - ticks[0]) & mask_) * period_ * 1e-9;
}

}  // namespace aperture::vk
